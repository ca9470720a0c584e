// core::applyJointEdits / eulerEditRotation: validity cases first (no edit changes nothing),
// then hand-computed chains, then a double-precision matrix forward-kinematics reference on
// a random tree (local transforms with the edit post-multiplied), then scale kept.

#include <QtTest>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "core/pose_edit.h"
#include "core/skeleton.h"

using namespace core;

Q_DECLARE_METATYPE(glm::vec3)

namespace {

Skeleton makeSkeleton(std::vector<int> parents) {
    RawSkeleton raw;
    for (size_t i = 0; i < parents.size(); ++i) raw.names.push_back("j" + std::to_string(i));
    raw.parents = std::move(parents);
    Report report;
    auto skeleton = buildSkeleton(raw, report, "test");
    Q_ASSERT(skeleton);
    return std::move(*skeleton);
}

// Root at the origin, then one joint every metre along +x, identity orientations.
Pose straightChain(int joints) {
    Pose pose(joints);
    for (int j = 0; j < joints; ++j) pose.positions[static_cast<size_t>(j)] = {float(j), 0, 0};
    return pose;
}

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tolerance)));
}

// Same rotation (either sign of the quaternion).
bool sameRotation(const glm::quat& a, const glm::dquat& b, double tolerance = 1e-5) {
    return 1.0 - std::abs(glm::dot(glm::dquat(a), b)) < tolerance;
}

glm::dmat4 worldMatrix(const glm::dvec3& position, const glm::dquat& orientation) {
    return glm::translate(glm::dmat4(1.0), position) * glm::mat4_cast(orientation);
}

}  // namespace

class TestPoseEdit : public QObject {
    Q_OBJECT
private slots:
    void noEditLeavesThePoseBitForBit();
    void eulerOrderIsIntrinsicXyz();
    void rootEditTurnsTheWholeChain();
    void middleEditMovesOnlyItsSubtree();
    void matchesLocalMatrixReference();
    void reusedScratchGivesTheSamePose();
    void keepsScale();
    void eulerDegreesRoundTrip_data();
    void eulerDegreesRoundTrip();
    void worldRotationBecomesAnEdit();
};

void TestPoseEdit::noEditLeavesThePoseBitForBit() {
    const Skeleton skeleton = makeSkeleton({-1, 0, 1, 0});
    Pose pose = straightChain(4);
    pose.orientations[2] = glm::normalize(glm::quat(0.9f, 0.1f, -0.3f, 0.2f));
    const Pose before = pose;
    applyJointEdits(skeleton, {}, pose);
    QCOMPARE(pose, before);
    const std::vector<glm::vec3> zeros(4, glm::vec3(0.0f));
    applyJointEdits(skeleton, zeros, pose);
    QCOMPARE(pose, before);
    QVERIFY(isNoEdit(glm::vec3(0.0f)));
    QVERIFY(!isNoEdit(glm::vec3(0.0f, 1e-6f, 0.0f)));
}

void TestPoseEdit::eulerOrderIsIntrinsicXyz() {
    // Hand-computed: Rx(90) * Ry(90) takes +z to +x (Ry) then keeps it (Rx), and +x to -z
    // (Ry) then to +y (Rx: (x, y, z) -> (x, -z, y)).
    const glm::quat r = eulerEditRotation({90.0f, 90.0f, 0.0f});
    QVERIFY(near(r * glm::vec3(0, 0, 1), {1, 0, 0}));
    QVERIFY(near(r * glm::vec3(1, 0, 0), {0, 1, 0}));
    QVERIFY(near(eulerEditRotation({0, 0, 90}) * glm::vec3(1, 0, 0), {0, 1, 0}));
    QCOMPARE(glm::length(eulerEditRotation({12.0f, -170.0f, 33.0f})), 1.0f);
}

void TestPoseEdit::rootEditTurnsTheWholeChain() {
    const Skeleton skeleton = makeSkeleton({-1, 0, 1});
    Pose pose = straightChain(3);
    const std::vector<glm::vec3> edits{{0, 0, 90}, {0, 0, 0}, {0, 0, 0}};
    applyJointEdits(skeleton, edits, pose);
    QVERIFY(near(pose.positions[0], {0, 0, 0}));
    QVERIFY(near(pose.positions[1], {0, 1, 0}));
    QVERIFY(near(pose.positions[2], {0, 2, 0}));
    const glm::dquat quarter = glm::angleAxis(glm::radians(90.0), glm::dvec3(0, 0, 1));
    for (const glm::quat& q : pose.orientations) QVERIFY(sameRotation(q, quarter));
}

