// Deformation differences (core/analysis/deformation_difference.h) on hand-computed cases:
// empty input; identical arrays; a few vertices moved by known offsets (max, RMS, worst
// vertex, count above a strict threshold, lowest index on ties); the per-vertex distances
// agree with the position overload; and the scan times of 3-key clips, seed (looping past
// its last key or not) and file (looping over its own duration).

#include <QtTest>
#include <cmath>
#include <random>

#include "core/analysis/deformation_difference.h"
#include "core/animation.h"

using namespace core;

namespace {

std::vector<glm::vec3> randomPositions(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    std::vector<glm::vec3> p(static_cast<size_t>(n));
    for (glm::vec3& v : p) v = {u(rng), u(rng), u(rng)};
    return p;
}

// A seed clip of `keys` one-joint keys at 25 keys per second.
Animation seedClip(int keys) {
    RawAnimation raw;
    raw.name = "three";
    for (int k = 0; k < keys; ++k) {
        Pose p(1);
        p.positions[0] = glm::vec3(float(k), 0, 0);
        raw.keys.push_back(p);
    }
    Report report;
    std::optional<Animation> a = buildAnimation(std::move(raw), report);
    if (!a) qFatal("%s", report.text().c_str());
    return std::move(*a);
}

// A file clip: one node translated at keys 0, 1 and 3 s, duration 3 s.
Animation fileClip() {
    RawClip raw;
    raw.name = "file";
    raw.duration = 3.0;
    ClipNode node{"a", -1, {}, {}, {}, {}};
    node.translation = {
        ChannelInterpolation::Linear, {0.0, 1.0, 3.0}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}};
    raw.nodes.push_back(node);
    raw.jointNodes = {0};
    Report report;
    std::optional<Animation> a = buildClip(std::move(raw), report);
    if (!a) qFatal("%s", report.text().c_str());
    return std::move(*a);
}

void compareTimes(const std::vector<double>& got, const std::vector<double>& want) {
    QCOMPARE(got.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i)
        QVERIFY2(std::abs(got[i] - want[i]) < 1e-12,
                 qPrintable(QString("time %1: %2, expected %3").arg(i).arg(got[i]).arg(want[i])));
}

}  // namespace

class TestDeformationDifference : public QObject {
    Q_OBJECT
private slots:
    void emptyGivesTheDefaults();
    void identicalArraysGiveZero();
    void knownOffsets();
    void tiesKeepTheLowestIndexAndTheThresholdIsStrict();
    void distancesAgreeWithThePositionOverload();
    void scanTimesOfASeedClip();
    void scanTimesOfAFileClip();
    void scanTimesOfAOneKeyClip();
};

void TestDeformationDifference::emptyGivesTheDefaults() {
    const DifferenceStats s = differenceStats(std::span<const float>(), 0.001);
    QCOMPARE(s.maxDistance, 0.0);
    QCOMPARE(s.rmsDistance, 0.0);
    QCOMPARE(s.worstVertex, -1);
    QCOMPARE(s.aboveThreshold, 0);
    QCOMPARE(s.vertexCount, 0);
    const DifferenceStats p =
        differenceStats(std::span<const glm::vec3>(), std::span<const glm::vec3>(), 0.001);
    QCOMPARE(p.worstVertex, -1);
    QCOMPARE(p.vertexCount, 0);
}

void TestDeformationDifference::identicalArraysGiveZero() {
    const std::vector<glm::vec3> a = randomPositions(1000, 1);
    const DifferenceStats s = differenceStats(a, a, 0.0);
    QCOMPARE(s.maxDistance, 0.0);
    QCOMPARE(s.rmsDistance, 0.0);
    QCOMPARE(s.worstVertex, 0);  // every vertex ties at 0: the first
    QCOMPARE(s.aboveThreshold, 0);
    QCOMPARE(s.vertexCount, 1000);
}

