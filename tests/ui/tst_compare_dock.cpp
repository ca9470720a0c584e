// The Compare dock in the real main window, driven as a user would (the View menu, the
// combos, QTest clicks), on the shipped character and its twist clip: needs a display
// (xvfb-run in CI) for the viewport and the GPU backends.
//
// - it opens from View ▸ Compare and shows the figures of cpu-lbs-seed vs cpu-dqs at 2 s
//   (the forearms twisted by 180 degrees: more than a centimetre apart), which follow the
//   timeline (0 at the bind pose), and 0 for identical A and B;
// - the worst vertex button selects that vertex;
// - the Difference and VolumeChange display modes colour the viewport (its pixels differ
//   from Shaded), "Show on mesh" and the mode follow each other, the ghost draws B;
// - Scan clip runs to its end and names forearm_l and forearm_r for A (linear blend) and
//   nothing for B (dual quaternions); Cancel stops a scan; a click in the chart and on a
//   finding goes to that time;
// - CPU vs GPU (cpu-lbs-seed vs gpu-lbs-seed, read back through the probe): under 0.1 mm;
// - a backend's refusal shows in the dock; without character or clip the controls say why;
// - an imported model (Testwuson.X) gets figures too.

#include <QAction>
#include <QApplication>
#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>
#include <memory>

#include "compare_test_support.h"
#include "test_config.h"
#include "ui/comparison.h"
#include "ui/docks/compare_dock.h"
#include "ui/internal/color_legend.h"
#include "ui/internal/compare_chart.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

using Mode = ui::Session::DisplayMode;
constexpr int kScanMs = 180000;  // generous: CI machines are slow and shared

QString shipped(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}
QString data(const char* file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + QLatin1String(file);
}

// The first number of a label ("23.4 mm (1.31 % …)" -> 23.4); NaN when there is none.
double leadingNumber(const QLabel* label) {
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^(-?[0-9.]+(e-?[0-9]+)?)")).match(label->text());
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

void choose(QComboBox* combo, const QString& name) {
    combo->setCurrentIndex(combo->findData(name, ui::CompareDock::kNameRole));
}

// Share of pixels whose colour differs by more than `tolerance` in any channel.
double differingShare(const QImage& a, const QImage& b, int tolerance = 8) {
    if (a.size() != b.size() || a.isNull()) return 0.0;
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    qint64 differing = 0;
    for (int row = 0; row < x.height(); ++row)
        for (int col = 0; col < x.width(); ++col) {
            const QRgb p = x.pixel(col, row), q = y.pixel(col, row);
            if (std::abs(qRed(p) - qRed(q)) > tolerance ||
                std::abs(qGreen(p) - qGreen(q)) > tolerance ||
                std::abs(qBlue(p) - qBlue(q)) > tolerance)
                ++differing;
        }
    return double(differing) / (double(x.width()) * x.height());
}

QStringList texts(const QListWidget* list) {
    QStringList out;
    for (int row = 0; row < list->count(); ++row) out << list->item(row)->text();
    return out;
}

}  // namespace

class TestCompareDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();

    void disabledWithoutCharacterOrClip();
    void opensFromViewMenuWithFigures();
    void figuresFollowTimeline();
    void identicalBackendsGiveZero();
    void worstVertexSelectsIt();
    void blendLeftOutSaysSo();
    void layoutStaysPut();
    void differenceColoursViewport();
    void volumeChangeColoursViewport();
    void ghostDrawsB();
    void scanFindsLinearBlendCollapse();
    void cancelStopsScan();
    void chartAndFindingsSeek();
    void chartTicksAreNice();
    void cpuVersusGpu();
    void refusalShowsInDock();
#if SKIN_HAVE_IMPORT
    void importedModelGetsFigures();
#endif

private:
    // The window with `files` loaded, its viewport drawn once, Compare shown from the menu.
    std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files);
    std::unique_ptr<ui::MainWindow> openTwist(const char* a = "cpu-lbs-seed",
                                              const char* b = "cpu-dqs");
    bool scanToEnd(ui::CompareDock& dock);
    QTemporaryDir m_settingsDir;
};

