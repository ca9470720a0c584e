#include "ui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFontDatabase>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "render/gpu_backends.h"
#include "ui/docks/backend_dock.h"
#include "ui/docks/benchmark_dock.h"
#include "ui/docks/compare_dock.h"
#include "ui/docks/curves_dock.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/docks/skeleton_dock.h"
#include "ui/docks/timeline_dock.h"
#include "ui/docks/vertex_dock.h"
#include "ui/docks/weights_dock.h"
#include "ui/internal/import_loading.h"
#include "ui/internal/legend_content.h"
#include "ui/preferences.h"
#include "ui/recent_files.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace ui {

namespace {

constexpr int kStateVersion = 4;     // bump when the dock set or the default layout changes
constexpr int kBackendHeight = 170;  // px: the Backend dock's default height
constexpr int kStatusMessageMs = 6000;
constexpr int kErrorLinesShown = 8;

bool isCharacterFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("basemesh") || suffix == QLatin1String("skeleton");
}

bool isKnownFile(const QString& path) {
    return internal::isSeedFile(path) || internal::isImportFile(path);
}

// A display mode read back from the settings: Shaded for a value no mode has.
Session::DisplayMode displayModeFromInt(int value) {
    for (const auto& [mode, name] : displayModeNames())
        if (int(mode) == value) return mode;
    return Session::DisplayMode::Shaded;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_session(new Session(this)), m_viewport(new ViewportWidget(m_session)) {
    setObjectName(QStringLiteral("mainWindow"));
    m_session->setBackendName(QStringLiteral("gpu-lbs-seed"));
    setCentralWidget(m_viewport);
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    createDocks();
    createMenus();
    createStatusBar();
    connectSession();
    restoreSettings();
    updateTitle();
    updateActions();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
    m_skeletonDock = new SkeletonDock(this);
    m_inspectorDock = new JointInspectorDock(this);
    m_weightsDock = new WeightsDock(this);
    m_timelineDock = new TimelineDock(this);
    m_backendDock = new BackendDock(this);
    m_benchmarkDock = new BenchmarkDock(this);
    m_vertexDock = new VertexDock(this);
    m_curvesDock = new CurvesDock(this);
    m_compareDock = new CompareDock(this);
    m_compareDock->setSession(m_session);
    m_skeletonDock->setSession(m_session);
    m_inspectorDock->setSession(m_session);
    m_weightsDock->setSession(m_session);
    m_timelineDock->setSession(m_session);
    m_backendDock->setSession(m_session);
    m_benchmarkDock->setSession(m_session);
    m_vertexDock->setSession(m_session);
    m_curvesDock->setSession(m_session);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    placeDocks();
}

void MainWindow::placeDocks() {
    // Feature-wise: the hierarchy and the joint on the left, weights and backends on the
    // right, time along the bottom under the viewport only. Sizes come from the docks'
    // size hints, which QMainWindow uses for docks it adds.
    const std::pair<Qt::DockWidgetArea, QDockWidget*> placement[] = {
        {Qt::LeftDockWidgetArea, m_skeletonDock},
        {Qt::LeftDockWidgetArea, m_inspectorDock},
        {Qt::RightDockWidgetArea, m_weightsDock},
        {Qt::RightDockWidgetArea, m_backendDock},
        {Qt::BottomDockWidgetArea, m_timelineDock}};
    for (const auto& [area, dock] : placement) {
        removeDockWidget(dock);
        addDockWidget(area, dock, Qt::Vertical);
        dock->setFloating(false);  // after addDockWidget(): a floating dock stays floating
        dock->show();
    }
    // The benchmark is occasional and wants room (a table and a chart): its own window,
    // closed until View ▸ Benchmark, so that opening it leaves the viewport and the docks as
    // they are. Docked in the bottom area first so that it can be docked back there.
    removeDockWidget(m_benchmarkDock);
    addDockWidget(Qt::BottomDockWidgetArea, m_benchmarkDock, Qt::Vertical);
    m_benchmarkDock->hide();
    m_benchmarkDock->setFloating(true);
    // The picked vertex's derivation: a tab behind the weights (whose "Picked vertex" group
    // gives the quick look). The curves want the width under the viewport: like the
    // benchmark, closed until View ▸ Curves.
    removeDockWidget(m_vertexDock);
    m_vertexDock->setFloating(false);
    tabifyDockWidget(m_weightsDock, m_vertexDock);
    m_vertexDock->show();
    m_weightsDock->raise();
    removeDockWidget(m_curvesDock);
    m_curvesDock->setFloating(false);
    addDockWidget(Qt::BottomDockWidgetArea, m_curvesDock, Qt::Vertical);
    m_curvesDock->hide();
    // Compare: a tab beside the weights (it wants the column's height for its chart),
    // closed until View ▸ Compare; it computes only while shown.
    removeDockWidget(m_compareDock);
    m_compareDock->setFloating(false);
    tabifyDockWidget(m_weightsDock, m_compareDock);
    m_compareDock->hide();
    m_weightsDock->raise();
}

void MainWindow::scheduleDefaultSizes() {
    // Every dock area gets its default size explicitly (not what the last layout left): the
    // columns their docks' preferred widths, the timeline its preferred height, and the
    // weights dock, which lists up to four influences of three lines each, the right
    // column's height but the backend's. Applied once the window is laid out (resizeDocks()
    // works in pixels).
    QTimer::singleShot(0, this, [this] {
        layout()->activate();  // the docks placed since are laid out before they are sized
        const int left =
            std::max(m_skeletonDock->sizeHint().width(), m_inspectorDock->sizeHint().width());
        const int right =
            std::max(m_weightsDock->sizeHint().width(), m_backendDock->sizeHint().width());
        resizeDocks({m_skeletonDock, m_weightsDock}, {left, right}, Qt::Horizontal);
        resizeDocks({m_timelineDock}, {m_timelineDock->sizeHint().height()}, Qt::Vertical);
        resizeDocks({m_skeletonDock, m_inspectorDock},
                    {m_skeletonDock->sizeHint().height(), m_inspectorDock->sizeHint().height()},
                    Qt::Vertical);
        resizeDocks({m_weightsDock, m_backendDock}, {height() - kBackendHeight, kBackendHeight},
                    Qt::Vertical);
    });
}

void MainWindow::createStatusBar() {
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("loadProgress"));
    m_progress->setRange(0, 0);  // the readers report no progress: a busy indicator
    m_progress->setMaximumWidth(160);
    m_progress->setVisible(false);
    m_cancelButton = new QToolButton;
    m_cancelButton->setObjectName(QStringLiteral("cancelLoadButton"));
    m_cancelButton->setText(tr("Cancel"));
    m_cancelButton->setToolTip(tr("Stop the import (the current character stays)"));
    m_cancelButton->setVisible(false);
    connect(m_cancelButton, &QToolButton::clicked, m_session->document(), &Document::cancelLoading);
    m_progressTimer = new QTimer(this);
    m_progressTimer->setInterval(100);
    connect(m_progressTimer, &QTimer::timeout, this, &MainWindow::updateProgress);
    m_reportButton = new QToolButton;
    m_reportButton->setObjectName(QStringLiteral("showImportReportButton"));
    m_reportButton->setText(tr("Import Report…"));
    m_reportButton->setToolTip(tr("What the importer read, substituted and left out"));
    m_reportButton->setAutoRaise(true);
    m_reportButton->setVisible(false);
    connect(m_reportButton, &QToolButton::clicked, this, &MainWindow::showImportReport);
    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("characterSummary"));
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancelButton);
    statusBar()->addPermanentWidget(m_reportButton);
    statusBar()->addPermanentWidget(m_summary);
}

