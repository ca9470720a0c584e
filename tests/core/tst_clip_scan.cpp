// Clip scans (core/analysis/clip_scan.h): requests with a missing part, a clip of another
// joint count or an unprepared backend are refused with a message; two instances of one
// backend differ by exactly 0 at every time; linear blend vs dual quaternions on a twisted
// cylinder peak at the 180-degree key with the difference of the two methods' own
// double-precision references there, and only linear blend reports a collapse; progress
// and cancellation; compareAt() with and without a clip.

#include <QtTest>
#include <cmath>

#include "core/analysis/clip_scan.h"
#include "core/skinning/dqs.h"
#include "core/skinning/seed_form.h"
#include "cylinder_fixture.h"

using namespace core;

namespace {

const std::vector<float> kTwistKeys = {0, 45, 90, 135, 180, 135, 90, 45, 0};
constexpr double kPeakTime = 4.0 / 25.0;

std::unique_ptr<SkinningBackend> prepared(std::unique_ptr<SkinningBackend> b, const Character& c) {
    Report report;
    if (!b->prepare(c, report)) qFatal("%s", report.text().c_str());
    return b;
}

// The difference of two methods' references at `pose`, each rounded to float as a backend
// would store it.
DifferenceStats referenceDifference(const MethodModule& a, const MethodModule& b,
                                    const Character& c, const Pose& pose, double threshold) {
    std::vector<glm::dvec3> ra, rb;
    a.reference(c, pose, ra, nullptr);
    b.reference(c, pose, rb, nullptr);
    std::vector<glm::vec3> fa(ra.begin(), ra.end()), fb(rb.begin(), rb.end());
    return differenceStats(fa, fb, threshold);
}

struct Fixture {
    Character character = cylinder::make();
    Animation clip = cylinder::twistClip({}, 1, kTwistKeys);
    std::unique_ptr<SkinningBackend> lbs = prepared(makeCpuLbsSeedBackend(), character);
    std::unique_ptr<SkinningBackend> dqs = prepared(makeCpuDqsBackend(), character);

    ScanRequest request(SkinningBackend* a, SkinningBackend* b) const {
        ScanRequest r;
        r.character = &character;
        r.clip = &clip;
        r.a.backend = a;
        r.b.backend = b;
        r.times = scanTimes(clip, true);
        return r;
    }
};

}  // namespace

class TestClipScan : public QObject {
    Q_OBJECT
private slots:
    void refusesIncompleteRequests_data();
    void refusesIncompleteRequests();
    void refusesAnUnpreparedBackend();
    void refusesAClipOfAnotherJointCount();
    void identicalBackendsDifferByZero();
    void lbsVersusDqsPeaksAtTheHalfTurn();
    void progressAndCancel();
    void compareAtOneTime();
};

void TestClipScan::refusesIncompleteRequests_data() {
    QTest::addColumn<int>("missing");
    QTest::addColumn<QString>("message");
    QTest::newRow("no-character") << 0 << QString("no character");
    QTest::newRow("no-clip") << 1 << QString("no clip");
    QTest::newRow("no-backend-a") << 2 << QString("backend A is missing");
    QTest::newRow("no-backend-b") << 3 << QString("backend B is missing");
}

void TestClipScan::refusesIncompleteRequests() {
    QFETCH(int, missing);
    QFETCH(QString, message);
    Fixture f;
    ScanRequest r = f.request(f.lbs.get(), f.dqs.get());
    if (missing == 0) r.character = nullptr;
    if (missing == 1) r.clip = nullptr;
    if (missing == 2) r.a.backend = nullptr;
    if (missing == 3) r.b.backend = nullptr;
    Report report;
    const ScanResult result = scanClip(r, {}, report);
    QVERIFY(!result.ok);
    QVERIFY(result.points.empty());
    QVERIFY2(QString::fromStdString(report.firstError()).contains(message), report.text().c_str());
}

void TestClipScan::refusesAnUnpreparedBackend() {
    Fixture f;
    std::unique_ptr<SkinningBackend> fresh = makeCpuDqsBackend();
    Report report;
    const ScanResult result = scanClip(f.request(f.lbs.get(), fresh.get()), {}, report);
    QVERIFY(!result.ok);
    QVERIFY(result.points.empty());
    QVERIFY2(QString::fromStdString(report.firstError()).contains("cpu-dqs failed to skin"),
             report.text().c_str());
}

void TestClipScan::refusesAClipOfAnotherJointCount() {
    Fixture f;
    cylinder::Spec siblings;
    siblings.siblings = true;
    const Animation three = cylinder::twistClip(siblings, 2, kTwistKeys);  // 3 joints
    ScanRequest r = f.request(f.lbs.get(), f.dqs.get());
    r.clip = &three;
    Report report;
    QVERIFY(!scanClip(r, {}, report).ok);
    QVERIFY(report.hasErrors());
}

