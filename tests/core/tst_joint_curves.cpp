// Joint curves (core/analysis/joint_curves.h), checked against values computed by hand: a
// hand-built clip rotating about +z by 0, 10, 20 (stored as -q from here on), 30, 40, 120
// and 200 degrees, one key every 0.1 s: one sign flip at key 1 (stored path 350 degrees),
// one speed jump at key 4 (100 -> 800 deg/s), slerp / nlerp / nearest and the channel's own
// value between keys from the angles; the sample grid; a seed clip whose parent's world
// key flips (the child's derived local key flips, the marker stays on the parent); the
// shipped clips' markers checked against the file's own numbers, parsed here.

#include <QtTest>
#include <cmath>
#include <fstream>
#include <numbers>
#include <span>
#include <sstream>

#include "core/analysis/joint_curves.h"
#include "core/io/animation_io.h"
#include "core/io/skeleton_io.h"
#include "test_config.h"

using namespace core;

namespace {

constexpr double kStep = 0.1;  // seconds between keys
const double kAngles[] = {0, 10, 20, 30, 40, 120, 200};
constexpr int kKeys = 7;
constexpr int kFlipFrom = 2;  // keys 2.. are stored negated

glm::dquat aboutZ(double degrees) {
    const double h = 0.5 * degrees * std::numbers::pi / 180.0;
    return {std::cos(h), 0.0, 0.0, std::sin(h)};
}

Animation build(RawClip raw) {
    Report report;
    std::optional<Animation> a = buildClip(std::move(raw), report);
    if (!a) qFatal("buildClip failed: %s", report.text().c_str());
    return std::move(*a);
}

// One joint "j0" whose rotation channel holds kAngles (see the file comment).
Animation handClip(ChannelInterpolation mode = ChannelInterpolation::Linear) {
    RawClip raw;
    raw.name = "hand";
    raw.duration = kStep * (kKeys - 1);
    ClipNode n{"j0", -1, {}, {}, {}, {}};
    n.rotation.interpolation = mode;
    for (int k = 0; k < kKeys; ++k) {
        n.rotation.times.push_back(kStep * k);
        const glm::dquat q = aboutZ(kAngles[k]);
        n.rotation.values.push_back(k >= kFlipFrom ? -q : q);
    }
    n.translation.times = {0.0, raw.duration};
    n.translation.values = {{0, 0, 0}, {0.6, 0, 0}};
    raw.nodes.push_back(n);
    raw.jointNodes = {0};
    return build(std::move(raw));
}

const CurveSample& sampleAt(const JointCurves& c, double t) {
    for (const CurveSample& s : c.samples)
        if (std::abs(s.time - t) < 1e-9) return s;
    qFatal("no sample at %f", t);
}

// The file's world orientations (x y z w per joint and key) read here without the core
// reader: the numbers the markers must follow.
std::vector<std::vector<glm::dquat>> fileOrientations(const std::string& path, int joints) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header: frame count, joint count
    std::vector<std::vector<glm::dquat>> keys;
    std::vector<glm::dquat> key;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        double p[3], q[4];
        if (!(s >> p[0] >> p[1] >> p[2] >> q[0] >> q[1] >> q[2] >> q[3])) continue;
        key.push_back({q[3], q[0], q[1], q[2]});
        if (int(key.size()) == joints) keys.push_back(std::exchange(key, {}));
    }
    return keys;
}

// Speed jumps by the header's rule, counted on the file's world keys: local keys
// conj(q_parent) q, per interval the shortest-arc angle over 1 / keyRate.
int fileSpeedJumps(const std::vector<std::vector<glm::dquat>>& world, std::span<const int> parents,
                   double keyRate) {
    int jumps = 0;
    for (size_t j = 0; j < parents.size(); ++j) {
        std::vector<double> speed;
        for (size_t k = 0; k + 1 < world.size(); ++k) {
            const auto local = [&](size_t key) {
                const glm::dquat q = glm::normalize(world[key][j]);
                return parents[j] < 0
                           ? q
                           : glm::conjugate(glm::normalize(world[key][size_t(parents[j])])) * q;
            };
            const double d = std::min(1.0, std::abs(glm::dot(local(k), local(k + 1))));
            speed.push_back(2.0 * std::acos(d) * 180.0 / std::numbers::pi * keyRate);
        }
        for (size_t k = 1; k < speed.size(); ++k) {
            const double lo = std::min(speed[k - 1], speed[k]),
                         hi = std::max(speed[k - 1], speed[k]);
            if (hi - lo > kSpeedJumpMinDegPerSec && hi > kSpeedJumpFactor * lo) ++jumps;
        }
    }
    return jumps;
}

}  // namespace

