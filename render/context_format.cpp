#include "render/context_format.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <optional>

namespace render {
namespace {

bool probeCompute() {
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) return false;
    const QSurfaceFormat request =
        withCoreVersion(QSurfaceFormat(), kComputeGlMajor, kComputeGlMinor);
    QOffscreenSurface surface;
    surface.setFormat(request);
    surface.create();
    QOpenGLContext context;
    context.setFormat(request);
    if (!surface.isValid() || !context.create()) return false;
    const QSurfaceFormat got = context.format();
    return !context.isOpenGLES() && got.version() >= qMakePair(kComputeGlMajor, kComputeGlMinor) &&
           got.profile() == QSurfaceFormat::CoreProfile;
}

}  // namespace

QSurfaceFormat withCoreVersion(QSurfaceFormat base, int major, int minor) {
    base.setRenderableType(QSurfaceFormat::OpenGL);
    base.setVersion(major, minor);
    base.setProfile(QSurfaceFormat::CoreProfile);
    return base;
}

bool computeContextAvailable() {
    // Probed once: creating contexts is not free, and the answer does not change.
    static std::optional<bool> available;
    if (!available) {
        if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) return false;
        available = probeCompute();
    }
    return *available;
}

QSurfaceFormat preferredFormat(const QSurfaceFormat& base) {
    const bool canProbe = qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr;
    if (!canProbe || computeContextAvailable())
        return withCoreVersion(base, kComputeGlMajor, kComputeGlMinor);
    return withCoreVersion(base, kMinimumGlMajor, kMinimumGlMinor);
}

}  // namespace render
