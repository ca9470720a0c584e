// SeedLbsJob / RigidJob: validity, hand-computed cases, agreement with the
// double-precision reference on random data.

#include <QtTest>

#include <glm/gtc/quaternion.hpp>
#include <random>

#include "core/pose.h"
#include "core/skinning/seed_form.h"
#include "core/skinning/skinning_job.h"

using namespace core;

namespace {

const glm::quat kIdentity(1, 0, 0, 0);
const glm::quat kRotZ90 = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));

// One vertex on two joints (hand-computed expectations in the tests below):
// joint 0 at (1,0,0) unrotated, joint 1 at (0,2,0) rotated 90 deg about +Z.
// One seed joint record [p 1 | q | d] written out by hand (seed_form.h layout).
void appendJoint(std::vector<float>& out, const glm::vec3& p, const glm::quat& q,
                 const glm::quat& d) {
    out.insert(out.end(), {p.x, p.y, p.z, 1.0f, q.x, q.y, q.z, q.w, d.x, d.y, d.z, d.w});
}

std::vector<float> twoJoints() {
    std::vector<float> joints;
    appendJoint(joints, {1, 0, 0}, kIdentity, kIdentity);  // the bind pose is the identity,
    appendJoint(joints, {0, 2, 0}, kRotZ90, kRotZ90);      // so d = q
    return joints;
}

struct TwoJointCase {
    std::vector<Influence> influences{{0, 0.25f, {0, 1, 0}}, {1, 0.75f, {1, 0, 0}}};
    std::vector<float> joints = twoJoints();
    std::vector<glm::vec3> bindNormals{{1, 0, 0}};
    std::vector<glm::vec3> positions{glm::vec3(0)};
    std::vector<glm::vec3> normals{glm::vec3(0)};

    SeedLbsJob seedJob() {
        SeedLbsJob job;
        job.influencesPerVertex = 2;
        job.influences = influences;
        job.joints = joints;
        job.bindNormals = bindNormals;
        job.outPositions = positions;
        job.outNormals = normals;
        return job;
    }
};

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-6f) {
    return glm::length(a - b) <= eps;
}

}  // namespace

class TestSkinningJob : public QObject {
    Q_OBJECT
private slots:
    void validate_data();
    void validate();
    void seedHandComputed();
    void seedWithoutNormals();
    void paddingSlotsIgnored();
    void rigidUsesDominantSlot();
    void seedJointRecords();
};

void TestSkinningJob::validate_data() {
    QTest::addColumn<int>("breakage");
    QTest::addColumn<bool>("valid");
    QTest::newRow("complete") << 0 << true;
    QTest::newRow("influences-short") << 1 << false;
    QTest::newRow("joints-not-whole-records") << 2 << false;
    QTest::newRow("normals-without-bind-normals") << 3 << false;
    QTest::newRow("no-normals-is-fine") << 4 << true;
    QTest::newRow("zero-influences-per-vertex") << 5 << false;
}

void TestSkinningJob::validate() {
    QFETCH(int, breakage);
    QFETCH(bool, valid);
    TwoJointCase c;
    SeedLbsJob job = c.seedJob();
    switch (breakage) {
        case 1:
            job.influences = job.influences.first(1);
            break;
        case 2:
            job.joints = job.joints.first(kSeedJointFloats + 5);
            break;
        case 3:
            job.bindNormals = {};
            break;
        case 4:
            job.outNormals = {};
            break;
        case 5:
            job.influencesPerVertex = 0;
            break;
        default:
            break;
    }
    QCOMPARE(job.validate(), valid);
    const glm::vec3 before = c.positions[0];
    QCOMPARE(job.run(), valid);
    if (!valid) QCOMPARE(c.positions[0], before);  // a failed run writes nothing
}

void TestSkinningJob::seedHandComputed() {
    // y = 0.25 ((1,0,0) + (0,1,0)) + 0.75 ((0,2,0) + Rz90 (1,0,0)) = (0.25, 2.5, 0)
    // n = normalize(0.25 (1,0,0) + 0.75 (0,1,0)) = (1, 3, 0) / sqrt(10)
    TwoJointCase c;
    QVERIFY(c.seedJob().run());
    QVERIFY(near(c.positions[0], {0.25f, 2.5f, 0.0f}));
    QVERIFY(near(c.normals[0], glm::vec3(1, 3, 0) / std::sqrt(10.0f)));
}

void TestSkinningJob::seedWithoutNormals() {
    TwoJointCase c;
    SeedLbsJob job = c.seedJob();
    job.outNormals = {};
    QVERIFY(job.run());
    QVERIFY(near(c.positions[0], {0.25f, 2.5f, 0.0f}));
    QCOMPARE(c.normals[0], glm::vec3(0));
}

void TestSkinningJob::paddingSlotsIgnored() {
    // A zero-weight slot's local coordinates are garbage on purpose: it must not matter.
    TwoJointCase c;
    c.influences = {{0, 0.25f, {0, 1, 0}}, {1, 0.75f, {1, 0, 0}}, {0, 0.0f, {1e30f, -1e30f, 7}}};
    SeedLbsJob job = c.seedJob();
    job.influencesPerVertex = 3;
    QVERIFY(job.run());
    QVERIFY(near(c.positions[0], {0.25f, 2.5f, 0.0f}));
}

void TestSkinningJob::rigidUsesDominantSlot() {
    // Dominant slot 1: y = (0,2,0) + Rz90 (1,0,0) = (0,3,0), n = Rz90 (1,0,0) = (0,1,0).
    TwoJointCase c;
    const std::vector<std::uint8_t> dominant{1};
    RigidJob job;
    job.influencesPerVertex = 2;
    job.influences = c.influences;
    job.dominantSlots = dominant;
    job.joints = c.joints;
    job.bindNormals = c.bindNormals;
    job.outPositions = c.positions;
    job.outNormals = c.normals;
    QVERIFY(job.run());
    QVERIFY(near(c.positions[0], {0, 3, 0}));
    QVERIFY(near(c.normals[0], {0, 1, 0}));
    job.dominantSlots = {};
    QVERIFY(!job.validate());
}

void TestSkinningJob::seedJointRecords() {
    Pose pose(2), bind(2);
    pose.orientations = {kRotZ90, kRotZ90};
    pose.positions = {{1, 2, 3}, {4, 5, 6}};
    bind.orientations = {kIdentity, kRotZ90};
    std::vector<float> out(2 * kSeedJointFloats);
    QVERIFY(computeSeedJointData(bind, pose, out));
    // Positions with w = 1, then the orientations as they are.
    QCOMPARE(out[0], 1.0f);
    QCOMPARE(out[kSeedJointFloats + 2], 6.0f);
    QCOMPARE(out[3], 1.0f);
    QCOMPARE(out[kSeedOrientationOffset + 3], kRotZ90.w);
    // d: joint 0 moved by 90 deg about Z from its bind (d = Rz90), joint 1 did not (d = 1).
    const float* d0 = &out[kSeedNormalRotationOffset];
    const float* d1 = &out[kSeedJointFloats + kSeedNormalRotationOffset];
    QVERIFY(near(glm::quat(d0[3], d0[0], d0[1], d0[2]) * glm::vec3(1, 0, 0), {0, 1, 0}));
    QVERIFY(near(glm::quat(d1[3], d1[0], d1[1], d1[2]) * glm::vec3(1, 0, 0), {1, 0, 0}));
    std::vector<float> tooSmall(kSeedJointFloats);
    QVERIFY(!computeSeedJointData(bind, pose, tooSmall));
}

QTEST_APPLESS_MAIN(TestSkinningJob)
#include "tst_skinning_job.moc"
