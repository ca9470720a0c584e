// Clips as local channels (core/animation.h, core/sampling.h), checked against values
// computed by hand: validity cases first; step, linear / slerp and cubic spline channels at
// and between keys; forward kinematics with rotation, uniform and non-uniform scale; the
// seed conversion (every shipped clip, sampled at every key, gives back the file's numbers,
// parsed here independently); local interpolation keeps bone lengths between keys where
// world interpolation does not; blending at weights 0 and 1; resampling to world keys.

#include <QtTest>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/animation.h"
#include "core/io/animation_io.h"
#include "core/io/skeleton_io.h"
#include "core/sampling.h"
#include "test_config.h"

using namespace core;

namespace {

constexpr double kPi = std::numbers::pi;

Channel<glm::dvec3> vec3Channel(ChannelInterpolation mode, std::vector<double> times,
                                std::vector<glm::dvec3> values) {
    return {mode, std::move(times), std::move(values)};
}

// One root node "a" and, when `child`, a node "b" under it at (1, 0, 0); both are joints.
RawClip twoNodes(bool child = true) {
    RawClip raw;
    raw.name = "test";
    raw.duration = 2.0;
    raw.nodes.push_back({"a", -1, {}, {}, {}, {}});
    raw.jointNodes = {0};
    if (child) {
        ClipNode b{"b", 0, {}, {}, {}, {}};
        b.rest.translation = {1, 0, 0};
        raw.nodes.push_back(b);
        raw.jointNodes.push_back(1);
    }
    return raw;
}

Animation build(RawClip raw) {
    Report report;
    std::optional<Animation> a = buildClip(std::move(raw), report);
    if (!a) qFatal("buildClip failed: %s", report.text().c_str());
    return std::move(*a);
}

Pose at(const Animation& a, double t, InterpolationSpace space = InterpolationSpace::Local) {
    Pose pose;
    sample(a, t, {false, Interpolation::Slerp, space}, pose);
    return pose;
}

void expectNear(const glm::vec3& got, const glm::dvec3& want, double tolerance = 1e-6) {
    QVERIFY2(glm::length(glm::dvec3(got) - want) <= tolerance,
             qPrintable(QStringLiteral("(%1 %2 %3) vs (%4 %5 %6)")
                            .arg(got.x)
                            .arg(got.y)
                            .arg(got.z)
                            .arg(want.x)
                            .arg(want.y)
                            .arg(want.z)));
}

// The numbers of a seed .animation file, read without the code under test: the first line
// holds 1 to 3 numbers (frames, joints, key rate), then 7 numbers per joint line.
struct SeedNumbers {
    int frames = 0;
    std::vector<std::array<double, 7>> lines;
};
SeedNumbers parseSeed(const std::string& path) {
    std::ifstream in(path);
    SeedNumbers s;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        if (header) {
            words >> s.frames;
            header = false;
            continue;
        }
        std::array<double, 7> v{};
        for (double& x : v) words >> x;
        if (words) s.lines.push_back(v);
    }
    return s;
}

Skeleton shippedSkeleton() {
    Report report;
    std::optional<io::SkeletonFile> s =
        io::readSkeletonFile(std::string(SKIN_SHIPPED_DATA_DIR) + "/mesh/body.skeleton", report);
    if (!s) qFatal("cannot read the shipped skeleton: %s", report.text().c_str());
    return std::move(s->skeleton);
}

}  // namespace

class TestClipChannels : public QObject {
    Q_OBJECT
private slots:
    void refusesInvalidClips_data();
    void refusesInvalidClips();
    void normalisesRotationsWithAWarning();
    void zeroScaleWarningCountsKeysNotTangents();
    void stepHoldsEachKey();
    void linearAndSlerpBetweenKeys();
    void cubicSplineMatchesHermiteByHand();
    void forwardKinematicsRotatesAndScales();
    void nonUniformParentScaleShearsTheChild();
    void seedClipsGiveBackTheFileAtEveryKey();
    void localInterpolationKeepsBoneLengths();
    void blendWeightsZeroAndOneAreEachClip();
    void blendHalfwayIsTheLocalSlerp();
    void resamplesToWorldKeys();
};

void TestClipChannels::refusesInvalidClips_data() {
    QTest::addColumn<int>("defect");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no node") << 0 << "no node";
    QTest::newRow("parent after child") << 1 << "parent 1";
    QTest::newRow("joint outside") << 2 << "joint 0 names node 5";
    QTest::newRow("times not increasing") << 3 << "key 1: time";
    QTest::newRow("NaN time") << 4 << "key 0: time nan";
    QTest::newRow("cubic without tangents") << 5 << "expected 6";
    QTest::newRow("NaN value") << 6 << "value is not finite";
    QTest::newRow("zero rotation") << 7 << "zero rotation";
    QTest::newRow("duration before last key") << 8 << "ends before the last key";
}

