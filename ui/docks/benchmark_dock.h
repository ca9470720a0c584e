#pragma once
// Benchmarks of the skinning backends on the Session's character: choose backends (every
// registered one; GPU ones while the viewport has an OpenGL context), mesh sizes (the
// character as loaded and copies of it up to 4M vertices), thread counts, frames, runs and
// positions only, then Run. The cases run on a worker thread (the window stays usable;
// Cancel stops after the current frame) through core::runBenchmark(), the same runner and
// defaults as `skinspect-cli bench`, so both report the same figures for a backend.
// Results fill a table and a chart (M vertices/s by size) as cases finish; Export CSV
// writes core::benchResultsToCsv(), the CLI's --csv format. The machine line above the
// table gives the CPU, its hardware threads and the measured copy bandwidth.
//
// The pose cycle comes from the current clip (the bind pose without one). A new run clears
// the results; loading another character cancels a run; closing the window cancels and
// joins it.

#include <QDockWidget>
#include <QPointer>
#include <vector>

#include "core/benchmark_runner.h"

class QCheckBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;

namespace ui {

class Session;

namespace internal {
class BenchmarkChart;
class BenchmarkTableModel;
class BenchmarkWorker;
}  // namespace internal

class BenchmarkDock : public QDockWidget {
    Q_OBJECT
public:
    // The sizes offered besides the character as loaded.
    static constexpr std::size_t kSizes[] = {10'000, 100'000, 1'000'000, 4'000'000};
    // Item data of the lists: the backend's name / the vertex count (0 = as loaded), and
    // the backend's core::SkinningDevice.
    static constexpr int kValueRole = Qt::UserRole;
    static constexpr int kDeviceRole = Qt::UserRole + 1;

    explicit BenchmarkDock(QWidget* parent = nullptr);
    ~BenchmarkDock() override;  // cancels a run and waits for it

    void setSession(Session* session);
    // Re-reads the registry (call after registering backends).
    void refreshBackends();

    // Starts a run with the checked options (what the Run button does); false when it
    // cannot start (no character, nothing checked, a run under way, no OpenGL context).
    bool run();
    void cancel();
    bool isRunning() const;
    // Writes the results as CSV (what Export CSV… does after its dialog). False with
    // *error when there are none or the file cannot be written.
    bool exportCsv(const QString& path, QString* error = nullptr) const;

    const std::vector<core::BenchResult>& results() const;
    const core::BenchMachine& machine() const { return m_machine; }

    // For tests: the widgets as a user sees them.
    QListWidget* backendList() const { return m_backends; }
    QListWidget* sizeList() const { return m_sizes; }
    QList<QCheckBox*> threadChecks() const { return m_threads; }  // 1, 2, all
    QSpinBox* framesSpin() const { return m_frames; }
    QSpinBox* runsSpin() const { return m_runs; }
    QCheckBox* positionsOnlyCheck() const { return m_positionsOnly; }
    QPushButton* runButton() const { return m_run; }
    QPushButton* cancelButton() const { return m_cancel; }
    QPushButton* exportButton() const { return m_export; }
    QProgressBar* progressBar() const { return m_progress; }
    QTableView* table() const { return m_table; }
    internal::BenchmarkChart* chart() const { return m_chart; }
    QLabel* machineLabel() const { return m_machineLabel; }
    QLabel* statusLabel() const { return m_status; }

signals:
    void runStarted();
    // The run ended (all cases done, cancelled, or failed to run with `error`).
    void runFinished(bool cancelled, const QString& error);

private:
    QWidget* createBackendGroup();
    QWidget* createSizeGroup();
    QWidget* createRunGroup();
    QWidget* createResults();
    void onCharacterChanged();
    void updateGpuAvailability();
    void updateEnabled();
    void showCasesToRun(bool hasCharacter);
    std::vector<core::BenchConfig> makeConfigs() const;
    void onCaseFinished(int done, int total, const core::BenchResult& result);
    void onFinished(bool cancelled, const QString& error);
    void showMachine();
    void exportDialog();

    QPointer<Session> m_session;
    internal::BenchmarkWorker* m_worker;
    internal::BenchmarkTableModel* m_model;
    core::BenchMachine m_machine;
    bool m_machineMeasured = false;
    bool m_gpuAvailable = false;
    qint64 m_startedMs = 0;

    QLabel* m_hint = nullptr;
    QListWidget* m_backends = nullptr;
    QListWidget* m_sizes = nullptr;
    QList<QCheckBox*> m_threads;
    QSpinBox* m_frames = nullptr;
    QSpinBox* m_runs = nullptr;
    QCheckBox* m_positionsOnly = nullptr;
    QCheckBox* m_unitNormals = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_export = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_machineLabel = nullptr;
    QTableView* m_table = nullptr;
    internal::BenchmarkChart* m_chart = nullptr;
    QWidget* m_controls = nullptr;
};

}  // namespace ui