void TestCompareDock::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_compare_dock"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestCompareDock::init() {
    QSettings().clear();
}

std::unique_ptr<ui::MainWindow> TestCompareDock::openWindow(const QStringList& files) {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1400, 950);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    window->openFiles(files);
    if (!window->session()->document()->waitForIdle() ||
        !window->session()->document()->hasCharacter())
        return nullptr;
    window->session()->setPlaying(false);
    if (window->viewport()->grabFramebuffer().isNull()) return nullptr;  // initialises GL
    // View ▸ Compare, as a user finds it.
    QMenu* view = nullptr;
    for (QAction* action : window->menuBar()->actions())
        if (action->text().remove('&') == QLatin1String("View")) view = action->menu();
    if (!view || !view->actions().contains(window->compareDock()->toggleViewAction()))
        return nullptr;
    if (window->compareDock()->isVisible()) return nullptr;  // closed until asked for
    window->compareDock()->toggleViewAction()->trigger();
    QTest::qWait(50);  // the menu raises the tab from the event loop
    return window;
}

std::unique_ptr<ui::MainWindow> TestCompareDock::openTwist(const char* a, const char* b) {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    if (!window) return nullptr;
    ui::CompareDock& dock = *window->compareDock();
    choose(dock.backendComboA(), QString::fromLatin1(a));
    choose(dock.backendComboB(), QString::fromLatin1(b));
    window->session()->setTime(2.0);
    window->session()->comparison()->refresh();
    QCoreApplication::processEvents();
    return window;
}

bool TestCompareDock::scanToEnd(ui::CompareDock& dock) {
    QSignalSpy finished(&dock, &ui::CompareDock::scanFinished);
    if (!dock.scanButton()->isEnabled()) return false;
    QTest::mouseClick(dock.scanButton(), Qt::LeftButton);
    if (!dock.isScanning() || dock.scanButton()->isEnabled() || !dock.cancelButton()->isEnabled())
        return false;
    return finished.wait(kScanMs) && !finished.front().at(0).toBool() &&
           finished.front().at(1).toString().isEmpty();
}

void TestCompareDock::disabledWithoutCharacterOrClip() {
    ui::Session session;
    ui::CompareDock dock;
    dock.setSession(&session);
    dock.resize(380, 800);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QVERIFY(session.comparison()->isActive());  // shown: it keeps the figures up to date
    auto* hint = dock.findChild<QLabel*>(QStringLiteral("compareHint"));
    QVERIFY(hint && hint->isVisible());
    for (QWidget* w : std::initializer_list<QWidget*>{
             dock.backendComboA(), dock.scanButton(), dock.cancelButton(), dock.thresholdSpin(),
             dock.showOnMeshCheck(), dock.worstVertexButton()})
        QVERIFY2(!w->isEnabled(), qPrintable(w->objectName()));
    QVERIFY(!dock.scan());
    QCOMPARE(dock.maxLabel()->text(), QStringLiteral("–"));
    // A character without a clip: the bind pose is compared, the scan needs a clip.
    session.document()->openCharacter(shipped("mesh/body.basemesh"));
    QVERIFY(session.document()->waitForIdle() && session.document()->hasCharacter());
    QVERIFY(!hint->isVisible());
    QVERIFY(dock.backendComboA()->isEnabled());
    QVERIFY(!dock.scanButton()->isEnabled());
    QVERIFY(dock.scanButton()->toolTip().contains(QStringLiteral("Needs a clip")));
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–"));
    QVERIFY(leadingNumber(dock.maxLabel()) < 0.01);  // mm: the bind shape on both sides
    QVERIFY(!dock.worstVertexButton()->isEnabled() ||
            session.comparison()->stats().maxDistance > 0.0);
    // Hidden: the Comparison rests.
    dock.hide();
    QVERIFY(!session.comparison()->isActive());
}

