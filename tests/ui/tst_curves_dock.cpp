// The Curves dock in the real main window (needs a display: xvfb-run in CI).
//
// - in the View menu, closed at first; says why there is nothing to plot (no clip, no
//   joint) instead of showing an empty chart;
// - plots the selected joint: every series has core::jointCurves' point count, the twist
//   clip's forearm reaches the half turn the clip is made of; overlays and the quantity
//   switch show and hide their series;
// - the time line follows the timeline, and clicking the chart seeks it;
// - a clip written here with a sign flip and a speed jump gets both markers;
// - imported models (Testwuson.X, BCN_Epileptic.X) plot numbers.

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLegend>
#include <QLegendMarker>
#include <QScatterSeries>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QXYSeries>
#include <QtTest>
#include <cmath>
#include <numbers>

#include "core/analysis/joint_curves.h"
#include "inspector_views_support.h"
#include "ui/docks/curves_dock.h"
#include "ui/internal/curves_chart.h"
#include "ui/window_test_setup.h"

using namespace inspector_views;
using Chart = ui::internal::CurvesChart;

namespace {

ui::CurvesDock* showDock(ui::MainWindow& window) {
    ui::CurvesDock* dock = window.curvesDock();
    if (!dock->isVisible()) dock->toggleViewAction()->trigger();  // View ▸ Curves
    (void)QTest::qWaitFor(
        [dock] { return dock->isVisible() && dock->height() > 150; });  // the caller checks
    return dock;
}

qsizetype pointsOf(const Chart& chart, const char* name) {
    const QXYSeries* s = chart.series(QLatin1String(name));
    return s ? s->count() : -1;
}

bool shown(const Chart& chart, const char* name) {
    const QXYSeries* s = chart.series(QLatin1String(name));
    return s && s->isVisible();
}

// The arm fixture's wrist (joint 2) turning about z by `degrees` per key at 25 keys/s,
// stored with the signs given: a seed .animation (world poses, x y z then quaternion x y z w).
QByteArray wristClip(const std::vector<double>& degrees, const std::vector<int>& signs) {
    QByteArray text = QByteArray::number(qsizetype(degrees.size())) + " 3\n";
    for (size_t k = 0; k < degrees.size(); ++k) {
        const double half = degrees[k] * std::numbers::pi / 360.0;
        text += "0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n";
        text += QByteArray("2 0 0 0 0 ") + QByteArray::number(signs[k] * std::sin(half), 'g', 17) +
                ' ' + QByteArray::number(signs[k] * std::cos(half), 'g', 17) + '\n';
    }
    return text;
}

// The arm fixture with wristClip() written into `dir`: the wrist turns 2 degrees a key, then
// 36 in one key (speed jumps at keys 2 and 3, where 50 °/s becomes 900 °/s and back), and
// key 4 is stored with the opposite sign (sign flips at keys 3 and 4). Key 3 has both.
std::unique_ptr<ui::MainWindow> openWristFlip(const QTemporaryDir& dir, QSize size = {1280, 860}) {
    const QString clip = dir.filePath(QStringLiteral("wrist_flip.animation"));
    QFile file(clip);
    if (!file.open(QIODevice::WriteOnly)) return nullptr;
    file.write(wristClip({0, 2, 4, 40, 42, 44, 46}, {1, 1, 1, 1, -1, 1, 1}));
    file.close();
    return openWindow({fixture("arm.basemesh"), clip}, size);
}

}  // namespace

class TestCurvesDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();

    void saysWhyNothingIsPlotted();
    void plotsTheSelectedJoint();
    void overlaysAndQuantitySwitch();
    void timeLineFollowsAndClickSeeks();
    void marksSignFlipsAndSpeedJumps();
    void hoveringAMarkerSaysWhatItFound();
    // Defects found by trying the dock (each was seen on screen):
    void angleAxisFitsTheHalfTurn();
    void keyDotsLeaveTheCurveVisible();
    void markersStayInsideAShortPlot();
#if SKIN_HAVE_IMPORT
    void importedModelsPlotNumbers_data();
    void importedModelsPlotNumbers();
#endif

private:
    QTemporaryDir m_settingsDir;
};

