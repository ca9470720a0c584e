// fitBindPose: recovers known rigid bind transforms, and says when it cannot.

#include <QtTest>

#include "core/bind_pose_fit.h"
#include "core/io/skeleton_io.h"
#include "test_fixtures.h"

using namespace core;

namespace {

// Distance between two rotations, independent of the quaternion sign (q and -q are the
// same rotation). Not acos-based: acos near 1 turns float round-off into 1e-3 rad.
double rotationDistance(const glm::quat& a, const glm::quat& b) {
    const glm::vec4 va(a.x, a.y, a.z, a.w), vb(b.x, b.y, b.z, b.w);
    return std::min(glm::length(va - vb), glm::length(va + vb));
}

// A mesh whose vertices of joint j are the local points mapped by (rot[j], pos[j]).
SkinnedMesh meshFromTransforms(const std::vector<std::vector<glm::vec3>>& localPerJoint,
                               const Pose& bind) {
    RawMesh raw;
    raw.influencesPerVertex = 1;
    for (size_t j = 0; j < localPerJoint.size(); ++j) {
        for (const glm::vec3& l : localPerJoint[j]) {
            raw.positions.push_back(bind.positions[j] + bind.orientations[j] * l);
            raw.uvs.push_back({0, 0});
            raw.influences.push_back({static_cast<std::uint32_t>(j), 1.0f, l});
        }
    }
    Report report;
    auto mesh = buildMesh(std::move(raw), static_cast<int>(localPerJoint.size()), report);
    if (!mesh) qFatal("%s", report.text().c_str());
    return std::move(*mesh);
}

}  // namespace

class TestBindPoseFit : public QObject {
    Q_OBJECT
private slots:
    void recoversRandomTransforms();
    void recoversArmFromFlatMesh();
    void collinearPointsAreReported();
    void unusedJointSitsAtParent();
};

void TestBindPoseFit::recoversRandomTransforms() {
    std::mt19937 rng(7);
    const int joints = 6;
    const Pose bind = fixtures::randomPose(rng, joints);
    std::vector<std::vector<glm::vec3>> locals(joints);
    for (auto& pts : locals)
        for (int i = 0; i < 20; ++i) pts.push_back(fixtures::randomVec(rng, 0.3f));
    const SkinnedMesh mesh = meshFromTransforms(locals, bind);
    Report report;
    const BindPoseFit fit = fitBindPose(mesh, flatSkeleton(joints), report);
    QVERIFY2(!report.hasWarnings(), report.text().c_str());
    for (size_t j = 0; j < joints; ++j) {
        QVERIFY(glm::length(fit.pose.positions[j] - bind.positions[j]) < 1e-5f);
        QVERIFY(rotationDistance(fit.pose.orientations[j], bind.orientations[j]) < 1e-5);
        QVERIFY(fit.jointResiduals[j] < 1e-5f);
    }
}

void TestBindPoseFit::recoversArmFromFlatMesh() {
    // arm_flat.basemesh has no .skeleton: its bind pose must come out as arm.skeleton's.
    const Character flat = fixtures::loadArm("arm_flat.basemesh");
    QVERIFY(flat.bindPoseSource == BindPoseSource::FittedFromMesh);
    QVERIFY(flat.skeleton.isFlat());
    Report report;
    auto skel = io::readSkeletonFile(std::string(SKIN_TEST_DATA_DIR) + "/arm.skeleton", report);
    QVERIFY2(skel && skel->bindPose, report.text().c_str());
    for (size_t j = 0; j < 3; ++j) {
        QVERIFY(glm::length(flat.bindPose.positions[j] - skel->bindPose->positions[j]) < 1e-5f);
        QVERIFY(rotationDistance(flat.bindPose.orientations[j], skel->bindPose->orientations[j]) <
                1e-5);
    }
    QVERIFY(bindResidual(flat) < 1e-5f);
}

void TestBindPoseFit::collinearPointsAreReported() {
    Pose bind(1);
    bind.positions[0] = {1, 2, 3};
    const SkinnedMesh mesh = meshFromTransforms({{{0, 0, 0}, {0.1f, 0, 0}, {0.2f, 0, 0}}}, bind);
    Report report;
    const BindPoseFit fit = fitBindPose(mesh, flatSkeleton(1), report);
    QCOMPARE(fit.underdeterminedJoints, 1);
    QVERIFY(report.text().find("collinear") != std::string::npos);
    QVERIFY(fit.jointResiduals[0] < 1e-5f);  // any rotation about the line fits the points
}

void TestBindPoseFit::unusedJointSitsAtParent() {
    RawSkeleton raw{{"root", "tip"}, {-1, 0}};
    Report report;
    auto skeleton = buildSkeleton(raw, report);
    Pose bind(2);
    bind.positions[0] = {0, 1, 0};
    std::mt19937 rng(3);
    std::vector<std::vector<glm::vec3>> locals(1);
    for (int i = 0; i < 8; ++i) locals[0].push_back(fixtures::randomVec(rng, 0.3f));
    const SkinnedMesh mesh = meshFromTransforms(locals, bind);
    const BindPoseFit fit = fitBindPose(mesh, *skeleton, report);
    QCOMPARE(fit.unusedJoints, 1);
    QVERIFY(glm::length(fit.pose.positions[1] - glm::vec3(0, 1, 0)) < 1e-5f);
    QVERIFY(report.text().find("1 joints influence no vertex") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestBindPoseFit)
#include "tst_bind_pose_fit.moc"
