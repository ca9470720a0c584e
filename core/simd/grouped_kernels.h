#pragma once
// The influence-count paths of the CPU linear blend kernels (influence_groups.h): one loop
// per non-zero influence count (1, 2, 3, 4 specialised, more by a general loop), compiled
// for every Highway target and dispatched like skinning_kernels.h (ScopedKernelTarget forces
// these too). Each call deforms the blocks owned by the mesh vertex range [begin, end)
// (blocksOfRange()), so callers split a mesh over threads with VertexParallel exactly as for
// the padded kernels. Outputs are written to each vertex's own mesh index, 3 floats per
// vertex and nothing else: no store spills into a neighbour. Nothing is allocated.

#include <cstddef>

#include "core/simd/influence_groups.h"

namespace core::simd {

struct GroupedPaletteArgs {
    const GroupedPaletteForm* form = nullptr;
    const float* matrices = nullptr;     // jointCount skinning matrices (palette_mesh.h layout)
    bool normals = false;                // deform the form's bind normals too
    bool renormalise = true;             // false: normals keep the blend's length
    const float* meshNormals = nullptr;  // with renormalise: the bind normals in mesh order,
                                         // 3 per vertex (a zero-length result's fallback)
    float* outPositions = nullptr;       // 3 floats per mesh vertex, mesh order
    float* outNormals = nullptr;         // with normals
};

// y = (sum_k w_k S_jk) b and n = L(sum_k w_k S_jk) n_bind (normalised with renormalise, the
// bind normal where that has zero length), as skinPaletteRange().
void skinGroupedPaletteRange(const GroupedPaletteArgs& args, std::size_t begin, std::size_t end);

struct GroupedSeedArgs {
    const GroupedSeedForm* form = nullptr;
    const float* jointMatrices = nullptr;   // per joint [R(q_j) | p_j]
    const float* normalMatrices = nullptr;  // per joint [R(q_j conj(q_bind,j)) | 0], with normals
    bool normals = false;
    bool renormalise = true;
    const float* meshNormals = nullptr;  // with renormalise, as GroupedPaletteArgs
    float* outPositions = nullptr;
    float* outNormals = nullptr;
};

// The seed formula y = sum_k w_k (p_jk + q_jk x_k) over the non-zero influences, as
// skinSeedRange().
void skinGroupedSeedRange(const GroupedSeedArgs& args, std::size_t begin, std::size_t end);

}  // namespace core::simd
