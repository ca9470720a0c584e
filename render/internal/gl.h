#pragma once
// The one place render/ gets its OpenGL entry points and checks for GL errors.
//
// Everything in render/ targets OpenGL 3.3 core (the lab's GLSL 330 baseline). The
// function table belongs to the current QOpenGLContext (Qt caches it per context).

#include <QOpenGLFunctions_3_3_Core>

namespace render::internal {

// The 3.3 core functions of the current context, or nullptr when no context is current or
// it is older than 3.3 / not a desktop core-capable context.
QOpenGLFunctions_3_3_Core* gl();

// True when a 3.3-capable context is current (what every GL call in render/ requires).
bool hasCurrentContext();

// Debug builds: drains glGetError() and prints each error with `where` (function name).
// Release builds: does nothing, so it can stay in hot paths.
void checkGlError(const char* where);

}  // namespace render::internal
