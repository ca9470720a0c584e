// ui::Comparison, the Compare panel's state, on a Session without a window: defaults and
// setters that emit only on change, the work done only while needed, the live figures
// against the methods' double-precision references and against backends created here,
// the blending rule, a backend's refusal, CPU vs GPU (read back from the GPU), and the
// volume change field. GPU backends need a display (xvfb-run in CI: label gl).

#include <QApplication>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "compare_test_support.h"
#include "core/analysis/volume_change.h"
#include "core/sampling.h"
#include "core/skinning/dqs.h"
#include "core/skinning/seed_form.h"
#include "test_config.h"
#include "ui/comparison.h"
#include "ui/internal/deformation_probe.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

using Mode = ui::Session::DisplayMode;

QString shipped(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}
QString data(const char* file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + QLatin1String(file);
}

bool openTwist(ui::Session& session) {
    session.document()->openCharacter(shipped("mesh/body.basemesh"),
                                      {shipped("anim/twist.animation")});
    return session.document()->waitForIdle() && session.document()->hasCharacter() &&
           session.currentClip() == 0;
}

// The largest |a - b| over the vertices, in double.
double maxDistance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, glm::length(a[i] - b[i]));
    return worst;
}

// `name` deformed here, by a backend of the registry created for the test (not the probe).
std::vector<glm::vec3> skinHere(const ui::Session& session, const char* name,
                                const core::Pose& pose) {
    auto backend = session.backends().create(name);
    core::Report report;
    if (!backend || !backend->prepare(*session.document()->character(), report)) return {};
    std::vector<glm::vec3> out(
        static_cast<std::size_t>(session.document()->character()->mesh.vertexCount()));
    if (!backend->skin(pose, out, {})) return {};
    return out;
}

}  // namespace

class TestComparison : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    // Validity.
    void defaultsAndPartners();
    void followsSessionBackendUntilChosen();
    void settersEmitOnlyOnChange();
    void idleUntilNeeded();
    // Results.
    void lbsVersusDqsMatchesReferences();
    void identicalBackendsGiveZero();
    void followsTime();
    void thresholdCountsByHand();
    void oneBurstOneRecomputation();
    void spacesSampleTheClipAlone();
    void refusalIsAnErrorNotACrash();
    void cpuVersusGpuReadBack();
    void volumeFieldOfTheActiveMethod();

private:
    QTemporaryDir m_settingsDir;
};