void MainWindow::connectSession() {
    connect(m_session->document(), &Document::loadingChanged, this, [this](bool loading) {
        m_progress->setRange(0, 0);
        m_progress->setVisible(loading);
        m_cancelButton->setVisible(loading);
        m_cancelButton->setEnabled(true);
        if (loading)
            m_progressTimer->start();
        else
            m_progressTimer->stop();
    });
    connect(m_cancelButton, &QToolButton::clicked, this, [this] {
        m_cancelButton->setEnabled(false);
        statusBar()->showMessage(tr("Cancelling…"));
    });
    // The import report is offered (status bar, File menu), never forced on the user.
    // (On loadSucceeded: the Session has this load's report, or none, by then.)
    connect(m_session->document(), &Document::loadSucceeded, this, &MainWindow::offerImportReport);
    connect(m_session->document(), &Document::loadStarted, this,
            [this](const QString& what) { statusBar()->showMessage(what); });
    connect(m_session, &Session::backendNoticeChanged, this, [this](const QString& notice) {
        if (!notice.isEmpty()) statusBar()->showMessage(notice, 2 * kStatusMessageMs);
    });
    connect(m_session->document(), &Document::loadFailed, this, &MainWindow::showLoadError);
    connect(m_session->document(), &Document::loadSucceeded, this,
            [this](const QString& what, const QString& warnings) {
                const QString first = warnings.section('\n', 0, 0);
                statusBar()->showMessage(
                    first.isEmpty() ? what : tr("%1 — warning: %2").arg(what, first),
                    kStatusMessageMs);
            });
    connect(m_session, &Session::characterChanged, this, [this] {
        updateTitle();
        updateActions();
    });
    connect(m_session, &Session::clipsChanged, this, &MainWindow::updateActions);
    // Open Recent lists what the user opened: the mesh of a character (not every clip
    // that came with it), or the animations added to one.
    connect(m_session->document(), &Document::loadSucceeded, this, [this] {
        for (const QString& path : std::exchange(m_pendingRecent, {})) m_recent->add(path);
    });
    connect(m_session->document(), &Document::loadFailed, this,
            [this] { m_pendingRecent.clear(); });
    connect(m_session, &Session::displayModeChanged, this, [this](Session::DisplayMode mode) {
        for (QAction* action : m_modeGroup->actions())
            action->setChecked(action->data().toInt() == int(mode));
    });
    connect(m_session, &Session::skeletonVisibleChanged, m_skeletonAction, &QAction::setChecked);
    for (QAction* action : m_modeGroup->actions())
        action->setChecked(action->data().toInt() == int(m_session->displayMode()));
    m_skeletonAction->setChecked(m_session->isSkeletonVisible());
}

