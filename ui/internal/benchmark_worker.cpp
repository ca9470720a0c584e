#include "ui/internal/benchmark_worker.h"

#include <QCoreApplication>
#include <QThread>
#include <algorithm>
#include <utility>

#include "ui/internal/worker_gl_context.h"

namespace ui::internal {

namespace {

// The cases runBenchmark() will run for `config`, as its header states: every size times
// every backend, the baseline added first when it is not listed. Each configuration's own
// progress then gives its exact total; this only sizes the bar for those not started.
int expectedCases(const core::BenchConfig& config, const core::BackendRegistry& registry) {
    const bool listed = std::find(config.backends.begin(), config.backends.end(),
                                  core::kBaselineBackend) != config.backends.end();
    const bool added = config.includeBaseline && !listed && registry.find(core::kBaselineBackend);
    return static_cast<int>((config.backends.size() + (added ? 1 : 0)) *
                            config.vertexCounts.size());
}

}  // namespace

BenchmarkWorker::BenchmarkWorker(QObject* parent) : QObject(parent), m_guiThread(thread()) {}

BenchmarkWorker::~BenchmarkWorker() {
    cancel();
    if (m_thread) m_thread->wait();
    m_thread.reset();
    m_gl.reset();  // back on this thread: the worker moved it before ending
}

bool BenchmarkWorker::threadedOpenGl() {
    return WorkerGlContext::threadedOpenGl();
}

bool BenchmarkWorker::start(BenchmarkJob job, QString* error) {
    if (m_thread) {
        if (error) *error = tr("A benchmark is already running.");
        return false;
    }
    if (job.configs.empty() || !job.character) {
        if (error) *error = tr("Nothing to benchmark: choose a backend and a size.");
        return false;
    }
    if (job.needsGl) {
        auto gl = std::make_unique<WorkerGlContext>();
        if (!gl->create(error)) return false;
        m_gl = std::move(gl);
    }
    m_cancel = false;
    const int generation = ++m_generation;
    m_thread.reset(
        QThread::create([this, generation, job = std::move(job)] { runJob(job, generation); }));
    m_thread->setObjectName(QStringLiteral("benchmark"));
    if (m_gl) m_gl->handTo(m_thread.get());
    m_thread->start();
    return true;
}

void BenchmarkWorker::cancel() {
    m_cancel = true;
}

template <typename F>
void BenchmarkWorker::post(int generation, F&& function) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, function = std::forward<F>(function)]() mutable {
            if (generation == m_generation) function();
        },
        Qt::QueuedConnection);
}

// On the worker thread: everything it touches is in `job`, the atomic flag, or m_gl (set
// before the thread started, not changed until it is joined).
void BenchmarkWorker::runJob(const BenchmarkJob& job, int generation) {
    QString error;
    const bool glReady = !m_gl || m_gl->makeCurrent();
    if (!glReady) error = tr("Cannot make the OpenGL context current on the benchmark thread.");
    if (glReady) {
        const core::BenchMachine machine = core::describeMachine();
        post(generation, [this, machine] { emit machineMeasured(machine); });
        std::vector<int> cases;  // per configuration
        for (const core::BenchConfig& config : job.configs)
            cases.push_back(expectedCases(config, job.registry));
        int finishedBefore = 0;  // cases of the configurations already run
        for (std::size_t index = 0; index < job.configs.size() && !m_cancel; ++index) {
            core::BenchCallbacks callbacks;
            callbacks.progress = [&](int done, int total, const core::BenchResult& last) {
                cases[index] = total;
                const int overallDone = finishedBefore + done;
                int overallTotal = 0;
                for (int n : cases) overallTotal += n;
                post(generation, [this, overallDone, overallTotal, last] {
                    emit caseFinished(overallDone, overallTotal, last);
                });
            };
            callbacks.cancelled = [this] { return m_cancel.load(std::memory_order_relaxed); };
            // The results come one by one through `progress`; the returned list is the same.
            core::runBenchmark(job.configs[index], *job.character, job.clip.get(), job.registry,
                               machine, callbacks);
            finishedBefore += cases[index];
        }
    }
    if (m_gl) m_gl->giveBack(m_guiThread);
    const bool cancelled = m_cancel;
    post(generation,
         [this, generation, cancelled, error] { onThreadDone(generation, cancelled, error); });
}

void BenchmarkWorker::onThreadDone(int generation, bool cancelled, const QString& error) {
    if (generation != m_generation || !m_thread) return;
    m_thread->wait();  // it has posted its last event: the wait is short
    m_thread.reset();
    m_gl.reset();
    emit finished(cancelled, error);
}

}  // namespace ui::internal