void TestComparison::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_comparison"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestComparison::defaultsAndPartners() {
    ui::Session session;
    ui::Comparison& c = *session.comparison();
    QCOMPARE(c.backendA(), QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(c.backendB(), QStringLiteral("cpu-dqs"));
    QCOMPARE(c.thresholdMm(), 1.0);
    QVERIFY(c.isAutoRange());
    QVERIFY(!c.isGhostVisible());
    QVERIFY(!c.isActive());
    QCOMPARE(c.spaceA(), core::InterpolationSpace::Local);
    const core::BackendRegistry& r = session.backends();
    QCOMPARE(ui::Comparison::partnerOf(r, "gpu-lbs-seed"), QStringLiteral("gpu-dqs"));
    QCOMPARE(ui::Comparison::partnerOf(r, "gpu-dqs"), QStringLiteral("gpu-lbs-seed"));
    QCOMPARE(ui::Comparison::partnerOf(r, "cpu-dqs"), QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(ui::Comparison::partnerOf(r, "cpu-rigid"), QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(ui::Comparison::partnerOf(r, "no-such"), QStringLiteral("no-such"));
    // Without a character: no figures, no error.
    c.setPanelVisible(true);
    QCOMPARE(c.stats().vertexCount, 0);
    QVERIFY(c.distances().empty());
    QVERIFY(c.errorString().isEmpty());
}

void TestComparison::followsSessionBackendUntilChosen() {
    ui::Session session;
    ui::Comparison& c = *session.comparison();
    QSignalSpy a(&c, &ui::Comparison::backendAChanged);
    session.setBackendName(QStringLiteral("gpu-dqs"));
    QCOMPARE(c.backendA(), QStringLiteral("gpu-dqs"));
    QCOMPARE(c.backendB(), QStringLiteral("gpu-lbs-seed"));
    QCOMPARE(a.count(), 1);
    c.setBackendB(QStringLiteral("cpu-dqs"));  // chosen: the session no longer leads
    session.setBackendName(QStringLiteral("cpu-rigid"));
    QCOMPARE(c.backendA(), QStringLiteral("gpu-dqs"));
    QCOMPARE(c.backendB(), QStringLiteral("cpu-dqs"));
}

void TestComparison::settersEmitOnlyOnChange() {
    ui::Session session;
    ui::Comparison& c = *session.comparison();
    QSignalSpy a(&c, &ui::Comparison::backendAChanged);
    QSignalSpy space(&c, &ui::Comparison::spaceBChanged);
    QSignalSpy threshold(&c, &ui::Comparison::thresholdChanged);
    QSignalSpy range(&c, &ui::Comparison::rangeMaxChanged);
    QSignalSpy autoRange(&c, &ui::Comparison::autoRangeChanged);
    QSignalSpy ghost(&c, &ui::Comparison::ghostVisibleChanged);
    for (int i = 0; i < 2; ++i) {
        c.setBackendA(QStringLiteral("cpu-rigid"));
        c.setSpaceB(core::InterpolationSpace::World);
        c.setThresholdMm(2.5);
        c.setRangeMaxMm(40.0);
        c.setAutoRange(false);
        c.setGhostVisible(true);
    }
    c.setBackendA(QStringLiteral("no-such-backend"));  // ignored
    c.setThresholdMm(std::nan(""));                    // ignored
    c.setRangeMaxMm(0.0);                              // ignored
    c.setThresholdMm(-3.0);                            // clamped to 0
    QCOMPARE(c.backendA(), QStringLiteral("cpu-rigid"));
    QCOMPARE(c.rangeMaxMm(), 40.0);
    QCOMPARE(c.thresholdMm(), 0.0);
    QCOMPARE(a.count(), 1);
    QCOMPARE(space.count(), 1);
    QCOMPARE(threshold.count(), 2);
    QCOMPARE(range.count(), 1);
    QCOMPARE(autoRange.count(), 1);
    QCOMPARE(ghost.count(), 1);
    QVERIFY(c.isActive());  // the ghost needs B's positions
}

void TestComparison::idleUntilNeeded() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    QSignalSpy results(&c, &ui::Comparison::resultsChanged);
    session.setTime(2.0);
    QTest::qWait(20);
    QCOMPARE(results.count(), 0);
    QCOMPARE(c.stats().vertexCount, 0);        // nobody looks: nothing computed
    session.setDisplayMode(Mode::Difference);  // the heatmap needs it
    QVERIFY(c.isActive());
    QTRY_COMPARE(results.count(), 1);
    QCOMPARE(c.stats().vertexCount, session.document()->character()->mesh.vertexCount());
    session.setDisplayMode(Mode::Shaded);
    QVERIFY(!c.isActive());
    c.setPanelVisible(true);
    QVERIFY(c.isActive());
}

void TestComparison::lbsVersusDqsMatchesReferences() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    session.setTime(2.0);  // both forearms twisted by 180 degrees
    const core::DifferenceStats s = c.stats();
    QVERIFY2(c.errorString().isEmpty(), qPrintable(c.errorString()));
    QCOMPARE(s.vertexCount, session.document()->character()->mesh.vertexCount());
    QVERIFY2(s.maxDistance > 0.01, qPrintable(QString::number(s.maxDistance)));
    qInfo(
        "twist at 2 s, cpu-lbs-seed vs cpu-dqs: max %.2f mm at vertex %d, RMS %.2f mm, %d above 1 "
        "mm",
        s.maxDistance * 1e3, s.worstVertex, s.rmsDistance * 1e3, s.aboveThreshold);
    // The methods' references, in double, agree to float precision.
    std::vector<glm::dvec3> lbs, dqs;
    core::kLbsSeedMethod.reference(*session.document()->character(), session.pose(), lbs, nullptr);
    core::kDqsMethod.reference(*session.document()->character(), session.pose(), dqs, nullptr);
    QVERIFY(std::abs(s.maxDistance - maxDistance(lbs, dqs)) < 1e-4);
    // And the worst vertex is the one the references put farthest apart (within float).
    const auto w = static_cast<std::size_t>(s.worstVertex);
    QVERIFY(glm::length(lbs[w] - dqs[w]) > maxDistance(lbs, dqs) - 1e-4);
    // RMS by hand from the distances.
    double sum = 0.0;
    for (float d : c.distances()) sum += double(d) * d;
    QVERIFY(std::abs(s.rmsDistance - std::sqrt(sum / s.vertexCount)) < 1e-9);
    QVERIFY(s.rmsDistance > 0.0 && s.rmsDistance < s.maxDistance);
    // Display range: auto spans 0 .. the largest distance.
    QCOMPARE(c.displayMaxMetres(), s.maxDistance);
    c.setAutoRange(false);
    c.setRangeMaxMm(5.0);
    QCOMPARE(c.displayMaxMetres(), 0.005);
}

