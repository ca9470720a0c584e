// The main window with the Timeline's clip controls, driven as a user would: the
// interpolation space menu, the blend clip and its weight typed in, a crossfade, the speed
// typed in, and a clip
// that scales a joint opened on the default seed backend (the Backend dock says why it moved
// to the matrix palette on one line, and its timings box keeps its size: a defect seen when
// the notice wrapped over four lines and squashed it).

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QStandardItemModel>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include "scaled_gltf.h"
#include "test_config.h"
#include "ui/docks/backend_dock.h"
#include "ui/docks/timeline_dock.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {
QString shipped(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}
}  // namespace

class TestMainWindowClips : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void spaceAndBlendFromTheTimeline();
    void speedTakesWhatIsTyped();
#if SKIN_HAVE_IMPORT
    void scaledClipMovesToThePaletteAndSaysSo();
#endif

private:
    std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files);
    QTemporaryDir m_settingsDir;
};

void TestMainWindowClips::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_clips"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

std::unique_ptr<ui::MainWindow> TestMainWindowClips::openWindow(const QStringList& files) {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1280, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    window->openFiles(files);
    if (!window->session()->document()->waitForIdle() ||
        !window->session()->document()->hasCharacter())
        return nullptr;
    return window;
}

void TestMainWindowClips::spaceAndBlendFromTheTimeline() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/walk.animation"),
                              shipped("anim/wave.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::TimelineDock* timeline = window->timelineDock();
    QComboBox* space = timeline->spaceCombo();
    QVERIFY(space->isEnabled());
    space->setCurrentIndex(space->findData(int(core::InterpolationSpace::World)));
    QCOMPARE(session.interpolationSpace(), core::InterpolationSpace::World);
    space->setCurrentIndex(space->findData(int(core::InterpolationSpace::Local)));
    QCOMPARE(session.interpolationSpace(), core::InterpolationSpace::Local);

    // Item 0 is "none"; the current clip (walk, item 1) cannot be blended with itself.
    QComboBox* blend = timeline->blendCombo();
    QCOMPARE(blend->count(), 3);
    auto* model = qobject_cast<QStandardItemModel*>(blend->model());
    QVERIFY(model && !model->item(1)->isEnabled() && model->item(2)->isEnabled());
    blend->setCurrentIndex(2);
    QCOMPARE(session.blendClip(), 1);

    // The weight typed in, as a user does: select all, type, Enter.
    auto* weight = timeline->findChild<QDoubleSpinBox*>(QStringLiteral("blendWeightSpin"));
    QVERIFY(weight && weight->isEnabled());
    for (const char* text : {"0.25", "1", "0.5"}) {
        weight->setFocus();
        weight->selectAll();
        QTest::keyClicks(weight, QString::fromLatin1(text));
        QTest::keyClick(weight, Qt::Key_Return);
        QCOMPARE(session.blendWeight(), QString::fromLatin1(text).toDouble());
    }

    // Crossfade: the weight ramps, then wave is the clip and the blend ends.
    auto* seconds = timeline->findChild<QDoubleSpinBox*>(QStringLiteral("crossfadeSpin"));
    seconds->setValue(0.2);
    timeline->findChild<QAction*>(QStringLiteral("crossfadeAction"))->trigger();
    QVERIFY(session.isCrossfading());
    QVERIFY(!weight->isEnabled());
    QTRY_COMPARE_WITH_TIMEOUT(session.currentClip(), 1, 3000);
    QCOMPARE(session.blendClip(), -1);
    QCOMPARE(blend->currentIndex(), 0);
    QCOMPARE(timeline->clipCombo()->currentIndex(), 1);
}

// The Speed box gave 0.20 for "0.25" and 1.00 for "1.5" while every keystroke was applied.
void TestMainWindowClips::speedTakesWhatIsTyped() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/walk.animation")});
    QVERIFY(window);
    auto* speed = window->timelineDock()->findChild<QDoubleSpinBox*>(QStringLiteral("speedSpin"));
    for (const char* text : {"0.25", "1.5", "-2"}) {
        speed->setFocus();
        speed->selectAll();
        QTest::keyClicks(speed, QString::fromLatin1(text));
        QTest::keyClick(speed, Qt::Key_Return);
        QCOMPARE(window->session()->speed(), QString::fromLatin1(text).toDouble());
    }
}

#if SKIN_HAVE_IMPORT
void TestMainWindowClips::scaledClipMovesToThePaletteAndSaysSo() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("grow.gltf"));
    QVERIFY(scaled_gltf::writeFile(file, scaled_gltf::scaledTriangleGltf()));
    auto window = openWindow({file});
    QVERIFY(window);
    for (QWidget* w : QApplication::topLevelWidgets())  // the import report, if shown
        if (w != window.get() && w->isWindow() && w->isVisible()) w->close();
    ui::Session& session = *window->session();
    QCOMPARE(session.backendName(), QStringLiteral("gpu-lbs-palette"));
    ui::BackendDock* dock = window->backendDock();
    auto* combo = dock->backendCombo();
    QCOMPARE(combo->currentData(Qt::UserRole + 1).toString(), QStringLiteral("gpu-lbs-palette"));
    auto* notice = dock->findChild<QLabel*>(QStringLiteral("backendNotice"));
    QVERIFY(notice && notice->isVisible());
    QVERIFY(notice->toolTip().contains(QStringLiteral("'bone'")));
    QVERIFY2(notice->height() < 2 * notice->fontMetrics().lineSpacing(), "one line");
    auto* stats = dock->findChild<QGroupBox*>(QStringLiteral("frameStats"));
    QVERIFY(stats->height() >= stats->minimumSizeHint().height());
    // Choosing a backend that takes scale clears the notice.
    combo->setCurrentIndex(combo->findData(QStringLiteral("gpu-dqs"), Qt::UserRole + 1));
    QCOMPARE(session.backendName(), QStringLiteral("gpu-dqs"));
    QVERIFY(!notice->isVisible());
}
#endif

SKIN_WINDOW_TEST_MAIN(TestMainWindowClips)

#include "tst_main_window_clips.moc"
