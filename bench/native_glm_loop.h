#pragma once
// The baseline GLM loop (core/skinning/palette_glm_loop_body.h, the same C++ as
// cpu-lbs-glm-scalar) compiled -O3 -march=native for this bench only: what the loop gives
// when it may use everything the compiling machine has, to check that the baseline's
// portable per-target build (core/skinning/palette_glm_loop.h) loses nothing by being
// portable. Not for other executables: the code runs only on CPUs like the build machine.

#include "core/skinning/palette_glm_loop.h"

namespace bench {

// job.run(), but with this -march=native build: validate(), then deforms. False (writing
// nothing) when validate() fails.
bool runNativeGlmLoop(const core::GlmPaletteJob& job);

}  // namespace bench
