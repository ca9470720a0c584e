#pragma once
// The GPU skinning backends as a table: one row per backend, no per-method code anywhere
// else in render/. A row names the method module it runs (core/skinning/: precondition,
// per-joint data, reference), the shader stage, the #define that selects the method in
// shaders/skinning.glsl and the OpenGL version it needs. The per-joint data go to the GPU
// as they are: one std140 block of floatsPerJoint / 4 vec4 per joint (render/joint_block.h).
//
//   gpu-lbs-seed     vertex shader, SEED_SKINNING (the lab's shader), GL 3.3
//   gpu-lbs-palette  vertex shader, PALETTE_SKINNING, GL 3.3
//   gpu-lbs-compute  compute shader, PALETTE_SKINNING, GL 4.3
//   gpu-dqs          vertex shader, DQ_SKINNING, GL 3.3
//   gpu-dqs-compute  compute shader, DQ_SKINNING, GL 4.3

#include <span>
#include <string_view>

#include "core/skinning_backend.h"

namespace render {

enum class GpuStage {
    VertexShader,  // skinner.vert deforms while drawing (and for transform feedback read-back)
    Compute,       // skinner.comp writes the buffer the draw reads (render/compute_skinner.h)
};

struct GpuMethodRow {
    core::BackendInfo info;  // name, labels, method module; device Gpu
    GpuStage stage = GpuStage::VertexShader;
    const char* define = "";  // the method's #define in shaders/skinning.glsl
    int glVersion = 33;       // 33 or 43 (compute shaders)
};

// Every GPU backend, in registration order.
std::span<const GpuMethodRow> gpuMethodRows();

// The row of backend `name`, or nullptr.
const GpuMethodRow* findGpuMethodRow(std::string_view name);

}  // namespace render
