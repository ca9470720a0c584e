#pragma once
// Runs core::runBenchmark() for the Benchmark dock on a worker thread, so the window stays
// responsive, and posts what it measures back to the GUI thread as it goes (queued calls
// on this object, which lives there): the machine, each finished case (complete: its ratio
// to the baseline is known when it is reported), and the end.
//
// GPU backends need a current OpenGL context on the thread that runs them. When the job
// has any, start() makes a WorkerGlContext (worker_gl_context.h) and hands it to the
// worker, which makes it current for the whole job and gives it back before it ends. This
// needs a driver with threaded OpenGL (Mesa has it).
//
// Cancel sets an atomic flag that the runner polls between frames: the cases finished so
// far are kept. The destructor cancels and joins, so closing the window mid-run is safe.

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <vector>

#include "core/animation.h"
#include "core/benchmark_runner.h"
#include "core/character.h"
#include "core/skinning_backend.h"

class QThread;

namespace ui::internal {

class WorkerGlContext;

// Everything a run needs, copied or shared so the GUI may change its own state meanwhile.
struct BenchmarkJob {
    std::vector<core::BenchConfig> configs;  // run one after the other (one per thread count)
    std::shared_ptr<const core::Character> character;
    std::shared_ptr<const core::Animation> clip;  // the pose cycle's clip; null: bind pose
    core::BackendRegistry registry;               // a copy: factories are called on the worker
    bool needsGl = false;                         // some backend runs on the GPU
};

class BenchmarkWorker : public QObject {
    Q_OBJECT
public:
    explicit BenchmarkWorker(QObject* parent = nullptr);
    ~BenchmarkWorker() override;  // cancels a running job and waits for its thread

    // Starts `job` on a new thread. False with *error when a job is running, the job is
    // empty, or it needs OpenGL and no context can be made for another thread.
    bool start(BenchmarkJob job, QString* error);
    // Asks the running job to stop after the current frame; finished(true, …) follows.
    void cancel();
    bool isRunning() const { return m_thread != nullptr; }
    // True when OpenGL contexts can be made current on the worker thread here.
    static bool threadedOpenGl();

signals:
    void machineMeasured(const core::BenchMachine& machine);
    // `done` cases of `total` over the whole job (all configurations) have finished.
    void caseFinished(int done, int total, const core::BenchResult& result);
    // The job has ended and its thread is joined. `error` is set when it could not run.
    void finished(bool cancelled, const QString& error);

private:
    void runJob(const BenchmarkJob& job, int generation);
    template <typename F>
    void post(int generation, F&& function);
    void onThreadDone(int generation, bool cancelled, const QString& error);

    std::unique_ptr<QThread> m_thread;
    std::unique_ptr<WorkerGlContext> m_gl;  // owned here, current on the worker
    QThread* m_guiThread = nullptr;
    std::atomic<bool> m_cancel{false};
    int m_generation = 0;  // numbers jobs: posts of an older one are dropped
};

}  // namespace ui::internal
