#pragma once
// Offscreen rendering: an OpenGL core context on a QOffscreenSurface (4.3 where the machine
// has it, else 3.3: render/context_format.h), and a one-call
// character -> QImage render for the CLI, tests and documentation images. Needs a
// QGuiApplication (its platform plugin makes the context: xcb under Xvfb, etc.).

#include <QImage>
#include <QString>
#include <memory>

#include "core/character.h"
#include "core/pose.h"
#include "render/render_options.h"

class QOpenGLContext;
class QOffscreenSurface;

namespace render {

class OffscreenContext {
public:
    OffscreenContext();
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    // Creates the surface and an OpenGL core context (render::preferredFormat(): 4.3 where
    // available, else 3.3) and makes it current. False
    // with *error = "cannot create an OpenGL 3.3 context: <why>" when there is no
    // QGuiApplication, the platform has no OpenGL, or the version is too old.
    bool create(QString* error);
    bool makeCurrent();
    void doneCurrent();
    QOpenGLContext* context() const { return m_context.get(); }
    // "OpenGL 4.5 core, Mesa/X.org llvmpipe (LLVM 15.0.6, 256 bits)" for logs and reports.
    QString description() const;

private:
    std::unique_ptr<QOffscreenSurface> m_surface;
    std::unique_ptr<QOpenGLContext> m_context;
};

// Frames the character as skinned for `pose` (CPU seed formula, so every backend gets the
// same view) from yawDeg / pitchDeg.
OrbitCamera frameCharacter(const core::Character& character, const core::Pose& pose, float yawDeg,
                           float pitchDeg, float aspect);

// Saves `image` as PNG to `path` through a temporary file renamed over it (QSaveFile), so
// a failure leaves an existing file as it was. False with *error naming the path and the
// reason.
bool savePng(const QImage& image, const QString& path, QString* error);

// Renders `character` in `pose` into `out` (options.size, RGB32). Uses the current
// context when one is current, else creates an OffscreenContext for the call. False with
// *error (context, shader, backend or pose problems) and `out` untouched.
bool renderToImage(const core::Character& character, const core::Pose& pose,
                   const RenderOptions& options, QImage& out, QString* error);

}  // namespace render
