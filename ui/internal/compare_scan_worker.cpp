#include "ui/internal/compare_scan_worker.h"

#include <QThread>
#include <utility>

#include "core/report.h"
#include "ui/internal/worker_gl_context.h"

namespace ui::internal {

namespace {

bool isGpu(const core::BackendRegistry& registry, const std::string& name) {
    const core::BackendInfo* info = registry.find(name);
    return info && info->device == core::SkinningDevice::Gpu;
}

// A new backend of `name` prepared for `character`, or null with *error.
std::unique_ptr<core::SkinningBackend> preparedBackend(const core::BackendRegistry& registry,
                                                       const std::string& name,
                                                       const core::Character& character,
                                                       QString& error) {
    std::unique_ptr<core::SkinningBackend> backend = registry.create(name);
    if (!backend) {
        error = QObject::tr("unknown backend \"%1\"").arg(QString::fromStdString(name));
        return nullptr;
    }
    core::Report report;
    if (!backend->prepare(character, report)) {
        error = QStringLiteral("%1: %2").arg(QString::fromStdString(name),
                                             QString::fromStdString(report.text()));
        return nullptr;
    }
    return backend;
}

}  // namespace

CompareScanWorker::CompareScanWorker(QObject* parent) : QObject(parent), m_guiThread(thread()) {}

CompareScanWorker::~CompareScanWorker() {
    cancel();
    if (m_thread) m_thread->wait();
    m_thread.reset();
    m_gl.reset();  // back on this thread: the worker moved it before ending
}

bool CompareScanWorker::start(CompareScanJob job, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (m_thread) return fail(tr("A scan is already running."));
    if (!job.character || !job.clip || job.times.empty())
        return fail(tr("Nothing to scan: open a character and a clip."));
    if (isGpu(job.registry, job.backendA) || isGpu(job.registry, job.backendB)) {
        auto gl = std::make_unique<WorkerGlContext>();
        if (!gl->create(error)) return false;
        m_gl = std::move(gl);
    }
    m_cancel = false;
    const int generation = ++m_generation;
    m_thread.reset(
        QThread::create([this, generation, job = std::move(job)] { runJob(job, generation); }));
    m_thread->setObjectName(QStringLiteral("compareScan"));
    if (m_gl) m_gl->handTo(m_thread.get());
    m_thread->start();
    return true;
}

void CompareScanWorker::cancel() {
    m_cancel = true;
}

template <typename F>
void CompareScanWorker::post(int generation, F&& function) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, function = std::forward<F>(function)]() mutable {
            if (generation == m_generation) function();
        },
        Qt::QueuedConnection);
}

// On the worker thread, with the context (if any) current: the backends live and die here.
core::ScanResult CompareScanWorker::scan(const CompareScanJob& job, int generation,
                                         QString& error) {
    core::ScanResult result;
    result.ok = false;
    auto a = preparedBackend(job.registry, job.backendA, *job.character, error);
    auto b = a ? preparedBackend(job.registry, job.backendB, *job.character, error) : nullptr;
    if (!a || !b) return result;
    core::ScanRequest request;
    request.character = job.character.get();
    request.clip = job.clip.get();
    request.a = {a.get(), job.optionsA};
    request.b = {b.get(), job.optionsB};
    request.times = job.times;
    request.threshold = job.threshold;
    core::ScanCallbacks callbacks;
    callbacks.progress = [this, generation](int done, int total) {
        post(generation, [this, done, total] { emit progress(done, total); });
    };
    callbacks.cancelled = [this] { return m_cancel.load(std::memory_order_relaxed); };
    core::Report report;
    result = core::scanClip(request, callbacks, report);
    if (!result.ok) error = QString::fromStdString(report.text());
    return result;
}

// On the worker thread: it touches only `job`, the atomic flag, and m_gl (set before the
// thread started, not changed until it is joined).
void CompareScanWorker::runJob(const CompareScanJob& job, int generation) {
    QString error;
    core::ScanResult result;
    result.ok = false;
    if (!m_gl || m_gl->makeCurrent())
        result = scan(job, generation, error);
    else
        error = tr("Cannot make the OpenGL context current on the scan thread.");
    if (m_gl) m_gl->giveBack(m_guiThread);
    post(generation, [this, generation, result = std::move(result), error] {
        onThreadDone(generation, result, error);
    });
}

void CompareScanWorker::onThreadDone(int generation, const core::ScanResult& result,
                                     const QString& error) {
    if (generation != m_generation || !m_thread) return;
    m_thread->wait();  // it has posted its last event: the wait is short
    m_thread.reset();
    m_gl.reset();
    emit finished(result, error);
}

}  // namespace ui::internal
