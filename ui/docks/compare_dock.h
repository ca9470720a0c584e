#pragma once
// Compare two backends (any two of the registry: methods, devices) on the Session's
// character: the live difference at the current time and a scan of the whole clip.
//
// Top: A and B with the interpolation space each samples in, the threshold, the heatmap's
// range (auto: 0 .. the largest distance; or a fixed maximum), "Show on mesh" (the display
// mode Difference, and back to the previous mode; it follows the mode chosen elsewhere)
// and "Ghost B" (B's deformation as a wireframe over the mesh). All of it is the Session's
// Comparison; this dock only shows and edits it.
//
// Then the figures at the current time: the largest distance (mm and % of the model's
// size), the RMS, the worst vertex (a button that selects it), the vertices beyond the
// threshold, and a backend's refusal when there is one.
//
// "Scan clip" runs core::scanClip() over core::scanTimes() on a worker thread (progress
// bar, Cancel) and plots the largest and RMS distance over time; a click in the plot goes
// to that time, and a line follows the current time. Under it, the collapse findings of A
// and of B (core::formatFinding()); a click on one goes to its time and selects its joint.
// A scan is dropped when the character or clip changes, and marked out of date when A, B
// or a space changes.

#include <QDockWidget>
#include <QPointer>

#include "core/analysis/clip_scan.h"
#include "ui/session.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QListWidgetItem;
class QProgressBar;
class QPushButton;

namespace ui {

class ColorLegend;

namespace internal {
class CompareChart;
class CompareScanWorker;
}  // namespace internal

class CompareDock : public QDockWidget {
    Q_OBJECT
public:
    // Item data of the findings lists.
    static constexpr int kTimeRole = Qt::UserRole;
    static constexpr int kJointRole = Qt::UserRole + 1;
    // Item data of the backend combos: the backend's name.
    static constexpr int kNameRole = Qt::UserRole;

    explicit CompareDock(QWidget* parent = nullptr);
    ~CompareDock() override;  // cancels a scan and waits for it

    void setSession(Session* session);

    // What Scan clip does: false when it cannot start (no character or clip, a scan under
    // way, no OpenGL context for a GPU side: the status line says why).
    bool scan();
    void cancelScan();
    bool isScanning() const;
    // The last finished scan (empty points before one, or after the clip changed).
    const core::ScanResult& scanResult() const { return m_scan; }

    // For tests: the widgets as a user sees them.
    QComboBox* backendComboA() const { return m_backendA; }
    QComboBox* backendComboB() const { return m_backendB; }
    QComboBox* spaceComboA() const { return m_spaceA; }
    QComboBox* spaceComboB() const { return m_spaceB; }
    QDoubleSpinBox* thresholdSpin() const { return m_threshold; }
    QCheckBox* autoRangeCheck() const { return m_autoRange; }
    QDoubleSpinBox* rangeMaxSpin() const { return m_rangeMax; }
    QCheckBox* showOnMeshCheck() const { return m_showOnMesh; }
    QCheckBox* ghostCheck() const { return m_ghost; }
    QLabel* maxLabel() const { return m_maxLabel; }
    QLabel* rmsLabel() const { return m_rmsLabel; }
    QPushButton* worstVertexButton() const { return m_worstVertex; }
    QLabel* aboveLabel() const { return m_aboveLabel; }
    QLabel* errorLabel() const { return m_errorLabel; }
    ColorLegend* legend() const { return m_legend; }
    QPushButton* scanButton() const { return m_scanButton; }
    QPushButton* cancelButton() const { return m_cancelButton; }
    QProgressBar* progressBar() const { return m_progress; }
    QLabel* scanStatus() const { return m_scanStatus; }
    internal::CompareChart* chart() const { return m_chart; }
    QListWidget* findingsA() const { return m_findingsA; }
    QListWidget* findingsB() const { return m_findingsB; }

signals:
    void scanStarted();
    // The scan ended (all times, cancelled, or it failed with `error`).
    void scanFinished(bool cancelled, const QString& error);

private:
    QWidget* createSettings();
    QWidget* createFigures();
    QWidget* createScan();
    void connectWidgets();
    void connectComparison();
    void fillBackends();
    void onCharacterChanged();
    void onClipChanged();
    void onModeChanged();
    void onSettingsChanged();
    void updateFigures();
    void updateLegend();
    void updateEnabled();
    void onScanProgress(int done, int total);
    void onScanFinished(const core::ScanResult& result, const QString& error);
    void showFindings();
    void clearScan();
    void updateScanCaption();
    void showStatus(const QString& text);
    void seek(double seconds);
    void onFindingClicked(QListWidgetItem* item);

    QPointer<Session> m_session;
    internal::CompareScanWorker* m_worker;
    core::ScanResult m_scan;
    struct Scanned {  // what the shown scan was run with
        QString a, b;
        core::InterpolationSpace spaceA, spaceB;
        QString clip;
    } m_scanned;
    bool m_hasScan = false;
    Session::DisplayMode m_modeBeforeDifference = Session::DisplayMode::Shaded;

    QLabel* m_hint = nullptr;
    QWidget* m_settings = nullptr;
    QComboBox* m_backendA = nullptr;
    QComboBox* m_backendB = nullptr;
    QComboBox* m_spaceA = nullptr;
    QComboBox* m_spaceB = nullptr;
    QDoubleSpinBox* m_threshold = nullptr;
    QCheckBox* m_autoRange = nullptr;
    QDoubleSpinBox* m_rangeMax = nullptr;
    QCheckBox* m_showOnMesh = nullptr;
    QCheckBox* m_ghost = nullptr;
    QGroupBox* m_figures = nullptr;
    QLabel* m_maxLabel = nullptr;
    QLabel* m_rmsLabel = nullptr;
    QPushButton* m_worstVertex = nullptr;
    QLabel* m_aboveLabel = nullptr;
    QLabel* m_errorLabel = nullptr;
    QLabel* m_blendNote = nullptr;
    ColorLegend* m_legend = nullptr;
    QGroupBox* m_scanGroup = nullptr;
    QPushButton* m_scanButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_scanStatus = nullptr;
    internal::CompareChart* m_chart = nullptr;
    QLabel* m_findingsTitleA = nullptr;
    QLabel* m_findingsTitleB = nullptr;
    QListWidget* m_findingsA = nullptr;
    QListWidget* m_findingsB = nullptr;
};

}  // namespace ui
