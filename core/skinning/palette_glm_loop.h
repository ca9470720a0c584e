#pragma once
// The plain GLM loop on the palette form: the baseline every fast CPU skinning path is
// measured against (cpu-lbs-glm-scalar, core::kBaselineBackend). Written the way an engine
// programmer writes it (palette_glm_loop_body.h): per vertex, blend the influences'
// glm::mat4 skinning matrices (lbs_palette.h's per-joint data, read as they are) by weight,
// then M * vec4(p, 1); single-threaded, no intrinsics, no hand vectorisation.
//
// So that the comparison is with the best the compiler makes of that loop, not with SSE2
// -O2: the loop is compiled -O3 once per Highway target (AVX3 = AVX-512, AVX2, SSE4, SSSE3,
// SCALAR = plain SSE2), like the SIMD kernels, and the best target the CPU supports runs
// (simd/skinning_kernels.h: ScopedKernelTarget forces this loop's target too). The binary
// stays portable: no -march flags. skinspect-kernel-bench checks it against a
// -O3 -march=native build of the same loop body (bench/native_glm_loop.h).

#include <span>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/skinning/palette_mesh.h"

namespace core {

struct GlmPaletteJob {
    const PaletteMesh* mesh = nullptr;
    std::span<const glm::mat4> palette;  // jointCount, computePaletteJointData()'s matrices
    std::span<glm::vec3> outPositions;   // vertexCount
    std::span<glm::vec3> outNormals;     // vertexCount, or empty to skip normals
    // true: normals normalised (the bind normal where the blend gives zero length);
    // false: the blend's rotation part times the bind normal, with the blend's length.
    bool renormalise = true;

    // True when mesh is set and the sizes agree.
    bool validate() const;
    // validate(), then deforms with the dispatched target's build of the loop. False
    // (writing nothing) when validate() fails.
    bool run() const;
};

// The Highway target GlmPaletteJob::run() dispatches to now ("AVX3", "AVX2", "SSE4",
// "SSSE3", "SCALAR"), as simd::dispatchedTargetName() names the SIMD kernels' target.
std::string glmLoopTargetName();

}  // namespace core