void TestPoseEdit::middleEditMovesOnlyItsSubtree() {
    //  0 - 1 - 2      edit joint 1 by -90 degrees about z:
    //   \             joint 2 goes from (2,0,0) to (1,-1,0); 0 and 3 do not move.
    //    3 at (0,0,1)
    const Skeleton skeleton = makeSkeleton({-1, 0, 1, 0});
    Pose pose = straightChain(3);
    pose.resize(4);
    pose.positions[3] = {0, 0, 1};
    const Pose before = pose;
    const std::vector<glm::vec3> edits{{0, 0, 0}, {0, 0, -90}, {0, 0, 0}, {0, 0, 0}};
    applyJointEdits(skeleton, edits, pose);
    QCOMPARE(pose.positions[0], before.positions[0]);
    QCOMPARE(pose.orientations[0], before.orientations[0]);
    QCOMPARE(pose.positions[3], before.positions[3]);
    QCOMPARE(pose.orientations[3], before.orientations[3]);
    QVERIFY(near(pose.positions[1], {1, 0, 0}));
    QVERIFY(near(pose.positions[2], {1, -1, 0}));
}

void TestPoseEdit::matchesLocalMatrixReference() {
    // A random tree whose parents are listed after some children, a random rigid pose and
    // random edits on half the joints. Reference: local matrices L = inverse(W_parent) W in
    // double, the edit post-multiplied (L * R), forward kinematics by matrix products.
    const std::vector<int> parents{3, 0, 0, -1, 1, 1, 2, 6, 3, 8};
    const Skeleton skeleton = makeSkeleton(parents);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const int n = static_cast<int>(parents.size());
    Pose pose(n);
    std::vector<glm::vec3> edits(static_cast<size_t>(n), glm::vec3(0.0f));
    for (size_t j = 0; j < parents.size(); ++j) {
        pose.positions[j] = {unit(rng), unit(rng), unit(rng)};
        pose.orientations[j] =
            glm::normalize(glm::quat(unit(rng) + 1.5f, unit(rng), unit(rng), unit(rng)));
        if (j % 2 == 0) edits[j] = {170.0f * unit(rng), 80.0f * unit(rng), 170.0f * unit(rng)};
    }
    std::vector<glm::dmat4> world(parents.size()), edited(parents.size());
    for (size_t j = 0; j < parents.size(); ++j)
        world[j] = worldMatrix(pose.positions[j], glm::dquat(pose.orientations[j]));
    for (const int joint : skeleton.topologicalOrder()) {
        const auto j = static_cast<size_t>(joint);
        const int p = parents[j];
        const glm::dmat4 local =
            p < 0 ? world[j] : glm::inverse(world[static_cast<size_t>(p)]) * world[j];
        const glm::dvec3 e = glm::radians(glm::dvec3(edits[j]));
        const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), e.x, {1, 0, 0}) *
                             glm::rotate(glm::dmat4(1.0), e.y, {0, 1, 0}) *
                             glm::rotate(glm::dmat4(1.0), e.z, {0, 0, 1});
        edited[j] = (p < 0 ? glm::dmat4(1.0) : edited[static_cast<size_t>(p)]) * local * r;
    }
    applyJointEdits(skeleton, edits, pose);
    for (size_t j = 0; j < parents.size(); ++j) {
        QVERIFY2(near(pose.positions[j], glm::vec3(edited[j][3]), 2e-5f),
                 qPrintable(QString::number(j)));
        QVERIFY2(sameRotation(pose.orientations[j], glm::quat_cast(glm::dmat3(edited[j])), 1e-6),
                 qPrintable(QString::number(j)));
    }
}