void TestCurvesDock::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_curves_dock"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestCurvesDock::init() {
    QSettings().clear();
}

void TestCurvesDock::saysWhyNothingIsPlotted() {
    auto window = openWindow({shipped("mesh/body.basemesh")});
    QVERIFY(window);
    ui::CurvesDock* dock = window->curvesDock();
    QCOMPARE(dock->objectName(), QStringLiteral("curvesDock"));
    QVERIFY(dock->isHidden());  // opened from the View menu
    showDock(*window);
    QVERIFY(dock->isVisible());
    QVERIFY(!dock->isChartShown());
    QVERIFY2(dock->message().contains(QStringLiteral("No clip")), qPrintable(dock->message()));
    ui::Session& session = *window->session();
    session.setSelectedJoint(1);
    QVERIFY(dock->message().contains(QStringLiteral("No clip")));
    session.document()->openAnimations({shipped("anim/twist.animation")});
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(dock->isChartShown());  // the joint stayed selected
    session.setSelectedJoint(-1);
    QVERIFY(!dock->isChartShown());
    QVERIFY2(dock->message().contains(QStringLiteral("Select a joint")),
             qPrintable(dock->message()));
}

void TestCurvesDock::plotsTheSelectedJoint() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    const int forearm = session.document()->character()->skeleton.findJoint("forearm_l");
    session.setSelectedJoint(forearm);
    QVERIFY(dock->isChartShown());
    QVERIFY(dock->title().contains(QStringLiteral("forearm_l")));
    const core::JointCurves curves = core::jointCurves(*session.currentAnimation(), forearm);
    const Chart& chart = *dock->chart();
    const qsizetype samples = qsizetype(curves.samples.size());
    QVERIFY(samples >= 200);
    for (const char* name :
         {"clipAngle", "slerpAngle", "nlerpAngle", "nearestAngle", "componentW", "componentX",
          "componentY", "componentZ", "translationX", "translationY", "translationZ"})
        QCOMPARE(pointsOf(chart, name), samples);
    QCOMPARE(pointsOf(chart, "angleKeys"), qsizetype(curves.rotationKeys.size()));
    QCOMPARE(pointsOf(chart, "componentKeys"), 4 * qsizetype(curves.rotationKeys.size()));
    QCOMPARE(pointsOf(chart, "translationKeys"), 3 * qsizetype(curves.translationKeys.size()));
    // The clip is made to turn the forearm 0 -> 180 -> 0 degrees over 4 s.
    const QXYSeries* angle = chart.series(QStringLiteral("clipAngle"));
    double highest = 0.0, highestAt = -1.0;
    for (const QPointF& p : angle->points())
        if (p.y() > highest) std::tie(highest, highestAt) = std::pair(p.y(), p.x());
    QVERIFY2(std::abs(highest - 180.0) < 1.0 && std::abs(highestAt - 2.0) < 0.05,
             qPrintable(QStringLiteral("%1° at %2 s").arg(highest).arg(highestAt)));
    QVERIFY(angle->at(0).y() < 0.5);
    QCOMPARE(chart.xRange(), QPointF(0.0, session.duration()));
    // Another joint replots.
    session.setSelectedJoint(0);
    QCOMPARE(pointsOf(chart, "clipAngle"),
             qsizetype(core::jointCurves(*session.currentAnimation(), 0).samples.size()));
    QVERIFY(!dock->title().contains(QStringLiteral("forearm_l")));
}