void TestClipChannels::refusesInvalidClips() {
    QFETCH(int, defect);
    QFETCH(QString, expected);
    RawClip raw = twoNodes();
    ClipNode& b = raw.nodes[1];
    switch (defect) {
        case 0:
            raw.nodes.clear();
            break;
        case 1:
            raw.nodes[0].parent = 1;
            break;
        case 2:
            raw.jointNodes[0] = 5;
            break;
        case 3:
            b.translation = vec3Channel(ChannelInterpolation::Linear, {0.5, 0.5}, {{}, {}});
            break;
        case 4:
            b.translation = vec3Channel(ChannelInterpolation::Linear, {std::nan("")}, {{}});
            break;
        case 5:
            b.translation = vec3Channel(ChannelInterpolation::CubicSpline, {0, 1}, {{}, {}});
            break;
        case 6:
            b.translation = vec3Channel(ChannelInterpolation::Linear, {0}, {{std::nan(""), 0, 0}});
            break;
        case 7:
            b.rotation = {ChannelInterpolation::Linear, {0}, {glm::dquat(0, 0, 0, 0)}};
            break;
        case 8:
            b.translation = vec3Channel(ChannelInterpolation::Linear, {0, 3}, {{}, {}});
            break;
    }
    Report report;
    QVERIFY(!buildClip(std::move(raw), report));
    QVERIFY2(QString::fromStdString(report.firstError()).contains(expected),
             report.firstError().c_str());
}

void TestClipChannels::normalisesRotationsWithAWarning() {
    RawClip raw = twoNodes();
    raw.nodes[1].rotation = {ChannelInterpolation::Linear, {0}, {glm::dquat(2, 0, 0, 0)}};
    Report report;
    std::optional<Animation> a = buildClip(std::move(raw), report);
    QVERIFY(a);
    QVERIFY(report.hasWarnings());
    QCOMPARE(a->nodes()[1].rotation.values[0], glm::dquat(1, 0, 0, 0));
}

// A cubic-spline scale channel's tangents of 0 are a flat curve, not a collapsed joint:
// only its values count. Keys (1 1 1) and (0 2 2) with all-zero tangents: one zero scale.
void TestClipChannels::zeroScaleWarningCountsKeysNotTangents() {
    const glm::dvec3 flat{0, 0, 0};
    RawClip raw = twoNodes();
    raw.nodes[1].scale = vec3Channel(ChannelInterpolation::CubicSpline, {0, 1},
                                     {flat, {1, 1, 1}, flat, flat, {2, 2, 2}, flat});
    Report clean;
    QVERIFY(buildClip(raw, clean));
    QVERIFY2(!clean.hasWarnings(), clean.text().c_str());

    raw.nodes[1].scale.values[4] = {0, 2, 2};
    Report report;
    QVERIFY(buildClip(std::move(raw), report));
    QCOMPARE(report.items().size(), size_t(1));
    QVERIFY2(QString::fromStdString(report.items()[0].message).contains("1 scale keys have a zero"),
             report.text().c_str());
}

