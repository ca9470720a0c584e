#pragma once
// SIMD linear blend skinning kernels with run-time CPU dispatch (Highway): every kernel is
// compiled for each x86 target Highway 1.0.3 generates here (AVX3 = AVX-512, AVX2, SSE4,
// SSSE3, and SCALAR, the portable fallback for SSE2-only machines) and the best one the
// CPU supports runs. The build never uses -march=native: the binary stays portable x86-64.
//
// All matrices use the kMatrixFloats layout of skinning/palette_mesh.h (four padded columns,
// 64 bytes, 64-byte aligned). Kernels deform one vertex range [begin, end) so callers can
// split a mesh over threads; they write exactly the 3 floats of each output vertex in the
// range (never past `end`), allocate nothing and keep no state.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/skinned_mesh.h"
#include "core/skinning/palette_mesh.h"

namespace core::simd {

// Inputs and outputs of the palette kernel (skinning/palette_mesh.h layouts). Sizes are the
// PaletteMesh's; outputs hold 3 floats per vertex.
struct PaletteKernelArgs {
    PaletteLayout layout = PaletteLayout::Packed4;
    const PaletteVertex* packed = nullptr;  // Packed4
    const float* positions = nullptr;       // Wide: 3 per vertex + 1 padding float
    const std::uint16_t* joints = nullptr;  // Wide: slotCount per vertex
    const float* weights = nullptr;         // Wide: slotCount per vertex
    int slotCount = kPackedSlots;           // Wide: 1..kMaxInfluences
    const float* matrices = nullptr;        // jointCount skinning matrices
    const float* bindNormals = nullptr;     // 3 per vertex + kNormalPadding; nullptr: none
    float* outPositions = nullptr;
    float* outNormals = nullptr;  // written when bindNormals is set
    bool renormalise = true;      // false: normals keep the blend's length
};

// Deforms vertices [begin, end): y = (sum_k w_k S_jk) b, and with normals
// n = normalize(rotation part of the blend * n_bind) (n_bind where that has zero length).
void skinPaletteRange(const PaletteKernelArgs& args, std::size_t begin, std::size_t end);

// Inputs and outputs of the seed-formula kernel (the seed's own data, skinned_mesh.h).
struct SeedKernelArgs {
    const Influence* influences = nullptr;  // slotCount per vertex
    int slotCount = kSeedInfluences;
    const float* jointMatrices = nullptr;   // per joint [R(q_j) | p_j]
    const float* normalMatrices = nullptr;  // per joint [R(q_j conj(q_bind,j)) | 0]
    const float* bindNormals = nullptr;     // 3 per vertex + kNormalPadding; nullptr: none
    float* outPositions = nullptr;
    float* outNormals = nullptr;
    bool renormalise = true;  // false: normals keep the blend's length
};

// Deforms vertices [begin, end) with the seed formula y = sum_k w_k (p_jk + q_jk x_k),
// each influence one matrix-vector transform; normals as in skinning_job.h.
void skinSeedRange(const SeedKernelArgs& args, std::size_t begin, std::size_t end);

// The target the kernels dispatch to now, by Highway's name ("AVX3", "AVX2", "SSE4",
// "SSSE3", "SCALAR").
std::string dispatchedTargetName();

struct KernelTarget {
    std::int64_t bits = 0;  // Highway target bit (HWY_AVX3, ...)
    std::string name;
};

// Targets compiled into the kernels that this CPU supports, best first. While a
// ScopedKernelTarget is alive this lists only the forced target.
std::vector<KernelTarget> availableKernelTargets();

// For tests and comparisons: while alive, every kernel dispatches to `bits` (one of
// availableKernelTargets()); the destructor restores normal dispatch. Not thread-safe
// against kernels running concurrently.
class ScopedKernelTarget {
public:
    explicit ScopedKernelTarget(std::int64_t bits);
    ~ScopedKernelTarget();
    ScopedKernelTarget(const ScopedKernelTarget&) = delete;
    ScopedKernelTarget& operator=(const ScopedKernelTarget&) = delete;
};

}  // namespace core::simd
