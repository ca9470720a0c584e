// The matrix chain of a joint (core/analysis/joint_chain.h), checked against matrices
// computed by hand on a 2-joint skeleton (root j0 at the origin, j1 bound at (1, 0, 0), both
// bind orientations identity): a root turned 0 -> 180 degrees about +z over 1 s (90 at
// 0.5 s) at (1, 2, 3) and j1 at (2, 0, 0) turned 90 about +x; a scaled, a mirrored
// (negative scale) and a sheared joint (a rotated child under a non-uniformly scaled
// parent). On the shipped character the skinning matrix agrees with skinningMatrix() and
// the dual quaternion with computeDqsJointData() for every joint, at a key and between
// keys; Nearest reads the key before the time; the text layout is stable.

#include <QtTest>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/analysis/joint_chain.h"
#include "core/io/animation_io.h"
#include "core/skinning/dqs.h"
#include "core/skinning/skinning_math.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

const double kH = std::sqrt(0.5);  // cos 45 = sin 45

// The 2-joint character: one triangle bound to j0 (its mesh plays no part in the chain).
Character twoJoints() {
    RawMesh raw;
    raw.influencesPerVertex = 1;
    for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}) {
        raw.positions.push_back(p);
        raw.uvs.push_back({0, 0});
        raw.influences.push_back({0, 1.0f, p});
    }
    raw.faceSizes = {3};
    raw.faceIndices = {0, 1, 2};
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 2, report);
    Pose bind(2);
    bind.positions[1] = {1, 0, 0};
    std::optional<Character> c =
        buildCharacter("two", fixtures::chainSkeleton(2), std::move(*mesh), bind, report);
    if (!c) qFatal("character: %s", report.text().c_str());
    return std::move(*c);
}

// The clip of the file comment; `childScale` is j1's constant local scale.
Animation twoJointClip(glm::dvec3 childScale = glm::dvec3(1.0),
                       glm::dvec3 rootScale = glm::dvec3(1.0), double childZDegrees = 0.0) {
    RawClip raw;
    raw.name = "chain";
    raw.duration = 1.0;
    ClipNode root{"j0", -1, {}, {}, {}, {}};
    root.rest.translation = {1, 2, 3};
    root.rest.scale = rootScale;
    root.rotation.times = {0.0, 1.0};
    root.rotation.values = {{1, 0, 0, 0}, {0, 0, 0, 1}};  // 0 and 180 degrees about +z
    ClipNode child{"j1", 0, {}, {}, {}, {}};
    child.rest.translation = {2, 0, 0};
    child.rest.rotation = {kH, kH, 0, 0};  // 90 degrees about +x
    if (childZDegrees != 0.0) {
        const double h = 0.5 * childZDegrees * std::numbers::pi / 180.0;
        child.rest.rotation = {std::cos(h), 0, 0, std::sin(h)};
    }
    child.scale.times = {0.0};
    child.scale.values = {childScale};
    raw.nodes = {root, child};
    raw.jointNodes = {0, 1};
    Report report;
    std::optional<Animation> a = buildClip(std::move(raw), report);
    if (!a) qFatal("clip: %s", report.text().c_str());
    return std::move(*a);
}

// Row-major literal to a GLM (column-major) matrix.
glm::dmat4 rows(std::initializer_list<double> v) {
    glm::dmat4 m(0.0);
    auto it = v.begin();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = *it++;
    return m;
}

double maxDiff(const glm::dmat4& a, const glm::dmat4& b) {
    double d = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

const SampleOptions kOnce{false, Interpolation::Slerp, InterpolationSpace::Local};

}  // namespace

class TestJointChain : public QObject {
    Q_OBJECT
private slots:
    void bindPoseChainIsIdentity();
    void handComputedChain();
    void nearestReadsThePreviousKey();
    void scaledJointFlagged();
    void mirroredJointFlagged();
    void shearedJointFlagged();
    void shippedCharacterAgreesWithSkinningModules();
    void formatHasStableLayout();
};

void TestJointChain::bindPoseChainIsIdentity() {
    const Character c = twoJoints();
    const JointChain ch = jointChain(c, nullptr, 0.0, {}, 1);
    QVERIFY(!ch.localFromClip);
    QCOMPARE(ch.local.translation, glm::dvec3(1, 0, 0));  // j1 relative to j0
    QVERIFY(maxDiff(ch.skinning, glm::dmat4(1.0)) < 1e-15);
    QVERIFY(maxDiff(ch.inverseBind, rows({1, 0, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})) <
            1e-15);
    QCOMPARE(ch.determinant, 1.0);
    QVERIFY(!ch.scaled && !ch.sheared && !ch.mirrored);
    QVERIFY(ch.warnings.empty());
}