class TestJointCurves : public QObject {
    Q_OBJECT
private slots:
    void keysAreStoredWithTheirSigns();
    void sampleGridHasEveryKeyFraction();
    void signFlipMarkedAtItsKey();
    void speedJumpMarkedWhereTheStepChanges();
    void interpolationsBetweenKeys();
    void stepChannelHoldsTheKey();
    void curveWarningsListEveryMarker();
    void seedClipFlipsComeFromWorldKeys();
    void shippedClipsMatchTheirFiles();
};

void TestJointCurves::keysAreStoredWithTheirSigns() {
    const Animation clip = handClip();
    const JointCurves c = jointCurves(clip, 0);
    QCOMPARE(c.joint, 0);
    QCOMPARE(c.node, 0);
    QCOMPARE(int(c.rotationKeys.size()), kKeys);
    for (int k = 0; k < kKeys; ++k) {
        const CurveKey& key = c.rotationKeys[size_t(k)];
        QCOMPARE(key.time, kStep * k);
        QCOMPARE(key.rotation.w < 0.0 || key.rotation.z < 0.0, k >= kFlipFrom);
        // Shortest-arc angle from the rest (identity): 200 degrees reads 160.
        const double want = kAngles[k] > 180.0 ? 360.0 - kAngles[k] : kAngles[k];
        QVERIFY2(std::abs(key.angleDegrees - want) < 1e-9, qPrintable(QString::number(k)));
    }
    QCOMPARE(c.translationKeyTimes.size(), size_t(2));
    QCOMPARE(c.translationKeys[1], glm::dvec3(0.6, 0, 0));
}

void TestJointCurves::sampleGridHasEveryKeyFraction() {
    const Animation clip = handClip();
    // 6 intervals, 8 per key: m = 8 * ceil(200 / 48) = 40 per interval, then the end.
    const JointCurves c = jointCurves(clip, 0, 8);
    QCOMPARE(c.samples.size(), size_t(6 * 40 + 1));
    QCOMPARE(c.samples.front().time, 0.0);
    QCOMPARE(c.samples.back().time, clip.duration(false));
    for (size_t i = 1; i < c.samples.size(); ++i)
        QVERIFY(c.samples[i].time > c.samples[i - 1].time);
    // The translation lerps 0 -> 0.6 over the clip: x = t.
    for (const CurveSample& s : c.samples) QVERIFY(std::abs(s.translation.x - s.time) < 1e-12);
    // Many keys: 20000 samples at most.
    QVERIFY(jointCurves(clip, 0, 100000).samples.size() <= 20000);
}

void TestJointCurves::signFlipMarkedAtItsKey() {
    const JointCurves c = jointCurves(handClip(), 0);
    std::vector<CurveMarker> flips;
    for (const CurveMarker& m : c.markers)
        if (m.kind == CurveMarker::Kind::SignFlip) flips.push_back(m);
    QCOMPARE(flips.size(), size_t(1));
    QCOMPARE(flips[0].key, kFlipFrom - 1);
    QCOMPARE(flips[0].time, kStep * (kFlipFrom - 1));
    // q(10) . -q(20) = -cos(5 deg): the stored path is 2 acos(-cos 5) = 350 degrees.
    QVERIFY2(std::abs(flips[0].value - 350.0) < 1e-9, qPrintable(QString::number(flips[0].value)));
}

