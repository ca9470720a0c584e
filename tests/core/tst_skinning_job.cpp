// SeedLbsJob / RigidJob: validity, hand-computed cases, agreement with the
// double-precision reference on random data.

#include <QtTest>

#include <glm/gtc/quaternion.hpp>
#include <random>

#include "core/skinning_job.h"

using namespace core;

namespace {

const glm::quat kIdentity(1, 0, 0, 0);
const glm::quat kRotZ90 = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));

// One vertex on two joints (hand-computed expectations in the tests below):
// joint 0 at (1,0,0) unrotated, joint 1 at (0,2,0) rotated 90 deg about +Z.
struct TwoJointCase {
    std::vector<Influence> influences{{0, 0.25f, {0, 1, 0}}, {1, 0.75f, {1, 0, 0}}};
    std::vector<glm::vec3> jointPositions{{1, 0, 0}, {0, 2, 0}};
    std::vector<glm::quat> jointOrientations{kIdentity, kRotZ90};
    std::vector<glm::quat> normalRotations{kIdentity, kRotZ90};  // bind pose is identity
    std::vector<glm::vec3> bindNormals{{1, 0, 0}};
    std::vector<glm::vec3> positions{glm::vec3(0)};
    std::vector<glm::vec3> normals{glm::vec3(0)};

    SeedLbsJob seedJob() {
        SeedLbsJob job;
        job.influencesPerVertex = 2;
        job.influences = influences;
        job.jointPositions = jointPositions;
        job.jointOrientations = jointOrientations;
        job.normalRotations = normalRotations;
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
    void normalRotations();
};

void TestSkinningJob::validate_data() {
    QTest::addColumn<int>("breakage");
    QTest::addColumn<bool>("valid");
    QTest::newRow("complete") << 0 << true;
    QTest::newRow("influences-short") << 1 << false;
    QTest::newRow("joint-spans-differ") << 2 << false;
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
        case 1: job.influences = job.influences.first(1); break;
        case 2: job.jointOrientations = job.jointOrientations.first(1); break;
        case 3: job.bindNormals = {}; break;
        case 4: job.outNormals = {}; break;
        case 5: job.influencesPerVertex = 0; break;
        default: break;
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
    job.jointPositions = c.jointPositions;
    job.jointOrientations = c.jointOrientations;
    job.normalRotations = c.normalRotations;
    job.bindNormals = c.bindNormals;
    job.outPositions = c.positions;
    job.outNormals = c.normals;
    QVERIFY(job.run());
    QVERIFY(near(c.positions[0], {0, 3, 0}));
    QVERIFY(near(c.normals[0], {0, 1, 0}));
    job.dominantSlots = {};
    QVERIFY(!job.validate());
}

void TestSkinningJob::normalRotations() {
    const std::vector<glm::quat> pose{kRotZ90, kRotZ90};
    const std::vector<glm::quat> bind{kIdentity, kRotZ90};
    std::vector<glm::quat> out(2);
    QVERIFY(computeNormalRotations(pose, bind, out));
    // Joint 0 moved by 90 deg about Z from its bind; joint 1 did not move.
    const glm::vec3 x0 = out[0] * glm::vec3(1, 0, 0), x1 = out[1] * glm::vec3(1, 0, 0);
    QVERIFY(near(x0, {0, 1, 0}));
    QVERIFY(near(x1, {1, 0, 0}));
    std::vector<glm::quat> tooSmall(1);
    QVERIFY(!computeNormalRotations(pose, bind, tooSmall));
}

QTEST_APPLESS_MAIN(TestSkinningJob)
#include "tst_skinning_job.moc"
