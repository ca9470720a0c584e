// MainWindow: the menus (File, View, Playback, Help) and their actions; the window's
// construction, docks and settings are in main_window.cpp, the file dialogs in
// main_window_files.cpp.
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QMenuBar>
#include <QTimer>

#include "ui/docks/backend_dock.h"
#include "ui/docks/benchmark_dock.h"
#include "ui/docks/compare_dock.h"
#include "ui/docks/curves_dock.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/docks/skeleton_dock.h"
#include "ui/docks/timeline_dock.h"
#include "ui/docks/vertex_dock.h"
#include "ui/docks/weights_dock.h"
#include "ui/internal/legend_content.h"
#include "ui/main_window.h"
#include "ui/preferences.h"
#include "ui/recent_files.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace ui {

void MainWindow::createMenus() {
    createFileMenu();
    createViewMenu();
    createPlaybackMenu();
    createHelpMenu();
}

void MainWindow::createFileMenu() {
    QMenu* menu = menuBar()->addMenu(tr("&File"));
    QAction* open = menu->addAction(tr("&Open Character…"), this, &MainWindow::openCharacterDialog);
    open->setShortcut(QKeySequence::Open);
    m_openAnimationAction =
        menu->addAction(tr("Open &Animation…"), this, &MainWindow::openAnimationDialog);
    m_openAnimationAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    QMenu* recentMenu = menu->addMenu(tr("Open &Recent"));
    m_recent = new RecentFiles(recentMenu, this);
    connect(m_recent, &RecentFiles::fileTriggered, this,
            [this](const QString& path) { openFiles({path}); });
    m_reloadAction = menu->addAction(tr("Re&load"), m_session, &Session::reload);
    m_reloadAction->setShortcut(QKeySequence::Refresh);
    m_importReportAction =
        menu->addAction(tr("Import &Report…"), this, &MainWindow::showImportReport);
    m_importReportAction->setEnabled(false);
    menu->addSeparator();
    m_exportAction = menu->addAction(tr("&Export Deformed Mesh…"), this, &MainWindow::exportDialog);
    m_exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
#if SKIN_HAVE_IMPORT
    m_exportGltfAction =
        menu->addAction(tr("Export Character as &glTF…"), this, &MainWindow::exportGltfDialog);
#endif
    m_exportPoseAction = menu->addAction(tr("Export &Pose…"), this, &MainWindow::exportPoseDialog);
    m_exportPoseAction->setToolTip(
        tr("The skeleton as shown (hand rotations included) as a one-key clip"));
    m_screenshotAction =
        menu->addAction(tr("Save &Screenshot…"), this, &MainWindow::screenshotDialog);
    m_screenshotAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    menu->addSeparator();
    QAction* quit = menu->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
}

