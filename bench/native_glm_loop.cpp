// The baseline loop body compiled -O3 -march=native (bench/CMakeLists.txt). Its functions
// live in bench::native, so they never clash with the core's per-target copies.
#include "bench/native_glm_loop.h"

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/skinning/skinning_math.h"

namespace bench {
namespace native {
namespace {

#include "core/skinning/palette_glm_loop_body.h"

}  // namespace
}  // namespace native

bool runNativeGlmLoop(const core::GlmPaletteJob& job) {
    if (!job.validate()) return false;
    native::glmSkinPalette(job);
    return true;
}

}  // namespace bench
