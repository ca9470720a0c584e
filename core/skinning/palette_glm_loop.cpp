// Matrix-palette linear blend skinning as a straightforward GLM loop (Magnenat-Thalmann et
// al., Graphics Interface 1988): the reference point for the SIMD kernels' speed-ups.
//
// The loop itself is palette_glm_loop_body.h. This file only compiles it once per Highway
// target (foreach_target.h re-includes this file with HWY_TARGET set to each; core's
// CMakeLists.txt compiles it -O3) and dispatches to the best one at run time, as
// simd/skinning_kernels.cpp does for the SIMD kernels. Highway:
// https://github.com/google/highway (1.0.3).

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/skinning/palette_glm_loop.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "core/skinning/palette_glm_loop.h"
#include "core/skinning/skinning_math.h"

HWY_BEFORE_NAMESPACE();
namespace core {
namespace HWY_NAMESPACE {
namespace {

// This target's copy of the loop (the attributes of HWY_BEFORE_NAMESPACE apply to it).
#include "core/skinning/palette_glm_loop_body.h"

}  // namespace

void GlmLoopImpl(const GlmPaletteJob& job) {
    glmSkinPalette(job);
}

const char* GlmLoopTargetImpl() {
    return hwy::TargetName(HWY_TARGET);
}

}  // namespace HWY_NAMESPACE
}  // namespace core
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace core {

HWY_EXPORT(GlmLoopImpl);
HWY_EXPORT(GlmLoopTargetImpl);

bool GlmPaletteJob::validate() const {
    if (!mesh) return false;
    const size_t n = static_cast<size_t>(mesh->vertexCount);
    if (outPositions.size() != n || palette.size() != static_cast<size_t>(mesh->jointCount))
        return false;
    return outNormals.empty() || outNormals.size() == n;
}

bool GlmPaletteJob::run() const {
    if (!validate()) return false;
    HWY_DYNAMIC_DISPATCH(GlmLoopImpl)(*this);
    return true;
}

std::string glmLoopTargetName() {
    return HWY_DYNAMIC_DISPATCH(GlmLoopTargetImpl)();
}

}  // namespace core
#endif  // HWY_ONCE