void TestCompareDock::opensFromViewMenuWithFigures() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    QVERIFY(dock.isVisible());
    QVERIFY(!window->tabifiedDockWidgets(&dock).isEmpty());  // a tab of the right column
    // Defect seen: the backend labels were cut in the column's default width.
    QTRY_VERIFY2(dock.width() >= 360, qPrintable(QString::number(dock.width())));
    QCOMPARE(dock.backendComboA()->currentText(),
             QString::fromStdString(window->session()->backends().find("cpu-lbs-seed")->label));
    QVERIFY(dock.backendComboB()->toolTip().isEmpty() ||
            dock.backendComboB()
                ->itemData(dock.backendComboB()->currentIndex(), Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("cpu-dqs")));
    const core::DifferenceStats s = window->session()->comparison()->stats();
    QVERIFY(s.maxDistance > 0.01);
    QTRY_VERIFY(dock.maxLabel()->text().contains(QStringLiteral(" mm (")));
    QVERIFY2(leadingNumber(dock.maxLabel()) > 10.0, qPrintable(dock.maxLabel()->text()));
    QVERIFY(std::abs(leadingNumber(dock.maxLabel()) - s.maxDistance * 1000.0) < 0.1);
    QVERIFY(dock.maxLabel()->text().contains(QStringLiteral("%")));
    QVERIFY(std::abs(leadingNumber(dock.rmsLabel()) - s.rmsDistance * 1000.0) <
            0.01 * s.rmsDistance * 1000.0);
    QVERIFY(dock.aboveLabel()->text().startsWith(QLocale().toString(s.aboveThreshold) +
                                                 QStringLiteral(" of ")));
    QVERIFY(dock.worstVertexButton()->text().contains(QString::number(s.worstVertex)));
    QVERIFY(dock.errorLabel()->isHidden());
    // The threshold typed in recounts.
    dock.thresholdSpin()->setValue(25.0);
    QTRY_VERIFY(dock.aboveLabel()->text().startsWith(
        QLocale().toString(window->session()->comparison()->stats().aboveThreshold) +
        QStringLiteral(" of ")));
    QCOMPARE(window->session()->comparison()->thresholdMm(), 25.0);
}

void TestCompareDock::figuresFollowTimeline() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    window->session()->setTime(0.0);
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–") &&
                leadingNumber(dock.maxLabel()) < 0.01);
    window->session()->setTime(2.0);
    QTRY_VERIFY(leadingNumber(dock.maxLabel()) > 10.0);
    QVERIFY(dock.findChild<QGroupBox*>(QStringLiteral("compareFigures"))
                ->title()
                .contains(QStringLiteral("2.000")));
}

void TestCompareDock::identicalBackendsGiveZero() {
    auto window = openTwist("cpu-dqs", "cpu-dqs");
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    QTRY_COMPARE(dock.maxLabel()->text().section(' ', 0, 1), QStringLiteral("0 mm"));
    QCOMPARE(dock.rmsLabel()->text(), QStringLiteral("0 mm"));
    QVERIFY(!dock.worstVertexButton()->isEnabled());  // no vertex is worse than another
}

void TestCompareDock::worstVertexSelectsIt() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    const int worst = window->session()->comparison()->stats().worstVertex;
    QVERIFY(worst >= 0);
    QTRY_VERIFY(dock.worstVertexButton()->isEnabled());
    QTest::mouseClick(dock.worstVertexButton(), Qt::LeftButton);
    QCOMPARE(window->session()->selectedVertex(), worst);
}

void TestCompareDock::blendLeftOutSaysSo() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/wave.animation"),
                              shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CompareDock& dock = *window->compareDock();
    auto* note = dock.findChild<QLabel*>(QStringLiteral("compareBlendNote"));
    QVERIFY(note);
    session.setBlendClip(1);
    session.setBlendWeight(0.5);
    session.setTime(1.37);
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–"));
    QVERIFY(note->isHidden());  // both sides deform the Session's blended pose
    dock.spaceComboB()->setCurrentIndex(
        dock.spaceComboB()->findData(int(core::InterpolationSpace::World)));
    QCOMPARE(session.comparison()->spaceB(), core::InterpolationSpace::World);
    QTRY_VERIFY(note->isVisible());
    QVERIFY(note->text().contains(QStringLiteral("blend")));
    session.setBlendClip(-1);
    QTRY_VERIFY(note->isHidden());
}

