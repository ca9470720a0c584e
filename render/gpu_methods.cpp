#include "render/gpu_methods.h"

#include "core/skinning/dqs.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"

namespace render {
namespace {

const GpuMethodRow kRows[] = {
    {{"gpu-lbs-seed", "GPU linear blend (seed shader)", &core::kLbsSeedMethod,
      core::SkinningDevice::Gpu,
      "The lab's vertex shader: y = sum w_k (p_jk + q_jk x_k) with applyRotation() and normals on "
      "the GPU; read "
      "back by transform feedback (needs OpenGL 3.3)."},
     GpuStage::VertexShader,
     "SEED_SKINNING",
     33},
    {{"gpu-lbs-palette", "GPU linear blend (matrix palette)", &core::kLbsPaletteMethod,
      core::SkinningDevice::Gpu,
      "Vertex shader blending per-joint matrices pose * inverse(bind) from a uniform block, "
      "applied to bind "
      "positions and normals; needs a bind residual ~0 and OpenGL 3.3."},
     GpuStage::VertexShader,
     "PALETTE_SKINNING",
     33},
    {{"gpu-lbs-compute", "GPU linear blend (compute shader)", &core::kLbsPaletteMethod,
      core::SkinningDevice::Gpu,
      "Compute shader: the matrix palette applied per vertex into a buffer the draw reads "
      "directly; needs OpenGL "
      "4.3 and a bind residual ~0."},
     GpuStage::Compute,
     "PALETTE_SKINNING",
     43},
    {{"gpu-dqs", "GPU dual quaternion (vertex shader)", &core::kDqsMethod,
      core::SkinningDevice::Gpu,
      "Vertex shader blending per-joint unit dual quaternions (Kavan et al. 2008), antipodality "
      "resolved against "
      "the largest weight; keeps the volume in twists; needs a bind residual ~0 and OpenGL 3.3."},
     GpuStage::VertexShader,
     "DQ_SKINNING",
     33},
    {{"gpu-dqs-compute", "GPU dual quaternion (compute shader)", &core::kDqsMethod,
      core::SkinningDevice::Gpu,
      "Compute shader: dual quaternion skinning per vertex into a buffer the draw reads directly; "
      "needs OpenGL "
      "4.3 and a bind residual ~0."},
     GpuStage::Compute,
     "DQ_SKINNING",
     43},
};

}  // namespace

std::span<const GpuMethodRow> gpuMethodRows() {
    return kRows;
}

const GpuMethodRow* findGpuMethodRow(std::string_view name) {
    for (const GpuMethodRow& row : kRows)
        if (row.info.name == name) return &row;
    return nullptr;
}

}  // namespace render