void TestCurvesDock::overlaysAndQuantitySwitch() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(session.document()->character()->skeleton.findJoint("forearm_l"));
    const Chart& chart = *dock->chart();
    QVERIFY(shown(chart, "clipAngle") && shown(chart, "angleKeys"));
    for (const char* name :
         {"slerpAngle", "nlerpAngle", "nearestAngle", "componentW", "translationX"})
        QVERIFY2(!shown(chart, name), name);
    QTest::mouseClick(dock->slerpCheck(), Qt::LeftButton);
    QTest::mouseClick(dock->nearestCheck(), Qt::LeftButton);
    QVERIFY(shown(chart, "slerpAngle") && shown(chart, "nearestAngle") &&
            !shown(chart, "nlerpAngle"));
    // Switched to the quaternion's components: the angle series go, the overlays with them.
    dock->quantityCombo()->setCurrentIndex(
        dock->quantityCombo()->findData(int(Chart::Quantity::Components)));
    QVERIFY(shown(chart, "componentW") && shown(chart, "componentZ") &&
            shown(chart, "componentKeys"));
    QVERIFY(!shown(chart, "clipAngle") && !shown(chart, "slerpAngle"));
    QVERIFY(!dock->slerpCheck()->isEnabled());
    QVERIFY(chart.yRange().x() <= -0.99 || chart.yRange().y() >= 0.99);  // components reach ±1
    dock->quantityCombo()->setCurrentIndex(
        dock->quantityCombo()->findData(int(Chart::Quantity::Translation)));
    QVERIFY(shown(chart, "translationX") && !shown(chart, "componentW"));
    QVERIFY(shown(chart, "timeLine"));
    dock->quantityCombo()->setCurrentIndex(
        dock->quantityCombo()->findData(int(Chart::Quantity::Angle)));
    QVERIFY(shown(chart, "slerpAngle"));  // the overlays come back as they were
}

void TestCurvesDock::timeLineFollowsAndClickSeeks() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(session.document()->character()->skeleton.findJoint("forearm_l"));
    Chart& chart = *dock->chart();
    session.setTime(1.25);
    const QXYSeries* line = chart.series(QStringLiteral("timeLine"));
    QCOMPARE(line->count(), 2);
    QCOMPARE(line->at(0).x(), 1.25);
    QCOMPARE(line->at(1).x(), 1.25);
    QCOMPARE(line->at(0).y(), chart.yRange().x());
    QCOMPARE(line->at(1).y(), chart.yRange().y());

    // A click at 3 s (half way up the plot) seeks there, to a pixel.
    const double middle = (chart.yRange().x() + chart.yRange().y()) / 2.0;
    const QPoint at = chart.positionOf(3.0, middle);
    QVERIFY(chart.viewport()->rect().contains(at));
    const double secondsPerPixel = (chart.xRange().y() - chart.xRange().x()) /
                                   double(chart.positionOf(chart.xRange().y(), middle).x() -
                                          chart.positionOf(0.0, middle).x());
    QTest::mouseClick(chart.viewport(), Qt::LeftButton, {}, at);
    QVERIFY2(std::abs(session.time() - 3.0) <= 1.5 * secondsPerPixel,
             qPrintable(QString::number(session.time())));
    QCOMPARE(line->at(0).x(), session.time());
    // Outside the plot (the legend, the axes) a click does not seek.
    const double before = session.time();
    QTest::mouseClick(chart.viewport(), Qt::LeftButton, {}, QPoint(2, 2));
    QCOMPARE(session.time(), before);
}

void TestCurvesDock::marksSignFlipsAndSpeedJumps() {
    QTemporaryDir dir;
    auto window = openWristFlip(dir);
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(2);
    const core::JointCurves curves = core::jointCurves(*session.currentAnimation(), 2);
    qsizetype flips = 0, jumps = 0;
    for (const core::CurveMarker& m : curves.markers)
        (m.kind == core::CurveMarker::Kind::SignFlip ? flips : jumps)++;
    QVERIFY2(flips >= 1 && jumps >= 1, "the fixture clip has both");
    const Chart& chart = *dock->chart();
    QCOMPARE(pointsOf(chart, "signFlips"), flips);
    QCOMPARE(pointsOf(chart, "speedJumps"), jumps);
    QVERIFY(shown(chart, "signFlips") && shown(chart, "speedJumps"));
    // Distinct symbols, each with a legend entry, drawn along the top of the plot.
    const auto* flipSeries =
        qobject_cast<const QScatterSeries*>(chart.series(QStringLiteral("signFlips")));
    const auto* jumpSeries =
        qobject_cast<const QScatterSeries*>(chart.series(QStringLiteral("speedJumps")));
    QVERIFY(flipSeries && jumpSeries && flipSeries->markerShape() != jumpSeries->markerShape());
    for (const QXYSeries* s :
         {static_cast<const QXYSeries*>(flipSeries), static_cast<const QXYSeries*>(jumpSeries)}) {
        const QList<QLegendMarker*> markers =
            chart.chart()->legend()->markers(const_cast<QXYSeries*>(s));
        QVERIFY(markers.size() == 1 && markers.front()->isVisible());
        for (const QPointF& p : s->points())
            QVERIFY2(p.y() > chart.yRange().x() + 0.7 * (chart.yRange().y() - chart.yRange().x()),
                     qPrintable(QStringLiteral("%1 in %2..%3, plot %4 px high")
                                    .arg(p.y())
                                    .arg(chart.yRange().x())
                                    .arg(chart.yRange().y())
                                    .arg(chart.chart()->plotArea().height())));
    }
    for (const core::CurveMarker& m : curves.markers)  // at the first key of the interval
        if (m.kind == core::CurveMarker::Kind::SignFlip) {
            QCOMPARE(flipSeries->at(0).x(), m.time);
            QCOMPARE(m.time, session.currentAnimation()->keyTime(m.key));
            break;
        }
    QVERIFY(dock->title().contains(QStringLiteral("sign flip")));
    // Still marked in the components view (where the flip shows as a jump of all four).
    dock->quantityCombo()->setCurrentIndex(
        dock->quantityCombo()->findData(int(Chart::Quantity::Components)));
    QVERIFY(shown(chart, "signFlips"));
}