void TestClipScan::identicalBackendsDifferByZero() {
    Fixture f;
    std::unique_ptr<SkinningBackend> lbs2 = prepared(makeCpuLbsSeedBackend(), f.character);
    const ScanRequest r = f.request(f.lbs.get(), lbs2.get());
    Report report;
    const ScanResult result = scanClip(r, {}, report);
    QVERIFY2(result.ok && !result.cancelled, report.text().c_str());
    QCOMPARE(result.points.size(), r.times.size());
    QCOMPARE(result.points.size(), size_t(2 * kTwistKeys.size()));  // keys, mid-keys, loop
    for (size_t i = 0; i < r.times.size(); ++i) {
        QCOMPARE(result.points[i].time, r.times[i]);
        QCOMPARE(result.points[i].stats.maxDistance, 0.0);
        QCOMPARE(result.points[i].stats.vertexCount, f.character.mesh.vertexCount());
    }
    // The same method on both sides: the same collapse findings.
    QCOMPARE(result.collapseA.size(), result.collapseB.size());
}

void TestClipScan::lbsVersusDqsPeaksAtTheHalfTurn() {
    Fixture f;
    const ScanRequest r = f.request(f.lbs.get(), f.dqs.get());
    Report report;
    const ScanResult result = scanClip(r, {}, report);
    QVERIFY2(result.ok, report.text().c_str());
    const auto peak = std::max_element(result.points.begin(), result.points.end(),
                                       [](const ScanPoint& a, const ScanPoint& b) {
                                           return a.stats.maxDistance < b.stats.maxDistance;
                                       });
    QCOMPARE(peak->time, kPeakTime);
    const DifferenceStats want = referenceDifference(kLbsSeedMethod, kDqsMethod, f.character,
                                                     cylinder::twisted({}, 1, 180.0f), r.threshold);
    qInfo("peak at %.3f s: max %.6f m (references %.6f), RMS %.6f (%.6f)", peak->time,
          peak->stats.maxDistance, want.maxDistance, peak->stats.rmsDistance, want.rmsDistance);
    // At 180 degrees the rings of weight 1/2 sit on the axis under linear blend and at the
    // full radius under dual quaternions: ~0.1 m apart.
    QVERIFY(want.maxDistance > 0.09);
    QVERIFY(std::abs(peak->stats.maxDistance - want.maxDistance) < 1e-5);
    QVERIFY(std::abs(peak->stats.rmsDistance - want.rmsDistance) < 1e-5);
    QCOMPARE(peak->stats.aboveThreshold, want.aboveThreshold);
    QVERIFY(!result.collapseA.empty());
    QCOMPARE(result.collapseA.front().joint, 1);
    QVERIFY(result.collapseB.empty());
}

void TestClipScan::progressAndCancel() {
    Fixture f;
    const ScanRequest r = f.request(f.lbs.get(), f.dqs.get());
    std::vector<std::pair<int, int>> calls;
    ScanCallbacks callbacks;
    callbacks.progress = [&](int done, int total) { calls.push_back({done, total}); };
    callbacks.cancelled = [&] { return calls.size() == 3; };
    Report report;
    const ScanResult result = scanClip(r, callbacks, report);
    QVERIFY(result.ok && result.cancelled);
    QCOMPARE(result.points.size(), size_t(3));
    QCOMPARE(calls.size(), size_t(3));
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(calls[size_t(i)].first, i + 1);
        QCOMPARE(calls[size_t(i)].second, int(r.times.size()));
    }
    QVERIFY(!report.hasErrors());
}

void TestClipScan::compareAtOneTime() {
    Fixture f;
    const ScanSide a{f.lbs.get(), {}}, b{f.dqs.get(), {}};
    std::vector<glm::vec3> pa, pb;
    DifferenceStats stats;
    Report report;
    // Without a clip: the bind pose, where both methods give the bind shape.
    QVERIFY(compareAt(f.character, nullptr, 0.0, a, b, 0.001, pa, pb, stats, report));
    QCOMPARE(pa.size(), size_t(f.character.mesh.vertexCount()));
    QVERIFY(stats.maxDistance < 1e-6);
    QVERIFY(compareAt(f.character, &f.clip, kPeakTime, a, b, 0.001, pa, pb, stats, report));
    const DifferenceStats want = referenceDifference(kLbsSeedMethod, kDqsMethod, f.character,
                                                     cylinder::twisted({}, 1, 180.0f), 0.001);
    QVERIFY(std::abs(stats.maxDistance - want.maxDistance) < 1e-5);
    // A backend that is not prepared: false with a message.
    std::unique_ptr<SkinningBackend> fresh = makeCpuDqsBackend();
    QVERIFY(!compareAt(f.character, &f.clip, kPeakTime, a, {fresh.get(), {}}, 0.001, pa, pb, stats,
                       report));
    QVERIFY(report.hasErrors());
}

QTEST_APPLESS_MAIN(TestClipScan)
#include "tst_clip_scan.moc"
