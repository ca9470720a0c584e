// The main window as a user lives in it (needs a display: xvfb-run in CI):
// - View ▸ Benchmark opens the benchmark in its own window and leaves the layout alone;
// - View ▸ Reset Layout puts every dock back at the default geometry, whatever was done;
// - save dialogs start in the folder that kind of file was last saved to, never in the
//   folder files were opened from;
// - the display mode and the skeleton overlay come back after a restart;
// - an import's report is offered (status bar, File menu), not forced on the user.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeView>
#include <QtTest>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "test_config.h"
#include "ui/docks/backend_dock.h"
#include "ui/docks/benchmark_dock.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/docks/skeleton_dock.h"
#include "ui/docks/timeline_dock.h"
#include "ui/docks/weights_dock.h"
#include "ui/internal/color_legend.h"
#include "ui/main_window.h"
#include "ui/preferences.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

QString data(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

QString shipped(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}

// Where every visible dock and the viewport sit in the window.
std::map<QString, QRect> layoutOf(ui::MainWindow& window) {
    std::map<QString, QRect> out;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>())  // shown, not behind a tab
        if (dock->isVisible() && !dock->isFloating() && !dock->visibleRegion().isEmpty())
            out[dock->objectName()] = QRect(dock->mapTo(&window, QPoint(0, 0)), dock->size());
    out[QStringLiteral("statusBar")] =
        QRect(window.statusBar()->mapTo(&window, QPoint(0, 0)), window.statusBar()->size());
    out[QStringLiteral("viewport")] =
        QRect(window.viewport()->mapTo(&window, QPoint(0, 0)), window.viewport()->size());
    return out;
}

QString describe(const std::map<QString, QRect>& layout) {
    QStringList parts;
    for (const auto& [name, r] : layout)
        parts << QStringLiteral("%1 %2,%3 %4x%5")
                     .arg(name)
                     .arg(r.x())
                     .arg(r.y())
                     .arg(r.width())
                     .arg(r.height());
    return parts.join(QStringLiteral("; "));
}

}  // namespace

class TestMainWindowWorkbench : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void benchmarkOpensInItsOwnWindow();
    void resetLayoutRestoresTheDefaultGeometry();
    void saveFoldersArePerKindAndNotTheOpenFolder();
    void displayModeAndSkeletonSurviveRestart();
    void filteringKeepsTheSelectedJoint();
    void dominantLegendListsEveryJoint();
    void playingWithAVertexSelectedSkinsOneVertex();
    void keyCounterTakesATypedKey();
    void frameSelectedFramesTheJointInContext();
#if SKIN_HAVE_IMPORT
    void frameAllFitsATinyStickFigure();
    void importReportIsOfferedNotForced();
    void openCharacterOnMotionCaptureAsks();
#endif

private:
    std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files,
                                               QSize size = QSize(1280, 800));
    QTemporaryDir m_settingsDir;
};

void TestMainWindowWorkbench::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_workbench"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindowWorkbench::init() {
    QSettings().clear();
}

std::unique_ptr<ui::MainWindow> TestMainWindowWorkbench::openWindow(const QStringList& files,
                                                                    QSize size) {
    auto window = std::make_unique<ui::MainWindow>();
    if (size.isValid()) window->resize(size);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    QApplication::setActiveWindow(window.get());
    if (!files.isEmpty()) {
        window->openFiles(files);
        if (!window->session()->document()->waitForIdle() ||
            !window->session()->document()->hasCharacter())
            return nullptr;
    }
    QTest::qWait(50);  // the default sizes are applied once the window is laid out
    return window;
}

// Seen: the benchmark docked under the timeline shrank the viewport to ~240 px, the left
// column to ~180 px (joint names "…"), and grew the window past the screen.
void TestMainWindowWorkbench::benchmarkOpensInItsOwnWindow() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    const QSize windowSize = window->size();
    const auto before = layoutOf(*window);
    window->benchmarkDock()->toggleViewAction()->trigger();
    QTRY_VERIFY(window->benchmarkDock()->isVisible());
    QTest::qWait(50);
    QVERIFY(window->benchmarkDock()->isFloating());
    QVERIFY2(window->benchmarkDock()->width() >= 700 && window->benchmarkDock()->height() >= 450,
             qPrintable(QStringLiteral("benchmark window %1 x %2")
                            .arg(window->benchmarkDock()->width())
                            .arg(window->benchmarkDock()->height())));
    QCOMPARE(window->size(), windowSize);
    const auto after = layoutOf(*window);
    QVERIFY2(after == before, qPrintable(describe(before) + "\n-> " + describe(after)));
    // Closing it leaves the layout as it was too.
    window->benchmarkDock()->toggleViewAction()->trigger();
    QTRY_VERIFY(!window->benchmarkDock()->isVisible());
    QVERIFY(layoutOf(*window) == before);
}