void TestCurvesDock::hoveringAMarkerSaysWhatItFound() {
    QTemporaryDir dir;
    auto window = openWristFlip(dir);
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(2);
    const core::JointCurves curves = core::jointCurves(*session.currentAnimation(), 2);
    QVERIFY(!curves.markers.empty());
    const Chart& chart = *dock->chart();
    const QXYSeries* flipSeries = chart.series(QStringLiteral("signFlips"));
    const QXYSeries* jumpSeries = chart.series(QStringLiteral("speedJumps"));
    for (const core::CurveMarker& m : curves.markers) {
        const QXYSeries* s = m.kind == core::CurveMarker::Kind::SignFlip ? flipSeries : jumpSeries;
        QPointF at;
        for (const QPointF& p : s->points())
            if (p.x() == m.time) at = p;
        const QString tip = chart.tipAt(chart.positionOf(at.x(), at.y()));
        QVERIFY2(
            tip.contains(m.kind == core::CurveMarker::Kind::SignFlip
                             ? QStringLiteral("Sign flip: keys %1 → %2").arg(m.key).arg(m.key + 1)
                             : QStringLiteral("speed jump at key %1").arg(m.key),
                         Qt::CaseInsensitive),
            qPrintable(tip));
    }
    QVERIFY(chart.tipAt(QPoint(1, 1)).isEmpty());
}

// The angle axis went to 400° (QValueAxis::applyNiceNumbers() on 0..205) with three ticks,
// squashing the half turn into the lower half of the plot.
void TestCurvesDock::angleAxisFitsTheHalfTurn() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(session.document()->character()->skeleton.findJoint("forearm_l"));
    const Chart& chart = *dock->chart();
    QTRY_VERIFY(chart.chart()->plotArea().height() > 100);
    QCOMPARE(chart.yRange().x(), 0.0);
    QVERIFY2(chart.yRange().y() >= 180.0 && chart.yRange().y() <= 240.0,
             qPrintable(QString::number(chart.yRange().y())));
    QVERIFY(chart.valueTickCount() >= 4);
    // The ticks fall on round angles: the grid step divides 180.
    const double step = (chart.yRange().y() - chart.yRange().x()) / (chart.valueTickCount() - 1);
    QVERIFY2(std::abs(std::remainder(180.0, step)) < 1e-9, qPrintable(QString::number(step)));
}

// 100 key dots of 7 pixels in an 800-pixel plot hid the clip's curve under a bead chain.
void TestCurvesDock::keyDotsLeaveTheCurveVisible() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    session.setSelectedJoint(session.document()->character()->skeleton.findJoint("forearm_l"));
    const Chart& chart = *dock->chart();
    const auto* keys =
        qobject_cast<const QScatterSeries*>(chart.series(QStringLiteral("angleKeys")));
    QVERIFY(keys && keys->count() >= 50);
    const double middle = (chart.yRange().x() + chart.yRange().y()) / 2.0;
    QTRY_VERIFY(chart.chart()->plotArea().width() > 200);
    const double spacing = double(chart.positionOf(keys->at(1).x(), middle).x() -
                                  chart.positionOf(keys->at(0).x(), middle).x());
    QVERIFY2(
        keys->markerSize() <= std::max(3.0, 0.5 * spacing),
        qPrintable(
            QStringLiteral("dots %1 px, keys %2 px apart").arg(keys->markerSize()).arg(spacing)));
    QCOMPARE(keys->color(), QColor(Qt::white));  // hollow: the line shows through
}

