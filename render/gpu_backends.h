#pragma once
// The GPU skinning backends, registered in the same core::BackendRegistry as the CPU ones:
//   gpu-lbs-seed     the lab's vertex shader (shaders/skinner.vert, GPU_SKINNING): linear
//                    blend with the seed formula, normals deformed on the GPU (question 10).
//   gpu-lbs-palette  the same vertex shader with PALETTE_SKINNING: per-joint matrices
//                    pose * inverse(bind) blended by weight, applied to the bind position
//                    and normal (render/matrix_palette.h). Needs a bind residual ~0.
//   gpu-lbs-compute  shaders/skinner.comp: the palette formula in a compute shader writing
//                    the buffer the draw reads as vertex attributes. Needs OpenGL 4.3 and a
//                    bind residual ~0.
//
// As core::SkinningBackend (export, picking, tests, benchmarks) these backends need a
// CURRENT OpenGL context (3.3; 4.3 for compute), on the thread that calls them: prepare()
// creates their GL objects in it and fails with a clear message without one (or when the
// method cannot deform the character: render/gpu_deformer.h, checkGpuMethod()); skin()
// deforms and reads the result back (waiting for the GPU: transform feedback for the
// vertex-shader backends, the output buffer for compute); deformInPlace() runs the
// skinning pass only and waits with glFinish (what benchmarks time). Both return false
// when no context, or one not sharing with prepare()'s, is current. Destroy them with that
// context current. render::Renderer draws GPU backends itself from its own buffers (no
// read-back).

#include <memory>

#include "core/skinning_backend.h"

namespace render {

inline constexpr const char* kGpuLbsSeed = "gpu-lbs-seed";
inline constexpr const char* kGpuLbsPalette = "gpu-lbs-palette";
inline constexpr const char* kGpuLbsCompute = "gpu-lbs-compute";

std::unique_ptr<core::SkinningBackend> makeGpuLbsSeedBackend();
std::unique_ptr<core::SkinningBackend> makeGpuLbsPaletteBackend();
std::unique_ptr<core::SkinningBackend> makeGpuLbsComputeBackend();

// Adds gpu-lbs-seed, gpu-lbs-palette and gpu-lbs-compute to `registry`, in that order.
void registerGpuBackends(core::BackendRegistry& registry);

// A registry with the core's CPU backends then the GPU ones.
core::BackendRegistry allBackends();

}  // namespace render