// Defect seen: the dock asked for 366 px of width and 768 px of height (the figures on
// one line, every group stacked), more than the column gave it; showing the legend then
// relaid the window and the viewport shrank (and a framebuffer compare saw two sizes).
void TestCompareDock::layoutStaysPut() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    QVERIFY2(dock.minimumSizeHint().width() <= 320,
             qPrintable(QString::number(dock.minimumSizeHint().width())));
    QVERIFY2(dock.minimumSizeHint().height() <= 300,
             qPrintable(QString::number(dock.minimumSizeHint().height())));
    const QSize viewport = window->viewport()->size();
    const QSize windowSize = window->size();
    QTest::mouseClick(dock.showOnMeshCheck(), Qt::LeftButton);  // shows the legend
    dock.autoRangeCheck()->setChecked(false);                   // adds its clamp row
    window->session()->setTime(1.0);
    QTest::qWait(100);
    QCOMPARE(window->size(), windowSize);
    QCOMPARE(window->viewport()->size(), viewport);
    QVERIFY(dock.legend()->isVisible());
}

void TestCompareDock::differenceColoursViewport() {
    auto window = openTwist();
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CompareDock& dock = *window->compareDock();
    session.setSkeletonVisible(false);
    const QImage shaded = window->viewport()->grabFramebuffer();
    QTest::mouseClick(dock.showOnMeshCheck(), Qt::LeftButton);
    QCOMPARE(session.displayMode(), Mode::Difference);
    const QImage difference = window->viewport()->grabFramebuffer();
    const render::DrawOptions& drawn = window->viewport()->drawnOptions();
    QCOMPARE(drawn.mode, render::DisplayMode::Scalar);
    QCOMPARE(drawn.scalarRamp, render::ScalarRamp::Sequential);
    QCOMPARE(int(drawn.scalars.size()), session.document()->character()->mesh.vertexCount());
    QCOMPARE(drawn.scalarMax, float(session.comparison()->stats().maxDistance));
    const double share = differingShare(shaded, difference);
    QVERIFY2(share > 0.03, qPrintable(QString::number(share)));
    QVERIFY(dock.legend()->isVisible());
    QVERIFY(dock.legend()->labels().join(' ').contains(QStringLiteral("mm")));
    QVERIFY(dock.legend()->labels().join(' ').contains(QStringLiteral("%")));
    // A fixed range: the legend names the clamp.
    dock.autoRangeCheck()->setChecked(false);
    QVERIFY(dock.rangeMaxSpin()->isEnabled());
    dock.rangeMaxSpin()->setValue(2.0);
    QCOMPARE(session.comparison()->rangeMaxMm(), 2.0);
    QVERIFY(dock.legend()->labels().join(' ').contains(QStringLiteral("clamped")));
    const QImage clamped = window->viewport()->grabFramebuffer();
    QCOMPARE(window->viewport()->drawnOptions().scalarMax, 0.002f);
    QVERIFY(differingShare(difference, clamped) > 0.001);
    // The mode chosen elsewhere unticks Show on mesh; ticking it again comes back.
    session.setDisplayMode(Mode::Wireframe);
    QVERIFY(!dock.showOnMeshCheck()->isChecked());
    dock.showOnMeshCheck()->setChecked(true);
    QCOMPARE(session.displayMode(), Mode::Difference);
    dock.showOnMeshCheck()->setChecked(false);
    QCOMPARE(session.displayMode(), Mode::Wireframe);  // the mode before
}

