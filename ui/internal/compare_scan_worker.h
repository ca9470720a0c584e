#pragma once
// Runs core::scanClip() for the Compare dock on a worker thread and posts its progress and
// result back to the GUI thread (queued calls on this object, which lives there).
//
// The worker creates its own two backends from the registry and prepares them there (the
// Session's deformation probe is the GUI thread's and is never shared). GPU backends need a
// current OpenGL context on that thread: start() makes a WorkerGlContext
// (worker_gl_context.h) and hands it to the worker, which makes it current for the whole
// scan, destroys the backends with it current, and gives it back before it ends.
//
// Cancel sets an atomic flag that the scan polls before each time: the times done so far
// are kept (ScanResult::cancelled). The destructor cancels and joins.

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/clip_scan.h"
#include "core/animation.h"
#include "core/character.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"

class QThread;

namespace ui::internal {

class WorkerGlContext;

// Everything a scan needs, copied or shared so the GUI may change its state meanwhile.
struct CompareScanJob {
    std::shared_ptr<const core::Character> character;
    std::shared_ptr<const core::Animation> clip;
    core::BackendRegistry registry;  // a copy: the factories are called on the worker
    std::string backendA;
    std::string backendB;
    core::SampleOptions optionsA;
    core::SampleOptions optionsB;
    std::vector<double> times;  // seconds (core::scanTimes())
    double threshold = 0.001;   // metres
};

class CompareScanWorker : public QObject {
    Q_OBJECT
public:
    explicit CompareScanWorker(QObject* parent = nullptr);
    ~CompareScanWorker() override;  // cancels a running scan and waits for its thread

    // Starts `job` on a new thread. False with *error when a scan is running, the job lacks
    // a character, clip or times, or a side is a GPU backend and no OpenGL context can be
    // made for another thread.
    bool start(CompareScanJob job, QString* error);
    // Asks the running scan to stop before its next time; finished() follows.
    void cancel();
    bool isRunning() const { return m_thread != nullptr; }

signals:
    // `done` of `total` times scanned.
    void progress(int done, int total);
    // The scan has ended and its thread is joined. `error` is set when a backend could not
    // be created or prepared, or scanClip() reported one (result.ok false).
    void finished(const core::ScanResult& result, const QString& error);

private:
    void runJob(const CompareScanJob& job, int generation);
    core::ScanResult scan(const CompareScanJob& job, int generation, QString& error);
    template <typename F>
    void post(int generation, F&& function);
    void onThreadDone(int generation, const core::ScanResult& result, const QString& error);

    std::unique_ptr<QThread> m_thread;
    std::unique_ptr<WorkerGlContext> m_gl;  // owned here, current on the worker
    QThread* m_guiThread = nullptr;
    std::atomic<bool> m_cancel{false};
    int m_generation = 0;  // numbers scans: posts of an older one are dropped
};

}  // namespace ui::internal