void TestJointChain::handComputedChain() {
    const Character c = twoJoints();
    const Animation clip = twoJointClip();
    const JointChain ch = jointChain(c, &clip, 0.5, kOnce, 1);
    QVERIFY(ch.localFromClip);
    QCOMPARE(ch.local.translation, glm::dvec3(2, 0, 0));
    QVERIFY(std::abs(ch.local.rotation.w - kH) < 1e-15 &&
            std::abs(ch.local.rotation.x - kH) < 1e-15);
    // Parent: T(1, 2, 3) Rz(90).
    const glm::dmat4 parent = rows({0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1});
    QVERIFY(maxDiff(ch.parentWorld, parent) < 1e-6);  // the pose is float
    // j1: position (1, 2, 3) + Rz90 (2, 0, 0) = (1, 4, 3); Rz90 Rx90 = [0 0 1; 1 0 0; 0 1 0].
    const glm::dmat4 world = rows({0, 0, 1, 1, 1, 0, 0, 4, 0, 1, 0, 3, 0, 0, 0, 1});
    QVERIFY(maxDiff(ch.world, world) < 1e-6);
    // Inverse bind T(-1, 0, 0); skinning = world T(-1, 0, 0): translation (1, 4, 3) - (0, 1, 0).
    QVERIFY(maxDiff(ch.inverseBind, rows({1, 0, 0, -1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})) <
            1e-15);
    QVERIFY(maxDiff(ch.skinning, rows({0, 0, 1, 1, 1, 0, 0, 3, 0, 1, 0, 3, 0, 0, 0, 1})) < 1e-6);
    QVERIFY(std::abs(ch.determinant - 1.0) < 1e-6);
    QVERIFY(!ch.scaled && !ch.sheared && !ch.mirrored);
    // Dual quaternion: r = Rz90 Rx90 = (1/2, 1/2, 1/2, 1/2) (w x y z), dual 1/2 (0, t) r with
    // t = (1, 3, 3): (0,t) r = (-t.r_v, r_w t + t x r_v) = (-7/2, 1/2, 5/2, 1/2).
    QVERIFY(glm::length(ch.dualReal - glm::dquat(0.5, 0.5, 0.5, 0.5)) < 1e-6);
    QVERIFY(glm::length(ch.dualDual - 0.5 * glm::dquat(-3.5, 0.5, 2.5, 0.5)) < 1e-6);
    // World space: the local transform is still the channels' at the time.
    const SampleOptions world_{false, Interpolation::Slerp, InterpolationSpace::World};
    QCOMPARE(jointChain(c, &clip, 0.5, world_, 0).local, jointChain(c, &clip, 0.5, kOnce, 0).local);
}

void TestJointChain::nearestReadsThePreviousKey() {
    const Character c = twoJoints();
    const Animation clip = twoJointClip();
    const SampleOptions nearest{false, Interpolation::Nearest, InterpolationSpace::Local};
    const JointChain ch = jointChain(c, &clip, 0.7, nearest, 0);
    QCOMPARE(ch.local.rotation, glm::dquat(1, 0, 0, 0));  // key 0, not 126 degrees
    QVERIFY(maxDiff(ch.world, rows({1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1})) < 1e-6);
}

void TestJointChain::scaledJointFlagged() {
    const Character c = twoJoints();
    const Animation clip = twoJointClip({2, 1, 1});
    const JointChain ch = jointChain(c, &clip, 0.5, kOnce, 1);
    QCOMPARE(ch.local.scale, glm::dvec3(2, 1, 1));
    QVERIFY(glm::length(ch.worldScale - glm::dvec3(2, 1, 1)) < 1e-6);
    QVERIFY(ch.scaled && !ch.sheared && !ch.mirrored);
    QVERIFY(std::abs(ch.determinant - 2.0) < 1e-6);
    QCOMPARE(ch.warnings.size(), size_t(1));
    // Scaled poses: still world * inverse(bind) = skinningMatrix() (its D * A split).
    Pose pose;
    sample(clip, 0.5, kOnce, pose);
    const AffineTransform s = skinningMatrix(c.bindPose, pose, 1);
    glm::dmat4 m(s.linear);
    m[3] = glm::dvec4(s.translation, 1.0);
    QVERIFY(maxDiff(ch.skinning, m) < 1e-12);
}

void TestJointChain::mirroredJointFlagged() {
    const Character c = twoJoints();
    const Animation clip = twoJointClip({-1, 1, 1});
    const JointChain ch = jointChain(c, &clip, 0.5, kOnce, 1);
    QVERIFY(std::abs(ch.determinant + 1.0) < 1e-6);
    QVERIFY(ch.mirrored && !ch.scaled && !ch.sheared);  // the axes keep length 1
    QCOMPARE(ch.warnings.size(), size_t(1));
    QVERIFY(ch.warnings[0].find("determinant") != std::string::npos);
}