void TestCompareDock::volumeChangeColoursViewport() {
    auto window = openTwist();
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setSkeletonVisible(false);
    const QImage shaded = window->viewport()->grabFramebuffer();
    session.setDisplayMode(Mode::Difference);
    const QImage difference = window->viewport()->grabFramebuffer();
    session.setDisplayMode(Mode::VolumeChange);
    const QImage volume = window->viewport()->grabFramebuffer();
    const render::DrawOptions& drawn = window->viewport()->drawnOptions();
    QCOMPARE(drawn.mode, render::DisplayMode::Scalar);
    QCOMPARE(drawn.scalarRamp, render::ScalarRamp::Diverging);
    QCOMPARE(drawn.scalarMin, -ui::Comparison::kVolumeRangeLog2);
    QCOMPARE(int(drawn.scalars.size()), session.document()->character()->mesh.vertexCount());
    QVERIFY2(differingShare(shaded, volume) > 0.03,
             qPrintable(QString::number(differingShare(shaded, volume))));
    QVERIFY(differingShare(difference, volume) > 0.03);
    // The View menu and the Weights dock list both modes.
    QVERIFY(window->findChild<QComboBox*>(QStringLiteral("displayModeCombo"))
                ->findData(int(Mode::VolumeChange)) >= 0);
    auto* legend = window->findChild<QWidget*>(QStringLiteral("colorLegend"));
    QVERIFY(legend);
    QTRY_VERIFY(window->findChild<QLabel*>(QStringLiteral("legendNote"))
                    ->text()
                    .contains(QStringLiteral("Now from")));
}

void TestCompareDock::ghostDrawsB() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    window->session()->setSkeletonVisible(false);
    const QImage plain = window->viewport()->grabFramebuffer();
    QVERIFY(window->viewport()->drawnOptions().ghostPositions.empty());
    QTest::mouseClick(dock.ghostCheck(), Qt::LeftButton);
    QVERIFY(window->session()->comparison()->isGhostVisible());
    const QImage ghost = window->viewport()->grabFramebuffer();
    QCOMPARE(int(window->viewport()->drawnOptions().ghostPositions.size()),
             window->session()->document()->character()->mesh.vertexCount());
    QVERIFY(differingShare(plain, ghost) > 0.005);
}

void TestCompareDock::scanFindsLinearBlendCollapse() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    // Defect seen: an idle bar read "0 / 1 times"; it shows only while a scan runs.
    QVERIFY(dock.progressBar()->isHidden());
    QVERIFY(scanToEnd(dock));
    QVERIFY(dock.progressBar()->isHidden());
    const core::ScanResult& r = dock.scanResult();
    QVERIFY(r.ok && !r.cancelled);
    const std::vector<double> times = core::scanTimes(*window->session()->currentAnimation(), true);
    QCOMPARE(r.points.size(), times.size());
    QCOMPARE(dock.chart()->maxSeries()->count(), int(times.size()));
    QCOMPARE(dock.chart()->rmsSeries()->count(), int(times.size()));
    QCOMPARE(dock.progressBar()->value(), dock.progressBar()->maximum());
    const QString a = texts(dock.findingsA()).join('\n');
    QVERIFY2(a.contains(QStringLiteral("forearm_l")) && a.contains(QStringLiteral("forearm_r")),
             qPrintable(a));
    QCOMPARE(texts(dock.findingsB()), QStringList{QStringLiteral("none")});
    // Defect seen: wrapped findings showed two lines of four and pushed the chart below its
    // readable height. One line each, all shown, the whole text in the tooltip.
    for (QListWidget* list : {dock.findingsA(), dock.findingsB()}) {
        QVERIFY(list->count() <= 4);
        QVERIFY2(
            list->height() >= list->count() * list->sizeHintForRow(0),
            qPrintable(QStringLiteral("%1 px for %2 rows").arg(list->height()).arg(list->count())));
    }
    QVERIFY(dock.findingsA()->item(0)->toolTip().startsWith(dock.findingsA()->item(0)->text()));
    QVERIFY(dock.chart()->height() >= 190);  // smaller, Qt Charts elides the axis labels
    const QString title = dock.chart()->chart()->title();  // the caption, not elided
    QVERIFY(QFontMetrics(dock.chart()->chart()->titleFont()).horizontalAdvance(title) <
            dock.chart()->chart()->plotArea().width() + 40);
    QVERIFY2(dock.chart()->chart()->title().contains(QStringLiteral("largest")),
             qPrintable(dock.chart()->chart()->title()));
    QVERIFY(dock.scanStatus()->isHidden());
    // The largest over the clip is at least the live figure at 2 s (a scan time).
    QVERIFY(std::any_of(r.points.begin(), r.points.end(),
                        [](const core::ScanPoint& p) { return p.stats.maxDistance > 0.01; }));
    // Another B marks the scan out of date; another clip drops it.
    choose(dock.backendComboB(), QStringLiteral("cpu-rigid"));
    QVERIFY(dock.scanStatus()->text().contains(QStringLiteral("scan again")));
}