void TestDeformationDifference::knownOffsets() {
    // Ten vertices; three moved: v2 by 3 mm, v5 by (3, 4, 0) mm = 5 mm, v7 by 2 mm.
    const std::vector<glm::vec3> a = randomPositions(10, 2);
    std::vector<glm::vec3> b = a;
    b[2] += glm::vec3(0.003f, 0, 0);
    b[5] += glm::vec3(0.003f, 0.004f, 0);
    b[7] += glm::vec3(0, 0, -0.002f);
    const DifferenceStats s = differenceStats(a, b, 0.0025);
    // Float positions of magnitude ~2 carry ~2.4e-7 of rounding per coordinate.
    QVERIFY(std::abs(s.maxDistance - 0.005) < 1e-6);
    QCOMPARE(s.worstVertex, 5);
    QVERIFY(std::abs(s.rmsDistance - std::sqrt((9e-6 + 25e-6 + 4e-6) / 10.0)) < 1e-6);
    QCOMPARE(s.aboveThreshold, 2);  // v2 and v5
    QCOMPARE(s.vertexCount, 10);
}

void TestDeformationDifference::tiesKeepTheLowestIndexAndTheThresholdIsStrict() {
    // Distances exactly 0.5, 0.25, 0.5 (representable exactly in float and double).
    const std::vector<glm::vec3> a(3, glm::vec3(0.0f));
    const std::vector<glm::vec3> b = {{0.5f, 0, 0}, {0, 0.25f, 0}, {0, 0, -0.5f}};
    const DifferenceStats s = differenceStats(a, b, 0.5);
    QCOMPARE(s.maxDistance, 0.5);
    QCOMPARE(s.worstVertex, 0);
    QCOMPARE(s.aboveThreshold, 0);  // 0.5 is not above 0.5
    QCOMPARE(differenceStats(a, b, 0.25).aboveThreshold, 2);
    QCOMPARE(s.rmsDistance, std::sqrt((0.25 + 0.0625 + 0.25) / 3.0));
}

void TestDeformationDifference::distancesAgreeWithThePositionOverload() {
    const std::vector<glm::vec3> a = randomPositions(500, 3);
    const std::vector<glm::vec3> b = randomPositions(500, 4);
    std::vector<float> d(a.size());
    vertexDistances(a, b, d);
    for (size_t i = 0; i < a.size(); ++i) {
        const double want =
            std::sqrt(std::pow(double(a[i].x) - b[i].x, 2) + std::pow(double(a[i].y) - b[i].y, 2) +
                      std::pow(double(a[i].z) - b[i].z, 2));
        QCOMPARE(d[i], float(want));
    }
    const DifferenceStats fromDistances = differenceStats(d, 1.0);
    const DifferenceStats fromPositions = differenceStats(a, b, 1.0);
    QVERIFY(std::abs(fromDistances.maxDistance - fromPositions.maxDistance) < 1e-6);
    QVERIFY(std::abs(fromDistances.rmsDistance - fromPositions.rmsDistance) < 1e-6);
    QCOMPARE(fromDistances.worstVertex, fromPositions.worstVertex);
    QCOMPARE(fromDistances.vertexCount, 500);
}

void TestDeformationDifference::scanTimesOfASeedClip() {
    // Keys at 0, 0.04, 0.08 s; looping blends the last key into the first until 0.12 s.
    const Animation clip = seedClip(3);
    compareTimes(scanTimes(clip, false), {0.0, 0.02, 0.04, 0.06, 0.08});
    compareTimes(scanTimes(clip, true), {0.0, 0.02, 0.04, 0.06, 0.08, 0.10});
}

void TestDeformationDifference::scanTimesOfAFileClip() {
    // A file's clip loops over its own duration, which ends at the last key: no extra time.
    const Animation clip = fileClip();
    compareTimes(scanTimes(clip, false), {0.0, 0.5, 1.0, 2.0, 3.0});
    compareTimes(scanTimes(clip, true), {0.0, 0.5, 1.0, 2.0, 3.0});
}

void TestDeformationDifference::scanTimesOfAOneKeyClip() {
    compareTimes(scanTimes(seedClip(1), true), {0.0});
    compareTimes(scanTimes(seedClip(1), false), {0.0});
}

QTEST_APPLESS_MAIN(TestDeformationDifference)
#include "tst_deformation_difference.moc"