void TestJointChain::shearedJointFlagged() {
    const Character c = twoJoints();
    // Parent scaled (2, 1, 1), child turned 45 about z: world columns S R =
    // (2 cos45, sin45, 0) and (-2 sin45, cos45, 0): lengths sqrt(2.5), cos = -1.5 / 2.5.
    const Animation clip = twoJointClip(glm::dvec3(1.0), {2, 1, 1}, 45.0);
    const JointChain ch = jointChain(c, &clip, 0.0, kOnce, 1);
    QVERIFY(ch.sheared && ch.scaled && !ch.mirrored);
    QVERIFY(glm::length(ch.worldScale - glm::dvec3(std::sqrt(2.5), std::sqrt(2.5), 1)) < 1e-6);
    QVERIFY(std::abs(ch.determinant - 2.0) < 1e-6);  // det S R = 2
    QCOMPARE(ch.warnings.size(), size_t(2));
    QVERIFY(ch.warnings[1].find("0.6000") != std::string::npos);
    const JointChain parent = jointChain(c, &clip, 0.0, kOnce, 0);
    QVERIFY(parent.scaled && !parent.sheared);
}

void TestJointChain::shippedCharacterAgreesWithSkinningModules() {
    Report report;
    std::optional<Character> body =
        loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(body, report.text().c_str());
    std::optional<Animation> clip =
        io::readAnimationFile(SKIN_SHIPPED_DATA_DIR "/anim/walk.animation",
                              body->skeleton.jointCount(), report, body->skeleton.parents());
    QVERIFY2(clip, report.text().c_str());
    const int joints = body->skeleton.jointCount();
    for (double t : {clip->keyTime(10), 0.5 * (clip->keyTime(10) + clip->keyTime(11))}) {
        Pose pose;
        sample(*clip, t, {}, pose);
        std::vector<float> dq(size_t(joints) * kDqsJointFloats);
        QVERIFY(computeDqsJointData(body->bindPose, pose, dq));
        for (int j = 0; j < joints; ++j) {
            const JointChain ch = jointChain(*body, &*clip, t, {}, j);
            const AffineTransform s = skinningMatrix(body->bindPose, pose, size_t(j));
            glm::dmat4 m(s.linear);
            m[3] = glm::dvec4(s.translation, 1.0);
            QVERIFY2(maxDiff(ch.skinning, m) < 1e-12, qPrintable(QString::number(j)));
            const float* r = &dq[size_t(j) * kDqsJointFloats];
            const glm::dquat real(r[3], r[0], r[1], r[2]), dual(r[7], r[4], r[5], r[6]);
            QVERIFY(glm::length(ch.dualReal - real) < 1e-6);  // float storage
            QVERIFY(glm::length(ch.dualDual - dual) < 1e-6);
            QVERIFY(!ch.scaled && !ch.sheared && !ch.mirrored);  // a rigid seed character
            // parentWorld * local gives world (Local space: the pose is their product).
            const glm::dmat4 local = glm::translate(glm::dmat4(1.0), ch.local.translation) *
                                     glm::dmat4(glm::mat3_cast(ch.local.rotation));
            QVERIFY(maxDiff(ch.parentWorld * local, ch.world) < 1e-5);
        }
    }
}

void TestJointChain::formatHasStableLayout() {
    const Character c = twoJoints();
    const Animation clip = twoJointClip();
    const std::string text = formatJointChain(c, jointChain(c, &clip, 0.5, kOnce, 1), true);
    QVERIFY2(text.rfind("joint 1 j1 (parent 0 j0) at 0.500000 s\nlocal (clip):\n", 0) == 0,
             text.c_str());
    QVERIFY(text.find("skinning = world * inverse bind:\n"
                      "  0.000000 0.000000 1.000000 1.000000\n"
                      "  1.000000 0.000000 0.000000 3.000000\n") != std::string::npos);
    QVERIFY(text.find("determinant 1.000000\n") != std::string::npos);
    QVERIFY(text.find("flags: none\n") != std::string::npos);
    QVERIFY(text.find("  real 0.500000 0.500000 0.500000 0.500000\n") != std::string::npos);
    QVERIFY(text.find("warnings: none\n") != std::string::npos);
    const std::string plain = formatJointChain(c, jointChain(c, &clip, 0.5, kOnce, 1), false);
    QVERIFY(plain.find("dual quaternion") == std::string::npos);
    const Animation mirrored = twoJointClip({-1, 1, 1});
    const std::string m = formatJointChain(c, jointChain(c, &mirrored, 0.5, kOnce, 1), false);
    QVERIFY(m.find("flags: mirrored\nwarnings:\n  - skinning matrix determinant -1.000000") !=
            std::string::npos);
    QVERIFY(formatJointChain(c, jointChain(c, nullptr, 0, {}, 0), false).find("(root)") !=
            std::string::npos);
}

QTEST_APPLESS_MAIN(TestJointChain)
#include "tst_joint_chain.moc"
