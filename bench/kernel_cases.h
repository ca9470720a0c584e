#pragma once
// The cases of skinspect-kernel-bench (kernel_bench.cpp): which backend deforms which data
// set with which outputs on how many threads, the benchmark name of each, and the backend
// behind a name (the registry's, or one of the 4-slot variants below).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/skinning_backend.h"

namespace bench {

// Data sets: the shipped character replicated ("body", about 2 non-zero influences per
// vertex in 4 slots), and the same with exactly 4 non-zero influences per vertex
// (core::withInfluenceCount(body, 4), "4inf"), replicated.
inline constexpr const char* kBodyData = "body";
inline constexpr const char* kFourInfluencesData = "4inf";

// The padded 4-slot forms (makeCpuLbsPaletteBackend(false), makeCpuLbsSeedBackend(false)):
// every vertex through one loop over all its slots, what the influence-count paths beat.
inline constexpr const char* kPalette4Slot = "cpu-lbs-palette-4slot";
inline constexpr const char* kSeed4Slot = "cpu-lbs-seed-4slot";

struct KernelCase {
    std::string data;     // kBodyData or kFourInfluencesData
    std::string backend;  // a registry name, kPalette4Slot or kSeed4Slot
    bool normals = false;
    core::NormalLength length = core::NormalLength::Unnormalised;  // with normals
    int threads = 1;
};

// "DATA/BACKEND/WHAT/threads:T/N", WHAT = positions, normals (unnormalised) or unit-normals;
// e.g. "4inf/cpu-lbs-palette/normals/threads:2/1000000".
std::string caseName(const KernelCase& c, std::size_t vertices);

// A new unprepared backend for `name` (see KernelCase::backend), nullptr when unknown.
std::unique_ptr<core::SkinningBackend> makeKernelBackend(const std::string& name);

// The cases on each of `dataSets`, in order: cpu-lbs-glm-scalar positions and normals;
// cpu-lbs-palette positions, normals and unit normals on 1 and 2 threads; the 4-slot
// palette positions and normals; cpu-lbs-seed-scalar, cpu-lbs-seed and the 4-slot seed
// positions and normals (2 threads too where the backend uses threads); cpu-dqs positions
// and normals on 1 and 2 threads.
std::vector<KernelCase> kernelCases(const std::vector<std::string>& dataSets);

}  // namespace bench
