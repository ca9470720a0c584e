#pragma once
// The OpenGL side of skinspect-cli (built only with render/, i.e. not SKIN_CORE_ONLY):
// a QGuiApplication made on demand and an offscreen core context (OpenGL 4.3 where the
// machine has it, for gpu-lbs-compute; else 3.3: render/context_format.h), for `render` and
// for `skin --backend gpu-...`. Commands that do not need OpenGL never create either, so they
// keep working without a display.

#include <memory>
#include <string>

namespace render {
class OffscreenContext;
}

namespace cli {

// Creates the process's QGuiApplication once (platform chosen by Qt: xcb under Xvfb).
// False with "cannot create an OpenGL 3.3 context: no display ..." when no platform can
// start (Qt would otherwise abort the process).
bool ensureGuiApplication(std::string& error);

// ensureGuiApplication() + a current offscreen context; nullptr with `error` set.
std::unique_ptr<render::OffscreenContext> makeOffscreenContext(std::string& error);

}  // namespace cli