void TestCompareDock::cancelStopsScan() {
    auto window = openTwist();
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    QSignalSpy finished(&dock, &ui::CompareDock::scanFinished);
    QTest::mouseClick(dock.scanButton(), Qt::LeftButton);
    QVERIFY(dock.isScanning());
    QVERIFY(dock.progressBar()->isVisible());
    QVERIFY(!dock.backendComboA()->isEnabled());  // the scan's settings stay put
    QTest::mouseClick(dock.cancelButton(), Qt::LeftButton);
    QVERIFY(finished.wait(kScanMs));
    QVERIFY(finished.front().at(0).toBool());  // cancelled
    QVERIFY(!dock.isScanning());
    QVERIFY(dock.scanResult().points.size() <
            core::scanTimes(*window->session()->currentAnimation(), true).size());
    QVERIFY(dock.scanStatus()->text().startsWith(QStringLiteral("Cancelled")));
    QVERIFY(dock.scanButton()->isEnabled() && !dock.cancelButton()->isEnabled());
    QVERIFY(dock.backendComboA()->isEnabled());
    QVERIFY(scanToEnd(dock));  // and it runs again
}

void TestCompareDock::chartAndFindingsSeek() {
    auto window = openTwist();
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::CompareDock& dock = *window->compareDock();
    QVERIFY(scanToEnd(dock));
    ui::internal::CompareChart* chart = dock.chart();
    QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, chart->positionOfTime(1.0));
    const double secondsPerPixel = session.duration() / chart->chart()->plotArea().width();
    QVERIFY2(std::abs(session.time() - 1.0) < 2.0 * secondsPerPixel,
             qPrintable(QString::number(session.time())));
    QVERIFY(!session.isPlaying());
    QCOMPARE(chart->timeLine()->count(), 2);
    QCOMPARE(chart->timeLine()->at(0).x(), session.time());  // the line follows
    session.setTime(3.0);
    QCOMPARE(chart->timeLine()->at(0).x(), 3.0);
    // A finding: its time and its joint.
    QListWidget* list = dock.findingsA();
    QVERIFY(list->count() >= 2);
    QListWidgetItem* item = list->item(1);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
    QCOMPARE(session.time(), item->data(ui::CompareDock::kTimeRole).toDouble());
    QCOMPARE(session.selectedJoint(), item->data(ui::CompareDock::kJointRole).toInt());
    QVERIFY(item->text().startsWith(QString::fromStdString(
        session.document()->character()->skeleton.name(session.selectedJoint()))));
}

// Defect seen on Testwuson (0.967 s): ticks at 0.24, 0.48, … labelled "0.2", "0.5", ….
void TestCompareDock::chartTicksAreNice() {
    ui::internal::CompareChart chart;
    std::vector<core::ScanPoint> points(3);
    for (int i = 0; i < 3; ++i) {
        points[i].time = 0.967 * i / 2;
        points[i].stats.maxDistance = 0.001 * (i + 1);
    }
    chart.setPoints(points, 0.967);
    auto* axis = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Horizontal).front());
    QVERIFY(axis);
    QCOMPARE(axis->min(), 0.0);
    QCOMPARE(axis->max(), 1.0);
    const double step = (axis->max() - axis->min()) / (axis->tickCount() - 1);
    QVERIFY2(std::abs(step * 10.0 - std::round(step * 10.0)) < 1e-9,
             qPrintable(QString::number(step)));
    chart.setPoints(points, 4.0);
    QCOMPARE(axis->max(), 4.0);
}

