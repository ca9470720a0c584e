#pragma once
// CPU backends on the palette form (palette_skinning.h), registered by
// registerCpuBackends():
//   cpu-lbs-palette     SIMD kernels (run-time dispatched, skinning_kernels.h) split over
//                       threads (setThreadCount, vertex_parallel.h);
//   cpu-lbs-glm-scalar  the plain scalar GLM loop on the same data (palette_glm_loop.h),
//                       single-threaded: the baseline of the benchmarks.
// prepare() fails, with the reason in the Report, on characters whose influences' local
// positions disagree with their bind positions (see buildPaletteMesh()).

#include <memory>

#include "core/skinning_backend.h"

namespace core {

extern const BackendInfo kPaletteBackendInfo;
extern const BackendInfo kGlmScalarBackendInfo;

std::unique_ptr<SkinningBackend> makeCpuLbsPaletteBackend();
std::unique_ptr<SkinningBackend> makeCpuLbsGlmScalarBackend();

}  // namespace core
