#pragma once
// The inspector's main window: the viewport in the centre, one dock per panel (skeleton,
// joint inspector, weights, vertex, compare, timeline, backend, benchmark, curves), the
// File / View / Playback / Help menus,
// drag and drop of files, and the window geometry and dock layout kept in QSettings.
//
// The window owns the Session (and through it the Document); docks and viewport only talk
// to them. Errors while loading
// are shown in a window-modal, non-blocking QMessageBox named "loadErrorDialog"; the report
// of an imported file, on request, in a non-modal dialog named "importReportDialog". While
// loading, the status bar shows a progress bar and a Cancel button ("cancelLoadButton").

#include <QMainWindow>
#include <QPointer>
#include <QStringList>

#include "ui/preferences.h"

class QAction;
class QActionGroup;
class QDialog;
class QLabel;
class QPlainTextEdit;
class QTimer;
class QToolButton;
class QMenu;
#include <QMessageBox>
class QProgressBar;

namespace ui {

class BackendDock;
class BenchmarkDock;
class CompareDock;
class CurvesDock;
class JointInspectorDock;
class RecentFiles;
class Session;
class SkeletonDock;
class TimelineDock;
class VertexDock;
class ViewportWidget;
class WeightsDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Session* session() const { return m_session; }
    ViewportWidget* viewport() const { return m_viewport; }
    SkeletonDock* skeletonDock() const { return m_skeletonDock; }
    JointInspectorDock* jointInspectorDock() const { return m_inspectorDock; }
    WeightsDock* weightsDock() const { return m_weightsDock; }
    TimelineDock* timelineDock() const { return m_timelineDock; }
    BackendDock* backendDock() const { return m_backendDock; }
    BenchmarkDock* benchmarkDock() const { return m_benchmarkDock; }
    VertexDock* vertexDock() const { return m_vertexDock; }
    CurvesDock* curvesDock() const { return m_curvesDock; }
    CompareDock* compareDock() const { return m_compareDock; }
    // The dialog of the last load error while it is open, else nullptr.
    QMessageBox* errorDialog() const { return m_errorDialog; }
    // The import report dialog while it is open, else nullptr. After an import with a
    // report, File ▸ Import Report (importReportAction()) and the status bar's
    // "showImportReportButton" open it; it is never opened by the import itself.
    QDialog* importReportDialog() const { return m_reportDialog; }
    QAction* importReportAction() const { return m_importReportAction; }

    // Where the file dialogs start when no file was opened yet (the shipped data).
    void setDataDirectory(const QString& directory) { m_dataDirectory = directory; }
    // Opens files by extension: a .basemesh (or a .skeleton's mesh) or a file the import
    // library reads, with the animations; or animations (.animation, and BVH / .md5anim
    // while a character is loaded) for the current character. Asynchronous, like the menus.
    void openFiles(const QStringList& paths);
    // File ▸ Open Character on `path`: a motion capture file (BVH, .md5anim) while a
    // character is open asks (a window-modal QMessageBox "motionFileDialog") whether to open
    // it as its own stick-figure character or add its motion to the current one.
    void openCharacterFile(const QString& path);
    // The whole window as shown, viewport included (QWidget::grab() alone leaves out what
    // QPainter draws over the GL image).
    QImage grabWindow();
    // Every write below replaces its target whole (core/io/atomic_file.h, QSaveFile) and
    // refuses a target that is one of the open files (the character and the .skeleton beside
    // it, a clip, the texture), with *error saying so.
    // Writes the viewport image (PNG by the extension). False with *error on failure.
    bool saveScreenshot(const QString& path, QString* error = nullptr);
    // Writes the deformed mesh at the current time as OBJ. False with *error on failure.
    bool exportDeformedMesh(const QString& path, QString* error = nullptr);
    // Writes the character and all its clips as glTF 2.0 (.gltf with .bin, or .glb), through
    // the import library's exporter (builds without it return false). False with *error;
    // on success *error holds the export's warnings (more than 4 influences), if any.
    bool exportCharacterGltf(const QString& path, QString* error = nullptr);
    // Writes the pose shown now (pose mode's hand rotations included) as a one-key clip: a
    // seed .animation, or with .gltf / .glb the character with that clip alone (builds with
    // the import library). False with *error (no character, another extension, an open
    // file's name, the writer's message).
    bool exportPose(const QString& path, QString* error = nullptr);
    // True, with *error set, when `path` is one of the open files (see above).
    bool refusesToOverwriteAnInput(const QString& path, QString* error) const;
    // Puts the docks back where a fresh install has them.
    void resetLayout();

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createDocks();
    void placeDocks();
    void scheduleDefaultSizes();
    void placeBenchmarkWindow();
    void createMenus();
    void createFileMenu();
    void createViewMenu();
    void createPlaybackMenu();
    void createHelpMenu();
    void createStatusBar();
    void connectSession();
    void restoreSettings();
    void saveSettings() const;
    void updateTitle();
    void updateActions();

    void openCharacterDialog();
    void openAnimationDialog();
    void exportDialog();
    void exportGltfDialog();
    void exportPoseDialog();
    void screenshotDialog();
    void showLoadError(const QString& file, const QString& message);
    void offerImportReport();
    void showImportReport();
    void updateProgress();
    void showAbout();
    void showControls();
    QString dialogDirectory() const;
    void rememberDirectory(const QString& file);
    // Where a save dialog of `kind` starts: its folder and a name from the character, clip
    // and time.
    QString suggestedName(prefs::SaveKind kind, const QString& suffix) const;

    Session* m_session;
    ViewportWidget* m_viewport;
    SkeletonDock* m_skeletonDock = nullptr;
    JointInspectorDock* m_inspectorDock = nullptr;
    WeightsDock* m_weightsDock = nullptr;
    TimelineDock* m_timelineDock = nullptr;
    BackendDock* m_backendDock = nullptr;
    BenchmarkDock* m_benchmarkDock = nullptr;
    VertexDock* m_vertexDock = nullptr;
    CurvesDock* m_curvesDock = nullptr;
    CompareDock* m_compareDock = nullptr;
    RecentFiles* m_recent = nullptr;

    QAction* m_reloadAction = nullptr;
    QAction* m_importReportAction = nullptr;
    QAction* m_openAnimationAction = nullptr;
    QAction* m_exportAction = nullptr;
    QAction* m_exportGltfAction = nullptr;  // only in builds with the import library
    QAction* m_exportPoseAction = nullptr;
    QAction* m_screenshotAction = nullptr;
    QAction* m_skeletonAction = nullptr;
    QAction* m_frameAction = nullptr;
    QAction* m_frameSelectedAction = nullptr;
    QActionGroup* m_modeGroup = nullptr;
    QLabel* m_summary = nullptr;
    QProgressBar* m_progress = nullptr;
    QToolButton* m_cancelButton = nullptr;
    QToolButton* m_reportButton = nullptr;
    QTimer* m_progressTimer = nullptr;
    QPointer<QDialog> m_reportDialog;
    QPlainTextEdit* m_reportText = nullptr;
    QPointer<QMessageBox> m_errorDialog;
    QString m_dataDirectory;
    QStringList m_pendingRecent;
    bool m_benchmarkPlaced = false;  // the benchmark window has its place in this layout  // added
                                     // to Open Recent when the load succeeds
};

}  // namespace ui