void TestJointCurves::speedJumpMarkedWhereTheStepChanges() {
    const JointCurves c = jointCurves(handClip(), 0);
    std::vector<CurveMarker> jumps;
    for (const CurveMarker& m : c.markers)
        if (m.kind == CurveMarker::Kind::SpeedJump) jumps.push_back(m);
    // 10 deg per 0.1 s key (100 deg/s) until key 4, then 80 deg per key (800 deg/s).
    QCOMPARE(jumps.size(), size_t(1));
    QCOMPARE(jumps[0].key, 4);
    QCOMPARE(jumps[0].time, 0.4);
    QVERIFY(std::abs(jumps[0].value - 800.0) < 1e-9);
    QVERIFY(std::abs(jumps[0].previous - 100.0) < 1e-9);
    QCOMPARE(c.markers.size(), size_t(2));  // the flip, then the jump: by time
    QVERIFY(c.markers[0].time < c.markers[1].time);
}

void TestJointCurves::interpolationsBetweenKeys() {
    const JointCurves c = jointCurves(handClip(), 0, 8);
    // Mid-key across the flip (10 -> 20 stored as -q): every method takes the short way.
    const CurveSample& flip = sampleAt(c, 0.15);
    QVERIFY(std::abs(flip.slerpAngle - 15.0) < 1e-9);
    QVERIFY(std::abs(flip.nlerpAngle - 15.0) < 1e-9);
    QVERIFY(std::abs(flip.clipAngle - 15.0) < 1e-9);
    QCOMPARE(flip.nearestAngle, c.rotationKeys[1].angleDegrees);
    // Interval 40 -> 120 at its mid and its quarter.
    const CurveSample& mid = sampleAt(c, 0.45);
    QVERIFY(std::abs(mid.slerpAngle - 80.0) < 1e-9);
    QVERIFY(std::abs(mid.clipAngle - 80.0) < 1e-9);
    QVERIFY(std::abs(mid.nearestAngle - 40.0) < 1e-9);
    const CurveSample& quarter = sampleAt(c, 0.425);
    QVERIFY(std::abs(quarter.slerpAngle - 60.0) < 1e-9);
    // nlerp at 1/4: 2 atan2(3/4 sin 20 + 1/4 sin 60, 3/4 cos 20 + 1/4 cos 60) = 59.38...
    const double r = std::numbers::pi / 180.0;
    const double want = 2.0 / r *
                        std::atan2(0.75 * std::sin(20 * r) + 0.25 * std::sin(60 * r),
                                   0.75 * std::cos(20 * r) + 0.25 * std::cos(60 * r));
    QVERIFY2(std::abs(quarter.nlerpAngle - want) < 1e-9, qPrintable(QString::number(want)));
    QVERIFY(std::abs(quarter.nlerpAngle - quarter.slerpAngle) > 0.5);
}

void TestJointCurves::stepChannelHoldsTheKey() {
    const JointCurves c = jointCurves(handClip(ChannelInterpolation::Step), 0, 8);
    const CurveSample& mid = sampleAt(c, 0.45);
    QVERIFY(std::abs(mid.clipAngle - 40.0) < 1e-9);  // the channel's own: step
    QVERIFY(std::abs(mid.slerpAngle - 80.0) < 1e-9);
    QCOMPARE(mid.nearestAngle, mid.clipAngle);
}

void TestJointCurves::curveWarningsListEveryMarker() {
    const std::string names[] = {"j0"};
    const std::vector<std::string> lines = curveWarnings(handClip(), names);
    QCOMPARE(lines.size(), size_t(2));
    QCOMPARE(lines[0], std::string("j0: keys 1 -> 2 (0.100 s): quaternion sign flip (stored path "
                                   "350.0 deg)"));
    QCOMPARE(lines[1], std::string("j0: keys 4 -> 5 (0.400 s): angular speed jumps from 100.0 to "
                                   "800.0 deg/s"));
    QCOMPARE(curveWarnings(handClip(), {})[0].substr(0, 8), std::string("joint 0:"));
}

