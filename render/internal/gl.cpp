#include "render/internal/gl.h"

#include <QOpenGLContext>
#include <QOpenGLVersionFunctionsFactory>
#include <QtGlobal>

namespace render::internal {

QOpenGLFunctions_3_3_Core* gl() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (!context || context->isOpenGLES()) return nullptr;
    const QSurfaceFormat format = context->format();
    if (format.version() < qMakePair(3, 3)) return nullptr;
    // Qt keeps one instance per context, so this lookup is cheap after the first call.
    auto* functions = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(context);
    return functions;
}

bool hasCurrentContext() {
    return gl() != nullptr;
}

QOpenGLFunctions_4_3_Core* gl43() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (!context || context->isOpenGLES()) return nullptr;
    const QSurfaceFormat format = context->format();
    if (format.version() < qMakePair(4, 3)) return nullptr;
    return QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_3_Core>(context);
}

QString currentVersionText() {
    QOpenGLContext* context = QOpenGLContext::currentContext();
    if (!context) return QStringLiteral("none");
    const QSurfaceFormat format = context->format();
    return QStringLiteral("%1.%2%3")
        .arg(format.majorVersion())
        .arg(format.minorVersion())
        .arg(context->isOpenGLES() ? QStringLiteral(" ES") : QString());
}

void checkGlError(const char* where) {
#ifndef NDEBUG
    QOpenGLFunctions_3_3_Core* f = gl();
    if (!f) return;
    for (GLenum e = f->glGetError(); e != GL_NO_ERROR; e = f->glGetError())
        qWarning("%s: OpenGL error 0x%04x", where, e);
#else
    (void)where;
#endif
}

}  // namespace render::internal