void MainWindow::updateTitle() {
    const auto character = m_session->document()->character();
    setWindowTitle(character ? tr("%1 — Skinspect").arg(QString::fromStdString(character->name))
                             : tr("Skinspect"));
    m_summary->setText(character ? describeCharacter(*character) : tr("No character"));
}

void MainWindow::updateActions() {
    const bool has = m_session->document()->hasCharacter();
    for (QAction* action : {m_reloadAction, m_openAnimationAction, m_exportAction,
                            m_exportPoseAction, m_frameAction, m_frameSelectedAction})
        action->setEnabled(has);
    if (m_exportGltfAction) m_exportGltfAction->setEnabled(has);
}

void MainWindow::placeBenchmarkWindow() {
    // Once per layout (a restored layout has its own place): centred over this window.
    if (m_benchmarkPlaced) return;
    m_benchmarkPlaced = true;
    const QSize wanted(960, 620);
    const QRect frame = geometry();
    QRect placed(QPoint(0, 0), wanted.boundedTo(frame.size() + QSize(200, 200)));
    placed.moveCenter(frame.center());
    m_benchmarkDock->setGeometry(placed);
}

void MainWindow::resetLayout() {
    // Without the docking animation: an animated move ends after the default sizes are
    // applied and puts the old sizes back (seen: the timeline kept a closed benchmark's
    // height).
    const bool animated = isAnimated();
    setAnimated(false);
    m_benchmarkPlaced = false;
    // Every dock out first: an emptied area forgets its size, so the areas come back at
    // their docks' preferred sizes as in a fresh window (resizeDocks() alone did not take
    // on an area that had held a closed dock).
    for (QDockWidget* dock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly))
        removeDockWidget(dock);
    placeDocks();
    scheduleDefaultSizes();
    QTimer::singleShot(0, this, [this, animated] { setAnimated(animated); });
}