// Seen: after the benchmark was docked and closed, the timeline stayed huge and Reset
// Layout did not bring it back.
void TestMainWindowWorkbench::resetLayoutRestoresTheDefaultGeometry() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    const auto fresh = layoutOf(*window);
    // What a user does: dock the benchmark under the timeline and give it room, move the
    // weights to the left, float the skeleton, close the backend, then reset.
    ui::BenchmarkDock* bench = window->benchmarkDock();
    bench->setFloating(false);
    window->addDockWidget(Qt::BottomDockWidgetArea, bench, Qt::Vertical);
    bench->show();
    window->resizeDocks({bench}, {460}, Qt::Vertical);
    window->addDockWidget(Qt::LeftDockWidgetArea, window->weightsDock());
    window->skeletonDock()->setFloating(true);
    window->backendDock()->close();
    QTest::qWait(50);
    bench->close();
    QTest::qWait(50);
    QVERIFY(layoutOf(*window) != fresh);
    window->resetLayout();
    QTest::qWait(100);
    // The docked benchmark and the two-dock left column may have grown the window past its
    // minimum height; the reference is then a fresh window of the size it has now.
    auto reference = window->size() == QSize(1280, 800)
                         ? nullptr
                         : openWindow({data("arm.basemesh")}, window->size());
    const auto expected = reference ? layoutOf(*reference) : fresh;
    QTRY_VERIFY2_WITH_TIMEOUT(
        layoutOf(*window) == expected,
        qPrintable(describe(expected) + "\n-> " + describe(layoutOf(*window))), 3000);
    QVERIFY(!bench->isVisible());
    QVERIFY(bench->isFloating());
}

// Seen: a CSV export offered the folder a model had been opened from (the system's model
// folder). Each kind of file remembers its own folder; the default is the documents folder.
void TestMainWindowWorkbench::saveFoldersArePerKindAndNotTheOpenFolder() {
    using ui::prefs::SaveKind;
    QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (!QFileInfo(documents).isDir())
        documents = QStandardPaths::writableLocation(QStandardPaths::HomeLocation);
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    const QString opened = QFileInfo(data("arm.basemesh")).absolutePath();
    QCOMPARE(ui::prefs::read(ui::prefs::kOpenDirectory), opened);
    for (SaveKind kind :
         {SaveKind::Screenshot, SaveKind::DeformedMesh, SaveKind::Gltf, SaveKind::BenchmarkCsv})
        QCOMPARE(ui::prefs::saveDirectory(kind), documents);
    QTemporaryDir shots, meshes;
    ui::prefs::rememberSaveDirectory(SaveKind::Screenshot, shots.filePath("a.png"));
    ui::prefs::rememberSaveDirectory(SaveKind::DeformedMesh, meshes.filePath("a.obj"));
    QCOMPARE(ui::prefs::saveDirectory(SaveKind::Screenshot),
             QFileInfo(shots.path()).absoluteFilePath());
    QCOMPARE(ui::prefs::saveDirectory(SaveKind::DeformedMesh),
             QFileInfo(meshes.path()).absoluteFilePath());
    QCOMPARE(ui::prefs::saveDirectory(SaveKind::BenchmarkCsv), documents);
    // Opening another file moves the open folder only.
    window->openFiles({data("arm_bend.animation")});
    QVERIFY(window->session()->document()->waitForIdle());
    QCOMPARE(ui::prefs::saveDirectory(SaveKind::Screenshot),
             QFileInfo(shots.path()).absoluteFilePath());
    // A remembered folder that has gone falls back to the default.
    const QString gone = shots.path();
    shots.remove();
    QVERIFY(!QFileInfo(gone).exists());
    QCOMPARE(ui::prefs::saveDirectory(SaveKind::Screenshot), documents);
}

