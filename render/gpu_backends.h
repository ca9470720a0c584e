#pragma once
// The GPU skinning backends, registered in the same core::BackendRegistry as the CPU ones:
//   gpu-lbs-seed  the lab's vertex shader (shaders/skinner.vert, GPU_SKINNING): linear
//                 blend with the seed formula, normals deformed on the GPU (question 10).
//
// As core::SkinningBackend (export, picking, tests) these backends need a CURRENT OpenGL
// 3.3 context, on the thread that calls them: prepare() creates their GL objects in it and
// fails with a clear message without one; skin() runs the shader with transform feedback
// and reads the result back (waiting for the GPU), and returns false when no context, or
// one not sharing with prepare()'s, is current. Destroy them with that context current.
// render::Renderer draws GPU backends itself from its own buffers (no read-back).

#include <memory>

#include "core/skinning_backend.h"

namespace render {

inline constexpr const char* kGpuLbsSeed = "gpu-lbs-seed";

std::unique_ptr<core::SkinningBackend> makeGpuLbsSeedBackend();

// Adds gpu-lbs-seed to `registry`.
void registerGpuBackends(core::BackendRegistry& registry);

// A registry with the core's CPU backends then the GPU ones.
core::BackendRegistry allBackends();

}  // namespace render