void TestCompareDock::cpuVersusGpu() {
    auto window = openTwist("cpu-lbs-seed", "gpu-lbs-seed");
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    ui::Comparison& c = *window->session()->comparison();
    QVERIFY2(c.errorString().isEmpty(), qPrintable(c.errorString()));
    QCOMPARE(c.stats().vertexCount, window->session()->document()->character()->mesh.vertexCount());
    QVERIFY2(c.stats().maxDistance < 1e-4, qPrintable(QString::number(c.stats().maxDistance)));
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–"));
    QVERIFY(leadingNumber(dock.maxLabel()) < 0.1);  // mm
    QVERIFY(dock.errorLabel()->isHidden());
    // The heatmap draws in the viewport meanwhile (the probe's context is its own).
    window->session()->setDisplayMode(Mode::Difference);
    QVERIFY(!window->viewport()->grabFramebuffer().isNull());
    QVERIFY(window->viewport()->errorString().isEmpty());
    // And a GPU scan runs on the worker's own context.
    QVERIFY(scanToEnd(dock));
    for (const core::ScanPoint& p : dock.scanResult().points) QVERIFY(p.stats.maxDistance < 1e-4);
}

void TestCompareDock::refusalShowsInDock() {
    QTemporaryDir dir;
    const QString scattered = writeScatteredArm(dir);
    QVERIFY(!scattered.isEmpty());
    auto window = openWindow({scattered, data("arm_bend.animation")});
    QVERIFY(window);
    ui::CompareDock& dock = *window->compareDock();
    choose(dock.backendComboA(), QStringLiteral("cpu-lbs-seed"));
    choose(dock.backendComboB(), QStringLiteral("cpu-dqs"));
    QTRY_VERIFY(dock.errorLabel()->isVisible());
    QVERIFY2(dock.errorLabel()->text().contains(QStringLiteral("bind residual")),
             qPrintable(dock.errorLabel()->text()));
    QCOMPARE(dock.maxLabel()->text(), QStringLiteral("–"));
    // The scan says so too, and the window stays usable.
    QSignalSpy finished(&dock, &ui::CompareDock::scanFinished);
    QVERIFY(dock.scan());
    QVERIFY(finished.wait(kScanMs));
    QVERIFY(!finished.front().at(1).toString().isEmpty());
    QVERIFY(dock.scanStatus()->text().contains(QStringLiteral("bind residual")));
    choose(dock.backendComboB(), QStringLiteral("cpu-rigid"));
    QTRY_VERIFY(dock.errorLabel()->isHidden());
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–"));
}

#if SKIN_HAVE_IMPORT
void TestCompareDock::importedModelGetsFigures() {
    auto window = openWindow({QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    QCOMPARE(session.document()->character()->skeleton.jointCount(), 37);
    ui::CompareDock& dock = *window->compareDock();
    choose(dock.backendComboA(), QStringLiteral("cpu-lbs-palette"));
    choose(dock.backendComboB(), QStringLiteral("cpu-dqs"));
    session.setTime(session.duration() / 2.0);
    QTRY_VERIFY(dock.maxLabel()->text() != QStringLiteral("–"));
    QVERIFY2(dock.errorLabel()->isHidden(), qPrintable(dock.errorLabel()->text()));
    QVERIFY(std::isfinite(leadingNumber(dock.maxLabel())));
    QCOMPARE(session.comparison()->stats().vertexCount,
             session.document()->character()->mesh.vertexCount());
    QVERIFY(dock.scanButton()->isEnabled());
}
#endif

SKIN_WINDOW_TEST_MAIN(TestCompareDock)

#include "tst_compare_dock.moc"