void TestComparison::identicalBackendsGiveZero() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    c.setBackendB(QStringLiteral("cpu-lbs-seed"));
    session.setTime(2.0);
    QCOMPARE(c.stats().maxDistance, 0.0);
    QCOMPARE(c.stats().aboveThreshold, 0);
    QCOMPARE(c.displayMaxMetres(), ui::Comparison::kMinimumRangeMetres);
}

void TestComparison::followsTime() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    session.setTime(0.0);  // the bind pose: both methods give the bind shape
    QVERIFY2(c.stats().maxDistance < 1e-5, qPrintable(QString::number(c.stats().maxDistance)));
    session.setTime(2.0);
    QVERIFY(c.stats().maxDistance > 0.01);
    session.setTime(1.0);  // 90 degrees: in between
    const double half = c.stats().maxDistance;
    session.setTime(2.0);
    QVERIFY(half > 1e-4 && half < c.stats().maxDistance);
}

void TestComparison::thresholdCountsByHand() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    session.setTime(2.0);
    for (double mm : {0.0, 1.0, 10.0}) {
        c.setThresholdMm(mm);
        int above = 0;
        for (float d : c.distances()) above += double(d) > mm / 1000.0;
        QCOMPARE(c.stats().aboveThreshold, above);
    }
    QVERIFY(c.stats().aboveThreshold > 0);  // 10 mm apart somewhere at 180 degrees
}

void TestComparison::oneBurstOneRecomputation() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    QTest::qWait(20);
    QSignalSpy results(&c, &ui::Comparison::resultsChanged);
    const std::uint64_t before = c.resultVersion();
    session.setTime(0.5);
    session.setTime(1.5);
    c.setBackendB(QStringLiteral("cpu-rigid"));
    QTRY_COMPARE(results.count(), 1);
    QTest::qWait(20);
    QCOMPARE(results.count(), 1);
    QVERIFY(c.resultVersion() != before);
    const std::uint64_t after = c.resultVersion();
    QCOMPARE(c.resultVersion(), after);  // reading does not recompute
}

void TestComparison::spacesSampleTheClipAlone() {
    ui::Session session;
    session.document()->openCharacter(
        shipped("mesh/body.basemesh"),
        {shipped("anim/twist.animation"), shipped("anim/wave.animation")});
    QVERIFY(session.document()->waitForIdle() && session.document()->clips().size() == 2);
    session.setCurrentClip(1);  // wave: its arm swings, where world and local slerp part
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    c.setBackendB(QStringLiteral("cpu-lbs-seed"));  // same method: only the poses differ
    session.setTime(1.37);                          // between keys
    session.setBlendClip(0);
    session.setBlendWeight(0.5);
    // Both in the Session's space: its blended pose, the same on both sides.
    QCOMPARE(c.stats().maxDistance, 0.0);
    QVERIFY(!c.blendIgnored());
    std::vector<glm::vec3> blended = skinHere(session, "cpu-lbs-seed", session.pose());
    QVERIFY(!blended.empty());
    QVERIFY(std::equal(blended.begin(), blended.end(), c.positionsA().begin()));
    // B in world space: both sample the current clip alone, each in its space.
    c.setSpaceB(core::InterpolationSpace::World);
    QVERIFY(c.blendIgnored());
    core::Pose local, world;
    core::sample(*session.currentAnimation(), session.time(),
                 {session.isLooping(), session.interpolation(), core::InterpolationSpace::Local},
                 local);
    core::sample(*session.currentAnimation(), session.time(),
                 {session.isLooping(), session.interpolation(), core::InterpolationSpace::World},
                 world);
    const std::vector<glm::vec3> a = skinHere(session, "cpu-lbs-seed", local);
    const std::vector<glm::vec3> b = skinHere(session, "cpu-lbs-seed", world);
    double expected = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        expected = std::max(expected, double(glm::length(a[i] - b[i])));
    QVERIFY2(expected > 1e-5, qPrintable(QString::number(expected)));
    QVERIFY(std::abs(c.stats().maxDistance - expected) < 1e-6);
    QVERIFY(std::equal(a.begin(), a.end(), c.positionsA().begin()));  // the blend left out
}