void MainWindow::restoreSettings() {
    if (!restoreGeometry(prefs::read(prefs::kWindowGeometry))) resize(1280, 800);
    if (restoreState(prefs::read(prefs::kWindowState), kStateVersion))
        m_benchmarkPlaced = true;  // where the user left it
    else
        scheduleDefaultSizes();
    m_session->setSkeletonVisible(prefs::read(prefs::kShowSkeleton));
    m_session->overlays()->setGridVisible(prefs::read(prefs::kShowGrid));
    m_session->overlays()->setAxisGizmoVisible(prefs::read(prefs::kShowAxisGizmo));
    m_session->overlays()->setJointAxesVisible(prefs::read(prefs::kShowJointAxes));
    m_session->overlays()->setJointNamesVisible(prefs::read(prefs::kShowJointNames));
    m_session->viewportState()->setVsync(prefs::read(prefs::kVsync));
    m_session->viewportState()->setAntialiasing(prefs::read(prefs::kAntialiasing));
    m_session->setBackendName(prefs::read(prefs::kBackend));
    m_session->setDisplayMode(displayModeFromInt(prefs::read(prefs::kDisplayMode)));
}

void MainWindow::saveSettings() const {
    prefs::write(prefs::kWindowGeometry, saveGeometry());
    prefs::write(prefs::kWindowState, saveState(kStateVersion));
    prefs::write(prefs::kShowSkeleton, m_session->isSkeletonVisible());
    prefs::write(prefs::kShowGrid, m_session->overlays()->isGridVisible());
    prefs::write(prefs::kShowAxisGizmo, m_session->overlays()->isAxisGizmoVisible());
    prefs::write(prefs::kShowJointAxes, m_session->overlays()->areJointAxesVisible());
    prefs::write(prefs::kShowJointNames, m_session->overlays()->areJointNamesVisible());
    prefs::write(prefs::kVsync, m_session->viewportState()->vsync());
    prefs::write(prefs::kAntialiasing, m_session->viewportState()->antialiasing());
    prefs::write(prefs::kBackend, m_session->backendName());
    prefs::write(prefs::kDisplayMode, int(m_session->displayMode()));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    m_benchmarkDock->cancel();  // the dock joins its worker when destroyed
    m_compareDock->cancelScan();
    QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (!event->mimeData()->hasUrls()) return;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && isKnownFile(url.toLocalFile()))
            return event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile()) paths << url.toLocalFile();
    openFiles(paths);
    event->acceptProposedAction();
}

