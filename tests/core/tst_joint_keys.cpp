// core::jointKeys: out-of-range joints first, then hand-built channels (union of the key
// times, holds told from changes, cubic spline values read past their tangents), then a
// seed clip where one joint holds still.

#include <QtTest>

#include "core/analysis/joint_keys.h"

using namespace core;

namespace {

Animation buildOrFail(RawClip raw) {
    Report report;
    auto clip = buildClip(std::move(raw), report, "test");
    if (!clip) qFatal("%s", report.text().c_str());
    return std::move(*clip);
}

}  // namespace

class TestJointKeys : public QObject {
    Q_OBJECT
private slots:
    void outOfRangeIsEmpty();
    void unionOfChannelsWithHolds();
    void cubicSplineComparesValuesNotTangents();
    void seedClipJointHoldingStill();
};

void TestJointKeys::outOfRangeIsEmpty() {
    RawClip raw;
    raw.duration = 1.0;
    raw.nodes.push_back(ClipNode{"root", -1, {}, {}, {}, {}});
    raw.jointNodes = {0};
    const Animation clip = buildOrFail(std::move(raw));
    QVERIFY(jointKeys(clip, -1).empty());
    QVERIFY(jointKeys(clip, 1).empty());
    QVERIFY(jointKeys(clip, 0).empty());  // no channel: the rest transform
}

void TestJointKeys::unionOfChannelsWithHolds() {
    // translation keys 0, 1, 2: (0,0,0) (0,0,0) (1,0,0); rotation keys 0.5, 1: equal.
    // Expected by hand: 0 changes (first), 0.5 changes (rotation's first), 1 holds (both
    // channels repeat their previous key), 2 changes.
    RawClip raw;
    raw.duration = 2.0;
    ClipNode node{"root", -1, {}, {}, {}, {}};
    node.translation.times = {0.0, 1.0, 2.0};
    node.translation.values = {glm::dvec3(0), glm::dvec3(0), glm::dvec3(1, 0, 0)};
    node.rotation.times = {0.5, 1.0};
    const glm::dquat q = glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
    node.rotation.values = {q, -q};  // the same rotation, other sign
    raw.nodes.push_back(node);
    raw.jointNodes = {0};
    const std::vector<JointKey> keys = jointKeys(buildOrFail(std::move(raw)), 0);
    QCOMPARE(keys.size(), size_t(4));
    const double times[] = {0.0, 0.5, 1.0, 2.0};
    const bool changes[] = {true, true, false, true};
    for (size_t i = 0; i < 4; ++i) {
        QCOMPARE(keys[i].time, times[i]);
        QCOMPARE(keys[i].changes, changes[i]);
    }
}

void TestJointKeys::cubicSplineComparesValuesNotTangents() {
    RawClip raw;
    raw.duration = 1.0;
    ClipNode node{"root", -1, {}, {}, {}, {}};
    node.translation.interpolation = ChannelInterpolation::CubicSpline;
    node.translation.times = {0.0, 1.0};
    // in-tangent, value, out-tangent per key: the values are equal, the tangents are not.
    node.translation.values = {glm::dvec3(5), glm::dvec3(2), glm::dvec3(-5),
                               glm::dvec3(9), glm::dvec3(2), glm::dvec3(3)};
    raw.nodes.push_back(node);
    raw.jointNodes = {0};
    const std::vector<JointKey> keys = jointKeys(buildOrFail(std::move(raw)), 0);
    QCOMPARE(keys.size(), size_t(2));
    QVERIFY(keys[0].changes);
    QVERIFY(!keys[1].changes);
}

void TestJointKeys::seedClipJointHoldingStill() {
    // Two joints; the root slides along x, its child keeps the same local transform.
    RawAnimation raw;
    for (int k = 0; k < 5; ++k) {
        Pose pose(2);
        pose.positions[0] = {0.1f * k, 0, 0};
        pose.positions[1] = {0.1f * k, 1, 0};
        raw.keys.push_back(pose);
    }
    Report report;
    const std::vector<int> parents{-1, 0};
    const auto clip = buildAnimation(std::move(raw), parents, report, "seed");
    QVERIFY(clip);
    const std::vector<JointKey> root = jointKeys(*clip, 0);
    const std::vector<JointKey> child = jointKeys(*clip, 1);
    QCOMPARE(root.size(), size_t(5));
    QCOMPARE(child.size(), size_t(5));
    for (size_t k = 0; k < 5; ++k) {
        QCOMPARE(root[k].time, static_cast<double>(k) / kDefaultKeyRate);
        QVERIFY(root[k].changes);
        QCOMPARE(child[k].changes, k == 0);
    }
}

QTEST_APPLESS_MAIN(TestJointKeys)
#include "tst_joint_keys.moc"
