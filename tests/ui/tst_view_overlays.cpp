// The orientation aids in the real window (needs a display: xvfb-run in CI):
// - View ▸ Grid / Axis Gizmo / Joint Axes / Joint Names and the Session's ViewOverlays follow
//   each other both ways, and the viewport draws what is on;
// - the choices come back in a new window (QSettings);
// - joint names appear beside the joints, the selected one in the highlight colour.

#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <memory>

#include "test_config.h"
#include "ui/main_window.h"
#include "ui/preferences.h"
#include "ui/session.h"
#include "ui/view_overlays.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

QString data(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

const std::array<const char*, 4> kActions = {"gridAction", "axisGizmoAction", "jointAxesAction",
                                             "jointNamesAction"};

// The four ViewOverlays flags, in kActions' order.
std::array<bool, 4> flags(const ui::ViewOverlays& o) {
    return {o.isGridVisible(), o.isAxisGizmoVisible(), o.areJointAxesVisible(),
            o.areJointNamesVisible()};
}

int changedPixels(const QImage& a, const QImage& b, const QRect& area) {
    int n = 0;
    const QRect r = area.intersected(a.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) n += a.pixel(x, y) != b.pixel(x, y);
    return n;
}

}  // namespace

class TestViewOverlays : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void actionsAndOverlaysFollowEachOther();
    void viewportDrawsWhatIsOn();
    void choicesSurviveANewWindow();
    void jointNamesAppearBesideTheJoints();

private:
    std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files);
    static QAction* action(ui::MainWindow& window, const char* name) {
        return window.findChild<QAction*>(QLatin1String(name));
    }
    QTemporaryDir m_settingsDir;
};

void TestViewOverlays::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_view_overlays"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestViewOverlays::init() {
    QSettings().clear();
}

std::unique_ptr<ui::MainWindow> TestViewOverlays::openWindow(const QStringList& files) {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1100, 760);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    if (!files.isEmpty()) {
        window->openFiles(files);
        if (!window->session()->document()->waitForIdle() ||
            !window->session()->document()->hasCharacter())
            return nullptr;
    }
    window->session()->setPlaying(false);
    return window;
}

void TestViewOverlays::actionsAndOverlaysFollowEachOther() {
    auto window = openWindow({});
    QVERIFY(window);
    ui::ViewOverlays& overlays = *window->session()->overlays();
    // A fresh install: grid and gizmo on, axes and names off; the menu says the same.
    QCOMPARE(flags(overlays), (std::array<bool, 4>{true, true, false, false}));
    for (size_t i = 0; i < kActions.size(); ++i) {
        QAction* a = action(*window, kActions[i]);
        QVERIFY2(a && a->isCheckable(), kActions[i]);
        QCOMPARE(a->isChecked(), flags(overlays)[i]);
        // The menu changes the state...
        a->trigger();
        QCOMPARE(flags(overlays)[i], a->isChecked());
        QCOMPARE(a->isChecked(), i >= 2);
        // ...and the state (set from elsewhere) changes the menu.
        switch (i) {
            case 0:
                overlays.setGridVisible(true);
                break;
            case 1:
                overlays.setAxisGizmoVisible(true);
                break;
            case 2:
                overlays.setJointAxesVisible(false);
                break;
            default:
                overlays.setJointNamesVisible(false);
        }
        QCOMPARE(a->isChecked(), i < 2);
    }
}

void TestViewOverlays::viewportDrawsWhatIsOn() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    ui::ViewportWidget& view = *window->viewport();
    QVERIFY(!view.grabFramebuffer().isNull());
    QVERIFY(view.drawnOptions().grid && view.drawnOptions().axisGizmo);
    QVERIFY(!view.drawnOptions().jointAxes);
    action(*window, "gridAction")->trigger();
    action(*window, "axisGizmoAction")->trigger();
    action(*window, "jointAxesAction")->trigger();
    const QImage image = view.grabFramebuffer();
    QVERIFY(!image.isNull());
    QVERIFY(!view.drawnOptions().grid && !view.drawnOptions().axisGizmo);
    QVERIFY(view.drawnOptions().jointAxes);
    QVERIFY2(view.errorString().isEmpty(), qPrintable(view.errorString()));
}

void TestViewOverlays::choicesSurviveANewWindow() {
    {
        auto window = openWindow({});
        QVERIFY(window);
        for (const char* name : kActions) action(*window, name)->trigger();  // every one flipped
        window->close();
    }
    QCOMPARE(ui::prefs::read(ui::prefs::kShowGrid), false);
    QCOMPARE(ui::prefs::read(ui::prefs::kShowJointNames), true);
    auto window = openWindow({});
    QVERIFY(window);
    QCOMPARE(flags(*window->session()->overlays()),
             (std::array<bool, 4>{false, false, true, true}));
    for (size_t i = 0; i < kActions.size(); ++i)
        QCOMPARE(action(*window, kActions[i])->isChecked(), i >= 2);
}

void TestViewOverlays::jointNamesAppearBesideTheJoints() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::ViewportWidget& view = *window->viewport();
    session.setSelectedJoint(-1);
    session.setSkeletonVisible(false);  // the names only (the selected bones are orange too)
    const QImage off = view.grabFramebuffer();
    action(*window, "jointNamesAction")->trigger();
    const QImage on = view.grabFramebuffer();
    QCOMPARE(on.size(), off.size());
    QVERIFY(on.devicePixelRatio() == 1.0);  // Xvfb: widget and image pixels agree
    QRegion labels;
    for (int j = 0; j < session.pose().jointCount(); ++j) {
        const QPoint p = view.jointPosition(j).toPoint();
        const QRect beside(p.x() + 4, p.y() - 16, 70, 20);
        labels += beside;
        QVERIFY2(changedPixels(on, off, beside) >= 20, qPrintable(QString::number(j)));
    }
    const QRect all = on.rect();
    QCOMPARE(changedPixels(on, off, all) - changedPixels(on, off, labels.boundingRect()), 0);
    // The selected joint's name: bold, in the highlight colour (orange), drawn last.
    session.setSelectedJoint(1);
    const QImage selected = view.grabFramebuffer();
    const QPoint elbow = view.jointPosition(1).toPoint();
    int orange = 0;
    for (int y = elbow.y() - 16; y < elbow.y() + 4; ++y)
        for (int x = elbow.x() + 4; x < elbow.x() + 74; ++x) {
            const QRgb c = selected.pixel(x, y);
            orange += qRed(c) > 200 && qGreen(c) > 100 && qGreen(c) < 190 && qBlue(c) < 130;
        }
    QVERIFY2(orange >= 10, qPrintable(QString::number(orange)));
}

SKIN_WINDOW_TEST_MAIN(TestViewOverlays)
#include "tst_view_overlays.moc"