// A scratch kept across calls (the Session keeps one per frame) and across skeletons of
// other sizes: the same pose as fresh arrays give, bit for bit, hand-checked on the chain.
void TestPoseEdit::reusedScratchGivesTheSamePose() {
    JointEditScratch scratch;
    const Skeleton big = makeSkeleton({-1, 0, 1, 2, 3});
    const std::vector<glm::vec3> bigEdits{{0, 0, 90}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    Pose first = straightChain(5);
    applyJointEdits(big, bigEdits, first, scratch);  // every joint carried: all marked moved
    QVERIFY(near(first.positions[4], {0, 4, 0}));    // the chain turned onto +y
    // A smaller skeleton whose root is not edited: nothing of the last call may carry over.
    const Skeleton small = makeSkeleton({-1, 0, 1});
    const std::vector<glm::vec3> smallEdits{{0, 0, 0}, {0, 0, 90}, {0, 0, 0}};
    Pose reused = straightChain(3);
    Pose fresh = straightChain(3);
    applyJointEdits(small, smallEdits, reused, scratch);
    applyJointEdits(small, smallEdits, fresh);
    QVERIFY(reused == fresh);
    QCOMPARE(reused.positions[0], glm::vec3(0, 0, 0));  // the root stays bit for bit
    QVERIFY(near(reused.positions[2], {1, 1, 0}));      // joint 1 turned its child about z
    QCOMPARE(scratch.turn.size(), size_t(3));
}

void TestPoseEdit::keepsScale() {
    const Skeleton skeleton = makeSkeleton({-1, 0});
    Pose pose = straightChain(2);
    pose.scales = {glm::mat3(2.0f), glm::mat3(0.5f)};
    const std::vector<glm::vec3> edits{{30, 0, 0}, {0, 45, 0}};
    applyJointEdits(skeleton, edits, pose);
    QCOMPARE(pose.scales[0], glm::mat3(2.0f));
    QCOMPARE(pose.scales[1], glm::mat3(0.5f));
    // The child rides on its parent's rotation about x: it stays on the x axis.
    QVERIFY(near(pose.positions[1], {1, 0, 0}));
}

void TestPoseEdit::eulerDegreesRoundTrip_data() {
    QTest::addColumn<glm::vec3>("degrees");
    QTest::newRow("zero") << glm::vec3(0.0f);
    QTest::newRow("x") << glm::vec3(30.0f, 0.0f, 0.0f);
    QTest::newRow("mixed") << glm::vec3(40.0f, -25.0f, 110.0f);
    QTest::newRow("large") << glm::vec3(-170.0f, 80.0f, 175.0f);
    QTest::newRow("gimbal") << glm::vec3(0.0f, 90.0f, 20.0f);
}

void TestPoseEdit::eulerDegreesRoundTrip() {
    QFETCH(glm::vec3, degrees);
    const glm::quat r = eulerEditRotation(degrees);
    const glm::vec3 back = eulerEditDegrees(r);
    QVERIFY2(sameRotation(eulerEditRotation(back), glm::dquat(r), 1e-6),
             qPrintable(QString("%1 %2 %3").arg(back.x).arg(back.y).arg(back.z)));
    // Away from the gimbal lock the angles themselves come back.
    if (std::abs(degrees.y) < 89.0f) QVERIFY(near(back, degrees, 1e-3f));
}

void TestPoseEdit::worldRotationBecomesAnEdit() {
    // A joint posed at orientation q (with edit e) turned by W in world space must end at
    // W * q once the new edit is applied on its base orientation.
    const glm::quat base = glm::normalize(glm::quat(0.8f, 0.1f, -0.5f, 0.3f));
    const glm::vec3 edit(20.0f, -10.0f, 35.0f);
    const glm::quat current = base * eulerEditRotation(edit);
    const glm::quat world =
        glm::angleAxis(glm::radians(50.0f), glm::normalize(glm::vec3(1, 2, -1)));
    const glm::vec3 next = editAfterWorldRotation(current, edit, world);
    QVERIFY(sameRotation(base * eulerEditRotation(next), glm::dquat(world * current), 1e-6));
    // No world rotation: the same edit.
    QVERIFY(near(editAfterWorldRotation(current, edit, glm::quat(1, 0, 0, 0)), edit, 1e-3f));
}

QTEST_APPLESS_MAIN(TestPoseEdit)
#include "tst_pose_edit.moc"