void TestMainWindowWorkbench::displayModeAndSkeletonSurviveRestart() {
    {
        auto window = openWindow({data("arm.basemesh")});
        QVERIFY(window);
        QCOMPARE(window->session()->displayMode(), ui::Session::DisplayMode::Shaded);
        QComboBox* mode = window->weightsDock()->modeCombo();
        mode->setCurrentIndex(mode->findData(int(ui::Session::DisplayMode::DominantJoint)));
        QCOMPARE(window->session()->displayMode(), ui::Session::DisplayMode::DominantJoint);
        window->session()->setSkeletonVisible(false);
        window->close();
    }
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    QCOMPARE(window->session()->displayMode(), ui::Session::DisplayMode::DominantJoint);
    QVERIFY(!window->session()->isSkeletonVisible());
    QCOMPARE(window->weightsDock()->modeCombo()->currentData().toInt(),
             int(ui::Session::DisplayMode::DominantJoint));
    // A value no mode has (an older or newer build) falls back to Shaded.
    window->close();
    ui::prefs::write(ui::prefs::kDisplayMode, 999);
    auto again = openWindow({});
    QVERIFY(again);
    QCOMPARE(again->session()->displayMode(), ui::Session::DisplayMode::Shaded);
}

// Seen: typing in the Skeleton filter changed the selected joint (the tree's current row
// moved as rows were filtered out).
void TestMainWindowWorkbench::filteringKeepsTheSelectedJoint() {
    auto window = openWindow({shipped("mesh/body.basemesh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const int hand = session.document()->character()->skeleton.findJoint("hand_l");
    QVERIFY(hand > 0);
    session.setSelectedJoint(hand);
    auto* filter = window->skeletonDock()->findChild<QLineEdit*>(QStringLiteral("jointFilter"));
    QVERIFY(filter);
    filter->setFocus();
    QTest::keyClicks(filter, QStringLiteral("spine"));  // hides hand_l
    QCOMPARE(session.selectedJoint(), hand);
    QTest::keyClicks(filter, QStringLiteral("_0"));
    QCOMPARE(session.selectedJoint(), hand);
    filter->clear();  // the clear button's effect
    QCOMPARE(session.selectedJoint(), hand);
    QTreeView* tree = window->skeletonDock()->treeView();
    QCOMPARE(tree->currentIndex().data().toString(), QStringLiteral("hand_l"));
    // A filter that keeps the joint keeps it current in the tree.
    QTest::keyClicks(filter, QStringLiteral("hand"));
    QCOMPARE(session.selectedJoint(), hand);
    QCOMPARE(tree->currentIndex().data().toString(), QStringLiteral("hand_l"));
}

// Seen: the dominant-joint legend listed 5 of the body's 60 dominating joints.
void TestMainWindowWorkbench::dominantLegendListsEveryJoint() {
    auto window = openWindow({shipped("mesh/body.basemesh")});
    QVERIFY(window);
    window->session()->setDisplayMode(ui::Session::DisplayMode::DominantJoint);
    auto* legend = window->findChild<ui::ColorLegend*>(QStringLiteral("colorLegend"));
    QVERIFY(legend);
    const core::Character& c = *window->session()->document()->character();
    std::set<std::uint32_t> dominating;  // counted here from the mesh itself
    for (int v = 0; v < c.mesh.vertexCount(); ++v)
        dominating.insert(c.mesh.influences(v)[size_t(c.mesh.dominantSlot(v))].joint);
    QCOMPARE(legend->labels().size(), qsizetype(dominating.size()));
    for (std::uint32_t j : dominating) {
        const QString name = QString::fromStdString(c.skeleton.name(int(j)));
        QVERIFY2(legend->labels().join('\n').contains(name + QStringLiteral(":")),
                 qPrintable(name));
    }
    // It scrolls rather than pushing the dock's other contents away.
    auto* scroll = window->findChild<QScrollArea*>(QStringLiteral("legendScroll"));
    QVERIFY(scroll && scroll->isVisible());
    QVERIFY(scroll->height() < legend->sizeHint().height());
    QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
}

// Seen: with a vertex selected, the Session's CPU twin skinned the whole mesh every frame
// to place the viewport's marker.
void TestMainWindowWorkbench::playingWithAVertexSelectedSkinsOneVertex() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/walk.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setSelectedVertex(1000);
    session.setPlaying(true);
    QTest::qWait(100);
    const int before = session.wholeMeshSkinCount();
    const double start = session.time();
    QTest::qWait(600);
    QVERIFY(session.time() != start);  // it played
    QCOMPARE(session.wholeMeshSkinCount(), before);
    // The marker's vertex is the method's own: the seed formula, here in double.
    const glm::vec3 v = session.deformedVertex(1000);
    const glm::vec3 all = session.deformedPositions()[1000];
    QVERIFY(glm::length(v - all) < 1e-5f);
}

// The timeline's key counter follows the time and takes a key typed into it.
void TestMainWindowWorkbench::keyCounterTakesATypedKey() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/walk.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Animation& walk = *session.currentAnimation();
    auto* spin = window->timelineDock()->findChild<QSpinBox*>(QStringLiteral("keySpin"));
    QVERIFY(spin && spin->isVisible());
    QCOMPARE(spin->maximum(), walk.frameCount() - 1);
    session.setPlaying(false);
    session.setTime(walk.keyTime(7));
    QCOMPARE(spin->value(), 7);
    // Typed as a user does: select all, type, Enter.
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("23"));
    QCOMPARE(session.keyInterval().current, 7);  // nothing moves before Enter
    QTest::keyClick(spin, Qt::Key_Return);
    QVERIFY(!session.isPlaying());
    QCOMPARE(session.time(), walk.keyTime(23));
    QCOMPARE(session.keyInterval().current, 23);
    QCOMPARE(session.keyInterval().ratio, 0.0f);
    // Past the last key: the last key.
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("999"));
    QTest::keyClick(spin, Qt::Key_Return);
    QCOMPARE(session.keyInterval().current, walk.frameCount() - 1);
    auto* label = window->timelineDock()->findChild<QLabel*>(QStringLiteral("keyLabel"));
    QCOMPARE(label->text(), QStringLiteral("/ %1").arg(walk.frameCount() - 1));
    // Seen: while playing, each frame overwrote what was being typed.
    session.setPlaying(true);
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("1"));
    QTest::qWait(200);  // a few frames
    QTest::keyClicks(spin, QStringLiteral("2"));
    QTest::keyClick(spin, Qt::Key_Return);
    QVERIFY(!session.isPlaying());
    QCOMPARE(session.keyInterval().current, 12);
    // Without the focus it follows the playback again.
    window->viewport()->setFocus();
    session.setTime(walk.keyTime(3));
    QCOMPARE(spin->value(), 3);
}