void TestJointCurves::seedClipFlipsComeFromWorldKeys() {
    // Two joints, 1 under 0, 3 world keys: joint 0 turns 10, 20 (stored -q), 30 degrees;
    // joint 1 keeps the world orientation +q(5) throughout.
    RawAnimation raw;
    raw.name = "seed";
    for (int k = 0; k < 3; ++k) {
        Pose p(2);
        const glm::dquat q0 = aboutZ(10.0 * (k + 1));
        const glm::dquat s0 = k == 1 ? -q0 : q0;
        p.orientations[0] = glm::quat(float(s0.w), float(s0.x), float(s0.y), float(s0.z));
        p.orientations[1] = glm::quat(aboutZ(5.0));
        p.positions[1] = {1, 0, 0};
        raw.keys.push_back(p);
    }
    const int parents[] = {-1, 0};
    Report report;
    std::optional<Animation> clip = buildAnimation(std::move(raw), parents, report);
    QVERIFY(clip && clip->isSeedGrid());
    const JointCurves parent = jointCurves(*clip, 0);
    QCOMPARE(parent.markers.size(), size_t(2));  // keys 0 -> 1 and 1 -> 2, both flips
    QCOMPARE(parent.markers[0].key, 0);
    QCOMPARE(parent.markers[1].key, 1);
    QVERIFY(std::abs(parent.markers[0].value - 350.0) < 1e-4);  // float file numbers
    // The child's derived local keys conj(q0) q1 flip with the parent's sign ...
    const JointCurves child = jointCurves(*clip, 1);
    QVERIFY(glm::dot(child.rotationKeys[0].rotation, child.rotationKeys[1].rotation) < 0.0);
    // ... but its own world keys do not: no marker on it.
    QVERIFY(child.markers.empty());
}

void TestJointCurves::shippedClipsMatchTheirFiles() {
    Report report;
    const std::string dir = SKIN_SHIPPED_DATA_DIR;
    std::optional<io::SkeletonFile> sk = io::readSkeletonFile(dir + "/mesh/body.skeleton", report);
    QVERIFY2(sk, report.text().c_str());
    const Skeleton* skeleton = &sk->skeleton;
    const int joints = skeleton->jointCount();
    for (const char* name : {"walk", "run", "wave", "jump", "idle", "twist", "bind_pose"}) {
        const std::string file = dir + "/anim/" + name + ".animation";
        std::optional<Animation> clip =
            io::readAnimationFile(file, joints, report, skeleton->parents());
        QVERIFY2(clip, report.text().c_str());
        // The flips the file carries, counted on its own numbers.
        const auto world = fileOrientations(file, joints);
        QCOMPARE(int(world.size()), clip->frameCount());
        int fileFlips = 0;
        for (size_t k = 0; k + 1 < world.size(); ++k)
            for (int j = 0; j < joints; ++j)
                if (glm::dot(world[k][size_t(j)], world[k + 1][size_t(j)]) < 0.0) ++fileFlips;
        int flips = 0, jumps = 0;
        for (int j = 0; j < joints; ++j)
            for (const CurveMarker& m : jointCurves(*clip, j).markers)
                ++(m.kind == CurveMarker::Kind::SignFlip ? flips : jumps);
        const int fileJumps = fileSpeedJumps(world, skeleton->parents(), clip->keyRate());
        qInfo("%s: %d sign flips (file: %d), %d speed jumps (file: %d)", name, flips, fileFlips,
              jumps, fileJumps);
        QCOMPARE(flips, fileFlips);
        QCOMPARE(jumps, fileJumps);
        QCOMPARE(int(curveWarnings(*clip, skeleton->names()).size()), flips + jumps);
        // The shipped clips carry no sign flip. Walk's knees and feet change pace at heel
        // strike (shin_l 238.6 -> 71.9 deg/s at key 3), below the jump rule's 360 deg/s;
        // run's piecewise-linear knee stops dead (shin_l 408.5 -> 15.0 deg/s), which it flags.
        QCOMPARE(flips, 0);
        if (std::string(name) == "walk") QCOMPARE(jumps, 0);
        if (std::string(name) == "run") QVERIFY(jumps > 0);
    }
}

QTEST_APPLESS_MAIN(TestJointCurves)
#include "tst_joint_curves.moc"