void MainWindow::openFiles(const QStringList& paths) {
    QString mesh;
    QStringList animations;
    QStringList unknown;
    for (const QString& path : paths) {
        if (internal::isImportFile(path)) {
            // Motion capture drives the current character; any other scene is a character.
            if (internal::isMotionFile(path) && m_session->document()->hasCharacter())
                animations << path;
            else if (mesh.isEmpty())
                mesh = path;
            else
                animations << path;
        } else if (isCharacterFile(path) && mesh.isEmpty()) {
            // A dropped .skeleton opens the mesh of the same name beside it.
            const QFileInfo info(path);
            mesh = info.suffix().toLower() == QLatin1String("skeleton")
                       ? info.dir().filePath(info.completeBaseName() + QStringLiteral(".basemesh"))
                       : path;
        } else if (QFileInfo(path).suffix().toLower() == QLatin1String("animation")) {
            animations << path;
        } else if (!isCharacterFile(path)) {
            unknown << path;
        }
    }
    if (!unknown.isEmpty())
        return showLoadError(
            unknown.front(),
            tr("%1: not a file Skinspect reads (expected .basemesh, .skeleton, .animation%2).")
                .arg(QFileInfo(unknown.front()).fileName(),
                     internal::importExtensions().isEmpty()
                         ? QString()
                         : tr(" or a format the importer reads: %1")
                               .arg(internal::importExtensions().join(QStringLiteral(", ")))));
    if (!mesh.isEmpty()) {
        rememberDirectory(mesh);
        m_pendingRecent = {mesh};
        m_session->document()->openCharacter(mesh, animations);
    } else if (!animations.isEmpty()) {
        rememberDirectory(animations.front());
        m_pendingRecent = animations;
        m_session->document()->openAnimations(animations);
    }
}

void MainWindow::showLoadError(const QString& file, const QString& message) {
    if (m_errorDialog) m_errorDialog->close();
    QStringList lines = message.split('\n', Qt::SkipEmptyParts);
    const bool truncated = lines.size() > kErrorLinesShown;
    const QString shown = QStringList(lines.mid(0, kErrorLinesShown)).join('\n');
    auto* box = new QMessageBox(
        QMessageBox::Warning, tr("Could not open %1").arg(QFileInfo(file).fileName()),
        tr("Could not open %1.").arg(QFileInfo(file).fileName()), QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("loadErrorDialog"));
    QString info = shown;
    if (truncated)
        info += '\n' + tr("… and %1 more (see details).").arg(lines.size() - kErrorLinesShown);
    if (m_session->document()->hasCharacter())
        info += QStringLiteral("\n\n") + tr("The current character and its clips are unchanged.");
    box->setInformativeText(info);
    if (truncated) box->setDetailedText(message);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    m_errorDialog = box;
    box->open();
    statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(file).fileName()),
                             kStatusMessageMs);
}

}  // namespace ui

namespace ui {

void MainWindow::updateProgress() {
    const double fraction = m_session->document()->loadProgress();
    if (fraction < 0.0) {
        m_progress->setRange(0, 0);  // busy indicator
    } else {
        m_progress->setRange(0, 1000);
        m_progress->setValue(static_cast<int>(fraction * 1000.0));
    }
}

void MainWindow::offerImportReport() {
    const QString report = m_session->document()->lastImportReport();
    const bool available = !report.isEmpty();
    m_importReportAction->setEnabled(available);
    m_reportButton->setVisible(available);
    if (m_reportDialog) {
        if (available)
            m_reportText->setPlainText(report);  // an open report follows the new import
        else
            m_reportDialog->close();
    }
}

void MainWindow::showImportReport() {
    const QString report = m_session->document()->lastImportReport();
    if (report.isEmpty()) return;
    if (!m_reportDialog) {
        auto* dialog = new QDialog(this);
        dialog->setObjectName(QStringLiteral("importReportDialog"));
        dialog->setWindowTitle(tr("Import Report"));
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->setModal(false);
        dialog->setSizeGripEnabled(true);
        auto* layout = new QVBoxLayout(dialog);
        m_reportText = new QPlainTextEdit(dialog);
        m_reportText->setObjectName(QStringLiteral("importReportText"));
        m_reportText->setReadOnly(true);
        // Long substitution messages wrap at the window's width, never cut off sideways.
        m_reportText->setLineWrapMode(QPlainTextEdit::WidgetWidth);
        m_reportText->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
        m_reportText->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        layout->addWidget(m_reportText);
        auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
        connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
        layout->addWidget(buttons);
        dialog->resize(640, 480);
        m_reportDialog = dialog;
    }
    m_reportText->setPlainText(report);
    m_reportDialog->show();
    m_reportDialog->raise();
}

}  // namespace ui
