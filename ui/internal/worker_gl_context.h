#pragma once
// An offscreen OpenGL context for one worker thread, so GPU backends can run a long job
// (a benchmark, a clip scan) off the GUI thread.
//
// The hand-over Qt requires: create() on the GUI thread (a QOffscreenSurface must be made
// there) releases the new context; handTo() moves it to the worker before the worker
// starts; the worker makeCurrent()s it for the whole job and giveBack()s it (released,
// moved back to the GUI thread) before it ends; the GUI thread destroys it after the join.
// Needs a driver with threaded OpenGL (QOpenGLContext::supportsThreadedOpenGL(); Mesa has
// it).

#include <QString>
#include <memory>

class QThread;

namespace render {
class OffscreenContext;
}

namespace ui::internal {

class WorkerGlContext {
public:
    WorkerGlContext();
    ~WorkerGlContext();  // on the GUI thread, after the worker has given the context back
    WorkerGlContext(const WorkerGlContext&) = delete;
    WorkerGlContext& operator=(const WorkerGlContext&) = delete;

    // True when OpenGL contexts can be made current on a worker thread here.
    static bool threadedOpenGl();

    // GUI thread. False with *error when the driver cannot run OpenGL off the GUI thread
    // or no context can be made (render::OffscreenContext::create()'s message).
    bool create(QString* error);
    // GUI thread, before worker->start().
    void handTo(QThread* worker);
    // Worker thread. False when the context cannot be made current.
    bool makeCurrent();
    // Worker thread, at the end of the job: releases the context and moves it to `gui`.
    void giveBack(QThread* gui);

private:
    std::unique_ptr<render::OffscreenContext> m_context;
};

}  // namespace ui::internal
