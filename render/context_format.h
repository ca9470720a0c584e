#pragma once
// Which OpenGL version to ask for. Everything in render/ runs on 3.3 core; gpu-lbs-compute
// needs 4.3 (compute shaders). The viewport, the offscreen context and skinspect-cli ask
// for 4.3 core where the machine can make one (Mesa llvmpipe under Xvfb gives 4.5) and
// fall back to 3.3 core elsewhere, so a 3.3-only machine still runs the other backends.
//
// Drivers differ in what they do with a version they cannot give: some fail, some (GLX)
// fall back to a legacy context of whatever version. So the choice is made by creating a
// throw-away 4.3 context and looking at what came back.

#include <QSurfaceFormat>

namespace render {

// The OpenGL version every renderer needs, and the one compute shaders need.
inline constexpr int kMinimumGlMajor = 3, kMinimumGlMinor = 3;
inline constexpr int kComputeGlMajor = 4, kComputeGlMinor = 3;

// `base` (depth, stencil, samples, swap interval kept) asking for core profile
// `major`.`minor`, rendered with desktop OpenGL.
QSurfaceFormat withCoreVersion(QSurfaceFormat base, int major, int minor);

// `base` with 4.3 core when a 4.3 core context can be created on this machine, else with
// 3.3 core. Probes once per process (an offscreen surface and a context, a few ms) and
// remembers; needs a QGuiApplication for that. Without one it returns the 4.3 request
// (callers that set the default format before the application exists re-check later).
// (Mesa's MESA_GL_VERSION_OVERRIDE=3.3 makes a 3.3-only machine, to try the fallback.)
QSurfaceFormat preferredFormat(const QSurfaceFormat& base = QSurfaceFormat());

// Whether a 4.3 core context could be made here (probing as preferredFormat()); false
// without a QGuiApplication.
bool computeContextAvailable();

}  // namespace render