// Shift+F: the selected joint and the joints under it fill the view; nothing selected:
// the whole character, as F.
void TestMainWindowWorkbench::frameSelectedFramesTheJointInContext() {
    auto window = openWindow({shipped("mesh/body.basemesh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::ViewportWidget& view = *window->viewport();
    view.frameAll();
    const render::OrbitCamera all = view.camera();
    const int hand = session.document()->character()->skeleton.findJoint("hand_l");
    session.setSelectedJoint(hand);
    view.setFocus();
    QTest::keyClick(&view, Qt::Key_F, Qt::ShiftModifier);
    const render::OrbitCamera framed = view.camera();
    const glm::vec3 wrist = session.pose().positions[size_t(hand)];
    QVERIFY2(
        glm::length(framed.target - wrist) < 0.15f,
        qPrintable(
            QStringLiteral("target %1 m from the wrist").arg(glm::length(framed.target - wrist))));
    QVERIFY(framed.distance < all.distance / 3.0f);
    QCOMPARE(framed.yawDeg, all.yawDeg);  // the view direction stays
    // Every finger joint is in view.
    for (int j = 0; j < session.pose().jointCount(); ++j) {
        int up = j;
        while (up >= 0 && up != hand) up = session.document()->character()->skeleton.parent(up);
        if (up != hand) continue;
        const QPointF p = view.jointPosition(j);
        QVERIFY2(view.rect().contains(p.toPoint()), qPrintable(QString::number(j)));
    }
    // Nothing selected: the whole character.
    session.setSelectedJoint(-1);
    QTest::keyClick(&view, Qt::Key_F, Qt::ShiftModifier);
    QVERIFY(std::abs(view.camera().distance - all.distance) < 1e-3f * all.distance);
}

#if SKIN_HAVE_IMPORT
// F on a BVH stick figure (its joints in centimetres, no mesh of its own): every joint in
// view at every time of the clip checked, the figure a good part of it.
void TestMainWindowWorkbench::frameAllFitsATinyStickFigure() {
    auto window = openWindow({QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/BVH/01_01.bvh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    ui::ViewportWidget& view = *window->viewport();
    session.setPlaying(false);
    view.setFocus();
    QTest::keyClick(&view, Qt::Key_F);
    double top = 1e9, bottom = -1e9;
    const double duration = session.duration();
    for (double t : {0.0, duration / 2.0, duration}) {
        session.setTime(t);
        for (int j = 0; j < session.pose().jointCount(); ++j) {
            const QPointF p = view.jointPosition(j);
            QVERIFY2(view.rect().contains(p.toPoint()),
                     qPrintable(QStringLiteral("joint %1 at %2 s").arg(j).arg(t)));
            if (t == 0.0) {
                top = std::min(top, p.y());
                bottom = std::max(bottom, p.y());
            }
        }
    }
    // F frames the whole clip (it stays in view while it plays), and 01_01 travels: the
    // figure at one time is a fifth of the height or more, not a speck.
    QVERIFY2(bottom - top > 0.2 * view.height(),
             qPrintable(QStringLiteral("%1 px of %2").arg(bottom - top).arg(view.height())));
}

// Seen: a report window after every import, lines cut off sideways.
void TestMainWindowWorkbench::importReportIsOfferedNotForced() {
    auto window = openWindow({});
    QVERIFY(window);
    QVERIFY(!window->importReportAction()->isEnabled());
    auto* button = window->findChild<QToolButton*>(QStringLiteral("showImportReportButton"));
    QVERIFY(button);
    QVERIFY(!button->isVisible());
    window->openFiles({QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X")});
    QVERIFY(window->session()->document()->waitForIdle());
    QVERIFY(window->session()->document()->hasCharacter());
    QVERIFY(!window->session()->document()->lastImportReport().isEmpty());
    QTest::qWait(100);
    QVERIFY(!window->importReportDialog());  // not forced on the user
    QVERIFY(window->importReportAction()->isEnabled());
    QVERIFY(button->isVisible());
    QTest::mouseClick(button, Qt::LeftButton);
    QTRY_VERIFY(window->importReportDialog() && window->importReportDialog()->isVisible());
    QDialog* dialog = window->importReportDialog();
    QVERIFY(!dialog->isModal());
    QVERIFY(dialog->isSizeGripEnabled());
    auto* text = dialog->findChild<QPlainTextEdit*>(QStringLiteral("importReportText"));
    QVERIFY(text);
    QCOMPARE(text->lineWrapMode(), QPlainTextEdit::WidgetWidth);
    QCOMPARE(text->toPlainText(), window->session()->document()->lastImportReport());
    // Nothing is cut off sideways: no horizontal scroll range at any width.
    dialog->resize(360, 400);
    QTest::qWait(50);
    QCOMPARE(text->horizontalScrollBar()->maximum(), 0);
    dialog->close();
    QTRY_VERIFY(!window->importReportDialog());
    // A seed character has no report: the offer goes.
    window->openFiles({data("arm.basemesh")});
    QVERIFY(window->session()->document()->waitForIdle());
    QVERIFY(!window->importReportAction()->isEnabled());
    QVERIFY(!button->isVisible());
    // From the File menu after the next import.
    window->openFiles({QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X")});
    QVERIFY(window->session()->document()->waitForIdle());
    window->importReportAction()->trigger();
    QTRY_VERIFY(window->importReportDialog() && window->importReportDialog()->isVisible());
}

// Seen: File ▸ Open Character on a BVH file silently added its motion to the open character.
void TestMainWindowWorkbench::openCharacterOnMotionCaptureAsks() {
    const QString bvh = QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/BVH/01_01.bvh");
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const auto arm = session.document()->character();
    const int clips = int(session.document()->clips().size());
    const auto question = [&] {
        return window->findChild<QMessageBox*>(QStringLiteral("motionFileDialog"));
    };
    // Cancel: nothing changes.
    window->openCharacterFile(bvh);
    QTRY_VERIFY(question() && question()->isVisible());
    QVERIFY(question()->text().contains(QStringLiteral("01_01.bvh")));
    question()->button(QMessageBox::Cancel)->click();
    QTRY_VERIFY(!question());
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(session.document()->character(), arm);
    QCOMPARE(int(session.document()->clips().size()), clips);
    // Add to the current character: one more clip on the same character.
    window->openCharacterFile(bvh);
    QTRY_VERIFY(question());
    auto* add = question()->findChild<QPushButton*>(QStringLiteral("addAsClipButton"));
    QVERIFY(add && add->text().contains(QString::fromStdString(arm->name)));
    add->click();
    QVERIFY(session.document()->waitForIdle());
    // (The arm's joints share no name with the BVH's: the session asks about the mapping,
    // or refuses; either way the arm stays the character.)
    QCOMPARE(session.document()->character(), arm);
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QDialog*>(w); box && box->isVisible()) box->close();
    // Open as its own character: the stick figure replaces the arm.
    window->openCharacterFile(bvh);
    QTRY_VERIFY(question());
    question()->findChild<QPushButton*>(QStringLiteral("openAsCharacterButton"))->click();
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(session.document()->character() != arm);
    QVERIFY(session.document()->character()->skeleton.jointCount() >
            20);  // the CMU skeleton: 31 joints
    QCOMPARE(int(session.document()->clips().size()), 1);
}
#endif

SKIN_WINDOW_TEST_MAIN(TestMainWindowWorkbench)

#include "tst_main_window_workbench.moc"