void MainWindow::createViewMenu() {
    QMenu* menu = menuBar()->addMenu(tr("&View"));
    m_modeGroup = new QActionGroup(this);
    int key = Qt::Key_1;
    for (const auto& [mode, text] : displayModeNames()) {
        QAction* action = menu->addAction(text);
        action->setCheckable(true);
        action->setData(int(mode));
        action->setShortcut(QKeySequence(Qt::CTRL | key++));
        m_modeGroup->addAction(action);
        connect(action, &QAction::triggered, this,
                [this, mode = mode] { m_session->setDisplayMode(mode); });
    }
    menu->addSeparator();
    m_skeletonAction = menu->addAction(tr("Show S&keleton"));
    m_skeletonAction->setCheckable(true);
    m_skeletonAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    connect(m_skeletonAction, &QAction::toggled, m_session, &Session::setSkeletonVisible);
    // The orientation aids, wired both ways to the Session's ViewOverlays.
    ViewOverlays* overlays = m_session->overlays();
    const auto addAid = [&](const QString& text, const char* name, bool on,
                            void (ViewOverlays::*set)(bool), void (ViewOverlays::*changed)(bool)) {
        QAction* action = menu->addAction(text);
        action->setObjectName(QLatin1String(name));
        action->setCheckable(true);
        action->setChecked(on);
        connect(action, &QAction::toggled, overlays, set);
        connect(overlays, changed, action, &QAction::setChecked);
    };
    addAid(tr("&Grid"), "gridAction", overlays->isGridVisible(), &ViewOverlays::setGridVisible,
           &ViewOverlays::gridVisibleChanged);
    addAid(tr("Axis Gi&zmo"), "axisGizmoAction", overlays->isAxisGizmoVisible(),
           &ViewOverlays::setAxisGizmoVisible, &ViewOverlays::axisGizmoVisibleChanged);
    addAid(tr("Joint A&xes"), "jointAxesAction", overlays->areJointAxesVisible(),
           &ViewOverlays::setJointAxesVisible, &ViewOverlays::jointAxesVisibleChanged);
    addAid(tr("Joint &Names"), "jointNamesAction", overlays->areJointNamesVisible(),
           &ViewOverlays::setJointNamesVisible, &ViewOverlays::jointNamesVisibleChanged);
    m_frameAction = menu->addAction(tr("&Frame Character"), m_viewport, &ViewportWidget::frameAll);
    m_frameAction->setShortcut(QKeySequence(Qt::Key_F));
    m_frameSelectedAction =
        menu->addAction(tr("Frame &Selected"), m_viewport, &ViewportWidget::frameSelected);
    m_frameSelectedAction->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F));
    menu->addSeparator();
    for (QDockWidget* dock :
         {static_cast<QDockWidget*>(m_skeletonDock), static_cast<QDockWidget*>(m_inspectorDock),
          static_cast<QDockWidget*>(m_weightsDock), static_cast<QDockWidget*>(m_timelineDock),
          static_cast<QDockWidget*>(m_backendDock), static_cast<QDockWidget*>(m_benchmarkDock),
          static_cast<QDockWidget*>(m_vertexDock), static_cast<QDockWidget*>(m_curvesDock),
          static_cast<QDockWidget*>(m_compareDock)})
        menu->addAction(dock->toggleViewAction());
    // Shown from the menu, the compare tab comes to the front with the width its figures need.
    connect(m_compareDock->toggleViewAction(), &QAction::triggered, this, [this](bool shown) {
        if (!shown) return;
        QTimer::singleShot(0, this, [this] {
            m_compareDock->raise();
            if (!m_compareDock->isFloating() && m_compareDock->width() < 360)
                resizeDocks({m_compareDock}, {380}, Qt::Horizontal);
        });
    });
    // Shown from the menu, the vertex tab comes to the front and the curves get a height.
    connect(m_vertexDock->toggleViewAction(), &QAction::triggered, this, [this](bool shown) {
        if (shown) QTimer::singleShot(0, m_vertexDock, &QDockWidget::raise);
    });
    connect(m_curvesDock->toggleViewAction(), &QAction::triggered, this, [this](bool shown) {
        if (!shown) return;
        QTimer::singleShot(0, this, [this] {
            m_curvesDock->raise();
            if (!m_curvesDock->isFloating() && m_curvesDock->height() < 260)
                resizeDocks({m_curvesDock}, {300}, Qt::Vertical);
        });
    });
    // Shown from the menu, the benchmark gets room for its table and chart: its window
    // centred over this one, or (docked back by the user) the height it needs.
    connect(m_benchmarkDock->toggleViewAction(), &QAction::triggered, this, [this](bool shown) {
        if (!shown) return;
        QTimer::singleShot(0, this, [this] {
            m_benchmarkDock->raise();  // to the front when the user made it a tab
            if (m_benchmarkDock->isFloating())
                placeBenchmarkWindow();
            else if (m_benchmarkDock->height() < 400)
                resizeDocks({m_benchmarkDock}, {460}, Qt::Vertical);
        });
    });
    menu->addSeparator();
    menu->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);
}

void MainWindow::createPlaybackMenu() {
    QMenu* menu = menuBar()->addMenu(tr("&Playback"));
    // In the menu bar, the shortcuts work wherever the focus is in the window.
    for (QAction* action : m_timelineDock->playbackActions()) menu->addAction(action);
    menu->addSeparator();
    QAction* loop = menu->addAction(tr("&Loop"));
    loop->setCheckable(true);
    loop->setChecked(m_session->isLooping());
    loop->setShortcut(QKeySequence(Qt::Key_L));
    connect(loop, &QAction::toggled, m_session, &Session::setLooping);
    connect(m_session, &Session::loopingChanged, loop, &QAction::setChecked);
}

void MainWindow::createHelpMenu() {
    QMenu* menu = menuBar()->addMenu(tr("&Help"));
    menu->addAction(tr("&Mouse and Keyboard"), this, &MainWindow::showControls)
        ->setShortcut(QKeySequence::HelpContents);
    menu->addAction(tr("&About Skinspect"), this, &MainWindow::showAbout)
        ->setMenuRole(QAction::AboutRole);
}

}  // namespace ui