void TestComparison::refusalIsAnErrorNotACrash() {
    QTemporaryDir dir;
    const QString scattered = writeScatteredArm(dir);
    QVERIFY(!scattered.isEmpty());
    ui::Session session;  // its influences disagree with one bind position: DQS refuses
    session.document()->openCharacter(scattered, {data("arm_bend.animation")});
    QVERIFY(session.document()->waitForIdle() && session.document()->hasCharacter());
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    QCOMPARE(c.backendB(), QStringLiteral("cpu-dqs"));
    QVERIFY2(c.errorString().startsWith(QStringLiteral("cpu-dqs: ")), qPrintable(c.errorString()));
    QVERIFY2(c.errorString().contains(QStringLiteral("bind residual")),
             qPrintable(c.errorString()));
    QCOMPARE(c.stats().vertexCount, 0);
    QVERIFY(c.distances().empty() && c.positionsB().empty());
    c.setBackendB(QStringLiteral("cpu-lbs-seed-scalar"));  // the seed form deforms it
    QVERIFY(c.errorString().isEmpty());
    QCOMPARE(c.stats().vertexCount, session.document()->character()->mesh.vertexCount());
}

void TestComparison::cpuVersusGpuReadBack() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    c.setPanelVisible(true);
    c.setBackendA(QStringLiteral("cpu-lbs-seed"));
    c.setBackendB(QStringLiteral("gpu-lbs-seed"));
    session.setTime(2.0);
    QVERIFY2(c.errorString().isEmpty(), qPrintable(c.errorString()));
    QVERIFY(session.deformationProbe().isGpu("gpu-lbs-seed"));
    QCOMPARE(c.stats().vertexCount, session.document()->character()->mesh.vertexCount());
    QVERIFY2(c.stats().maxDistance < 1e-4, qPrintable(QString::number(c.stats().maxDistance)));
    qInfo("twist at 2 s, cpu-lbs-seed vs gpu-lbs-seed: max %.3g mm, RMS %.3g mm",
          c.stats().maxDistance * 1e3, c.stats().rmsDistance * 1e3);
    // B is a deformation, not the bind shape: the forearms moved.
    const std::vector<glm::vec3> cpu = skinHere(session, "cpu-lbs-seed", session.pose());
    const auto w = static_cast<std::size_t>(c.stats().worstVertex);
    QVERIFY(glm::length(c.positionsB()[w] - cpu[w]) < 1e-4f);
    double moved = 0.0;
    const auto bind = session.document()->character()->mesh.positions();
    for (std::size_t i = 0; i < bind.size(); ++i)
        moved = std::max(moved, double(glm::length(c.positionsB()[i] - bind[i])));
    QVERIFY(moved > 0.01);
    // GPU against GPU of the other method: the twist difference again.
    c.setBackendA(QStringLiteral("gpu-dqs"));
    QVERIFY2(c.errorString().isEmpty(), qPrintable(c.errorString()));
    QVERIFY(c.stats().maxDistance > 0.01);
}

void TestComparison::volumeFieldOfTheActiveMethod() {
    ui::Session session;
    QVERIFY(openTwist(session));
    ui::Comparison& c = *session.comparison();
    const auto n = static_cast<std::size_t>(session.document()->character()->mesh.vertexCount());
    session.setTime(0.0);
    const std::span<const float> bind = c.volumeLogRatio();
    QCOMPARE(bind.size(), n);
    for (float v : bind) QVERIFY(std::abs(v) < 1e-3f);  // the bind shape: ratio 1
    const std::uint64_t version = c.volumeVersion();
    QCOMPARE(c.volumeVersion(), version);
    session.setTime(2.0);
    QVERIFY(c.volumeVersion() != version);
    // The field of the active method's CPU deformation, measured another way here.
    core::VolumeMeter meter(*session.document()->character());
    std::vector<float> expected(n);
    meter.measureVertices(skinHere(session, "cpu-lbs-seed", session.pose()), expected);
    const std::span<const float> lbs = c.volumeLogRatio();
    QVERIFY(std::equal(lbs.begin(), lbs.end(), expected.begin()));
    const float lbsLow = *std::min_element(lbs.begin(), lbs.end());
    QVERIFY2(lbsLow < -1.0f, qPrintable(QString::number(lbsLow)));  // the candy wrapper
    session.setBackendName(QStringLiteral("cpu-dqs"));
    const std::span<const float> dqs = c.volumeLogRatio();
    const float dqsLow = *std::min_element(dqs.begin(), dqs.end());
    QVERIFY2(dqsLow > lbsLow, qPrintable(QString::number(dqsLow)));
}

SKIN_WINDOW_TEST_MAIN(TestComparison)

#include "tst_comparison.moc"