void TestClipChannels::stepHoldsEachKey() {
    RawClip raw = twoNodes();
    raw.nodes[1].translation =
        vec3Channel(ChannelInterpolation::Step, {0, 1, 2}, {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    const Animation a = build(std::move(raw));
    QCOMPARE(a.frameCount(), 3);
    expectNear(at(a, 0.0).positions[1], {1, 0, 0});
    expectNear(at(a, 0.999).positions[1], {1, 0, 0});
    expectNear(at(a, 1.0).positions[1], {2, 0, 0});
    expectNear(at(a, 1.5).positions[1], {2, 0, 0});
    expectNear(at(a, 2.0).positions[1], {3, 0, 0});
}

void TestClipChannels::linearAndSlerpBetweenKeys() {
    RawClip raw = twoNodes();
    raw.nodes[0].rotation = {
        ChannelInterpolation::Linear,
        {0, 2},
        {glm::dquat(1, 0, 0, 0), glm::angleAxis(kPi / 2, glm::dvec3(0, 0, 1))}};
    raw.nodes[1].translation =
        vec3Channel(ChannelInterpolation::Linear, {0, 2}, {{1, 0, 0}, {3, 0, 0}});
    const Animation a = build(std::move(raw));
    // t = 1: the root has turned 45 degrees about z, the child's offset is (2, 0, 0).
    const Pose p = at(a, 1.0);
    const double c = std::sqrt(0.5);
    expectNear(p.positions[1], {2 * c, 2 * c, 0});
    const glm::dquat q(p.orientations[0].w, p.orientations[0].x, p.orientations[0].y,
                       p.orientations[0].z);
    QVERIFY(std::abs(std::abs(glm::dot(q, glm::angleAxis(kPi / 4, glm::dvec3(0, 0, 1)))) - 1.0) <
            1e-6);
    // Times outside the keys hold the first and the last (played once).
    expectNear(at(a, 2.0).positions[1], {0, 3, 0});
}

void TestClipChannels::cubicSplineMatchesHermiteByHand() {
    // Keys at 0 s (value 0, out-tangent 1 / s) and 2 s (value 1, in-tangent 0). At u = 0.5:
    // (u^3 - 2u^2 + u) * 2 * 1 + (-2u^3 + 3u^2) * 1 = 0.25 + 0.5 = 0.75.
    RawClip raw = twoNodes(false);
    raw.nodes[0].translation =
        vec3Channel(ChannelInterpolation::CubicSpline, {0, 2},
                    {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
    const Animation a = build(std::move(raw));
    expectNear(at(a, 1.0).positions[0], {0.75, 0, 0});
    // u = 0.25: (1/64 - 1/8 + 1/4) * 2 + (-2/64 + 3/16) = 0.28125 + 0.15625 = 0.4375.
    expectNear(at(a, 0.5).positions[0], {0.4375, 0, 0});
    expectNear(at(a, 2.0).positions[0], {1, 0, 0});
}

void TestClipChannels::forwardKinematicsRotatesAndScales() {
    RawClip raw = twoNodes();
    raw.nodes[0].rest.rotation = glm::angleAxis(kPi / 2, glm::dvec3(0, 0, 1));
    raw.nodes[0].scale = vec3Channel(ChannelInterpolation::Linear, {0, 2}, {{1, 1, 1}, {3, 3, 3}});
    const Animation a = build(std::move(raw));
    QVERIFY(a.hasScale());
    const Pose p = at(a, 1.0);  // scale 2: the child sits at R (2, 0, 0) = (0, 2, 0)
    expectNear(p.positions[1], {0, 2, 0});
    QVERIFY(p.hasScale());
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            QVERIFY(std::abs(p.scales[1][c][r] - (c == r ? 2.0f : 0.0f)) < 1e-6f);
}

void TestClipChannels::nonUniformParentScaleShearsTheChild() {
    // Parent scale (2, 1, 1), child turned 90 degrees about z: world linear of the child =
    // diag(2, 1, 1) * Rz(90) = columns (0, 1, 0), (-2, 0, 0), (0, 0, 1).
    RawClip raw = twoNodes();
    raw.nodes[0].rest.scale = {2, 1, 1};
    raw.nodes[1].rest.rotation = glm::angleAxis(kPi / 2, glm::dvec3(0, 0, 1));
    const Animation a = build(std::move(raw));
    const Pose p = at(a, 0.0);
    const glm::mat3 linear = glm::mat3_cast(p.orientations[1]) * p.scales[1];
    const glm::vec3 expected[3] = {{0, 1, 0}, {-2, 0, 0}, {0, 0, 1}};
    for (int c = 0; c < 3; ++c) expectNear(linear[c], glm::dvec3(expected[c]));
    expectNear(p.positions[1], {2, 0, 0});
}

void TestClipChannels::seedClipsGiveBackTheFileAtEveryKey() {
    const Skeleton skeleton = shippedSkeleton();
    for (const char* name : {"walk", "run", "jump", "wave", "idle", "twist", "bind_pose"}) {
        const std::string path =
            std::string(SKIN_SHIPPED_DATA_DIR) + "/anim/" + name + ".animation";
        Report report;
        std::optional<Animation> a =
            io::readAnimationFile(path, skeleton.jointCount(), report, skeleton.parents());
        QVERIFY2(a, report.text().c_str());
        const SeedNumbers file = parseSeed(path);
        QCOMPARE(a->frameCount(), file.frames);
        QCOMPARE(file.lines.size(), size_t(file.frames) * size_t(skeleton.jointCount()));
        double worst = 0.0;
        for (int k = 0; k < a->frameCount(); ++k) {
            Pose pose;
            sample(*a, double(k) / a->keyRate(),
                   {true, Interpolation::Slerp, InterpolationSpace::Local}, pose);
            for (int j = 0; j < skeleton.jointCount(); ++j) {
                const auto& v = file.lines[size_t(k * skeleton.jointCount() + j)];
                worst = std::max(worst, glm::length(glm::dvec3(pose.positions[size_t(j)]) -
                                                    glm::dvec3(v[0], v[1], v[2])));
                const glm::quat q = pose.orientations[size_t(j)];
                const double d = std::abs(q.x * v[3] + q.y * v[4] + q.z * v[5] + q.w * v[6]);
                QVERIFY2(d > 1.0 - 1e-6,
                         qPrintable(QStringLiteral("%1 key %2 joint %3").arg(name).arg(k).arg(j)));
            }
        }
        qInfo("%s: %d keys, worst |p - file| %.3g m", name, a->frameCount(), worst);
        QVERIFY2(worst <= 1e-6, qPrintable(QStringLiteral("%1: %2 m").arg(name).arg(worst)));
    }
}

void TestClipChannels::localInterpolationKeepsBoneLengths() {
    const Skeleton skeleton = shippedSkeleton();
    Report report;
    std::optional<Animation> a =
        io::readAnimationFile(std::string(SKIN_SHIPPED_DATA_DIR) + "/anim/walk.animation",
                              skeleton.jointCount(), report, skeleton.parents());
    QVERIFY(a);
    double localChange = 0.0, worldChange = 0.0;
    for (int k = 0; k + 1 < a->frameCount(); ++k) {
        const double t0 = double(k) / a->keyRate();
        const Pose key = at(*a, t0);
        const Pose local = at(*a, t0 + 0.5 / a->keyRate());
        const Pose world = at(*a, t0 + 0.5 / a->keyRate(), InterpolationSpace::World);
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const int p = skeleton.parent(j);
            if (p < 0) continue;
            auto length = [&](const Pose& pose) {
                return double(glm::length(pose.positions[size_t(j)] - pose.positions[size_t(p)]));
            };
            localChange = std::max(localChange, std::abs(length(local) - length(key)));
            worldChange = std::max(worldChange, std::abs(length(world) - length(key)));
        }
    }
    qInfo("walk, halfway between keys: largest bone length change %.3g m local, %.3g m world",
          localChange, worldChange);
    QVERIFY2(localChange < 1e-5, qPrintable(QString::number(localChange)));
    QVERIFY2(worldChange > 1e-4,
             qPrintable(QString::number(worldChange)));  // world lerp shortens bones
}

void TestClipChannels::blendWeightsZeroAndOneAreEachClip() {
    const Skeleton skeleton = shippedSkeleton();
    Report report;
    const std::string dir = std::string(SKIN_SHIPPED_DATA_DIR) + "/anim/";
    std::optional<Animation> walk = io::readAnimationFile(
        dir + "walk.animation", skeleton.jointCount(), report, skeleton.parents());
    std::optional<Animation> wave = io::readAnimationFile(
        dir + "wave.animation", skeleton.jointCount(), report, skeleton.parents());
    QVERIFY(walk && wave);
    const Pose a = at(*walk, 0.37), b = at(*wave, 0.37);
    Pose out;
    blendPoses(skeleton.parents(), skeleton.topologicalOrder(), a, b, 0.0f, out);
    QVERIFY(out == a);
    blendPoses(skeleton.parents(), skeleton.topologicalOrder(), a, b, 1.0f, out);
    QVERIFY(out == b);
}

void TestClipChannels::blendHalfwayIsTheLocalSlerp() {
    // Two poses of a 2-joint chain: the child's local rotation 0 and 90 degrees about z with
    // the root fixed; halfway the child is turned 45 degrees and stays 1 from the root.
    const std::vector<int> parents{-1, 0}, order{0, 1};
    Pose a(2), b(2);
    a.positions[1] = b.positions[1] = {1, 0, 0};
    b.orientations[1] = glm::angleAxis(float(kPi / 2), glm::vec3(0, 0, 1));
    Pose out;
    blendPoses(parents, order, a, b, 0.5f, out);
    expectNear(out.positions[1], {1, 0, 0});
    const glm::quat q = out.orientations[1];
    QVERIFY(std::abs(std::abs(glm::dot(q, glm::angleAxis(float(kPi / 4), glm::vec3(0, 0, 1)))) -
                     1.0f) < 1e-6f);
}

void TestClipChannels::resamplesToWorldKeys() {
    RawClip raw = twoNodes();
    raw.duration = 1.0;
    raw.nodes[1].translation =
        vec3Channel(ChannelInterpolation::Linear, {0, 1}, {{1, 0, 0}, {2, 0, 0}});
    const Animation a = build(std::move(raw));
    const RawAnimation keys = resampleToWorldKeys(a, 10.0f);
    QCOMPARE(keys.keys.size(), size_t(11));  // 0, 0.1, ..., 1.0
    expectNear(keys.keys[5].positions[1], {1.5, 0, 0});
    expectNear(keys.keys[10].positions[1], {2, 0, 0});
}

QTEST_APPLESS_MAIN(TestClipChannels)
#include "tst_clip_channels.moc"
