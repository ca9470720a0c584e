#pragma once
// The one place render/ gets its OpenGL entry points and checks for GL errors.
//
// Everything in render/ targets OpenGL 3.3 core (the lab's GLSL 330 baseline), except the
// compute skinner (4.3, gl43()). The function tables belong to the current QOpenGLContext
// (Qt caches them per context).

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLFunctions_4_3_Core>
#include <QString>

namespace render::internal {

// The 3.3 core functions of the current context, or nullptr when no context is current or
// it is older than 3.3 / not a desktop core-capable context.
QOpenGLFunctions_3_3_Core* gl();

// True when a 3.3-capable context is current (what every GL call in render/ requires).
bool hasCurrentContext();

// The 4.3 core functions (compute shaders, shader storage buffers, memory barriers) of the
// current context, or nullptr when none is current or it is older than 4.3.
// Only the gpu-lbs-compute path uses them; everything else stays on 3.3.
QOpenGLFunctions_4_3_Core* gl43();

// "4.5" for the current context, "none" without one (for error messages).
QString currentVersionText();

// Debug builds: drains glGetError() and prints each error with `where` (function name).
// Release builds: does nothing, so it can stay in hot paths.
void checkGlError(const char* where);

}  // namespace render::internal