// In a short dock the sign-flip triangles were cut by the plot's top edge, a speed jump at
// the same key hid the flip, and the value labels turned into "...".
void TestCurvesDock::markersStayInsideAShortPlot() {
    QTemporaryDir dir;
    auto window = openWristFlip(dir, {1000, 650});
    QVERIFY(window);
    ui::CurvesDock* dock = showDock(*window);
    window->session()->setSelectedJoint(2);
    window->resizeDocks({dock}, {170}, Qt::Vertical);
    const Chart& chart = *dock->chart();
    QTRY_VERIFY(chart.chart()->plotArea().height() < 120);
    QTest::qWait(50);  // the refit follows the plot area
    const QRectF plot = chart.chart()->plotArea();
    // At most a grid line every 30 pixels.
    QVERIFY2(chart.valueTickCount() - 1 <= int(plot.height() / 30.0) + 1,
             qPrintable(QString::number(chart.valueTickCount())));
    const QPointF flip = chart.series(QStringLiteral("signFlips"))->at(0);
    QPointF jump;
    for (const QPointF& p : chart.series(QStringLiteral("speedJumps"))->points())
        if (p.x() == flip.x()) jump = p;
    QVERIFY2(jump.x() == flip.x(), "the fixture has a flip and a jump at the same key");
    const auto* flips =
        qobject_cast<const QScatterSeries*>(chart.series(QStringLiteral("signFlips")));
    const auto* jumps =
        qobject_cast<const QScatterSeries*>(chart.series(QStringLiteral("speedJumps")));
    const QPoint flipAt = chart.positionOf(flip.x(), flip.y());
    const QPoint jumpAt = chart.positionOf(jump.x(), jump.y());
    const QPoint top = chart.positionOf(flip.x(), chart.yRange().y());
    QVERIFY2(flipAt.y() - flips->markerSize() / 2 >= top.y(), "the triangle is inside the plot");
    QVERIFY2(std::abs(jumpAt.y() - flipAt.y()) >= (flips->markerSize() + jumps->markerSize()) / 2,
             "the two markers do not overlap");
}

#if SKIN_HAVE_IMPORT
void TestCurvesDock::importedModelsPlotNumbers_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("Testwuson.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X");
    QTest::newRow("BCN_Epileptic.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/BCN_Epileptic.X");
}

void TestCurvesDock::importedModelsPlotNumbers() {
    QFETCH(QString, file);
    auto window = openWindow({file});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CurvesDock* dock = showDock(*window);
    const core::Animation& clip = *session.currentAnimation();
    // The first joint whose rotation is animated.
    int joint = -1;
    for (int j = 0; j < clip.jointCount() && joint < 0; ++j)
        if (core::jointCurves(clip, j).rotationKeys.size() > 1) joint = j;
    QVERIFY(joint >= 0);
    session.setSelectedJoint(joint);
    QVERIFY(dock->isChartShown());
    const core::JointCurves curves = core::jointCurves(clip, joint);
    const Chart& chart = *dock->chart();
    QCOMPARE(pointsOf(chart, "clipAngle"), qsizetype(curves.samples.size()));
    QCOMPARE(pointsOf(chart, "angleKeys"), qsizetype(curves.rotationKeys.size()));
    for (const QPointF& p : chart.series(QStringLiteral("clipAngle"))->points())
        QVERIFY(std::isfinite(p.y()) && p.y() >= 0.0 && p.y() <= 180.0);
    QVERIFY(std::isfinite(chart.yRange().y()) && chart.yRange().y() > chart.yRange().x());
}
#endif

SKIN_WINDOW_TEST_MAIN(TestCurvesDock)

#include "tst_curves_dock.moc"
