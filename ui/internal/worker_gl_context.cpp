#include "ui/internal/worker_gl_context.h"

#include <QCoreApplication>
#include <QOpenGLContext>
#include <QThread>

#include "render/offscreen.h"

namespace ui::internal {

WorkerGlContext::WorkerGlContext() = default;
WorkerGlContext::~WorkerGlContext() = default;

bool WorkerGlContext::threadedOpenGl() {
    return QOpenGLContext::supportsThreadedOpenGL();
}

bool WorkerGlContext::create(QString* error) {
    if (!threadedOpenGl()) {
        if (error)
            *error = QCoreApplication::translate(
                "WorkerGlContext",
                "This OpenGL driver cannot run GPU backends off the GUI thread.");
        return false;
    }
    auto context = std::make_unique<render::OffscreenContext>();
    if (!context->create(error)) return false;
    context->doneCurrent();
    m_context = std::move(context);
    return true;
}

void WorkerGlContext::handTo(QThread* worker) {
    // A context can only be made current on the thread it belongs to.
    m_context->context()->moveToThread(worker);
}

bool WorkerGlContext::makeCurrent() {
    return m_context->makeCurrent();
}

void WorkerGlContext::giveBack(QThread* gui) {
    m_context->doneCurrent();
    m_context->context()->moveToThread(gui);  // destroyed there, after the join
}

}  // namespace ui::internal
