#pragma once
// Influence-count paths: the vertices of a mesh partitioned by their number of non-zero
// influences, so that each group runs a loop specialised for its count (a vertex with one
// joint costs one matrix, not four padded ones). Real meshes need this: the shipped body
// averages 1.98 non-zero influences per vertex over its 4 slots. ozz-animation's SkinningJob
// takes the same approach (one loop per influence count); here the partition is made once
// at prepare() instead of by the caller.
//
// Layout. The mesh is cut into blocks of `blockVertices` consecutive vertices; inside each
// block the vertices are sorted by count (1, 2, 3, ...; mesh order within a count), and each
// count present is one run. Kernels read the grouped streams in that order and write each
// vertex's result straight to its own mesh index (`order`; the palette form also carries it
// in each point's fourth float, one stream fewer to read). Blocks keep those writes
// local: a block's outputs (6 KB of positions for 512 vertices) stay in the first-level
// cache while its runs fill them, and the kernels prefetch the next block's output lines,
// which the hardware prefetchers cannot guess from the scattered stores. (Deforming each
// block into a staging buffer in grouped order and copying it out in mesh order was
// measured too: no faster, and 24 KB of stack per call.)
//
// Only exact zeros are dropped: a weight of 1e-30 still counts as an influence. A vertex
// without any non-zero weight keeps its first slot (weight 0) and counts as 1.
//
// Threads: a VertexParallel range [begin, end) of mesh vertices owns the blocks whose first
// vertex lies in it (blocksOfRange()), so the ranges of any partition of [0, n) share no
// block and write disjoint outputs.

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/simd/aligned_vector.h"
#include "core/skinned_mesh.h"
#include "core/skinning/palette_mesh.h"

namespace core::simd {

// Vertices per block (see above).
inline constexpr std::size_t kInfluenceBlock = 512;

struct InfluenceRun {
    std::uint32_t first = 0;       // its first vertex in grouped order
    std::uint32_t count = 0;       // vertices (>= 1)
    std::uint32_t influences = 0;  // non-zero influences of each vertex (>= 1)
    std::uint32_t firstSlot = 0;   // its first slot in the grouped slot stream
    bool spill = false;            // every vertex's mesh successor lies in the same block and
                                   // is written later (see partitionByInfluenceCount())
};

struct InfluencePartition {
    std::size_t vertexCount = 0;
    std::size_t blockVertices = kInfluenceBlock;
    std::size_t slotCount = 0;             // slots over all vertices (sum of counts)
    std::vector<InfluenceRun> runs;        // block by block, by increasing count
    std::vector<std::uint32_t> blockRuns;  // blockCount() + 1: block b has runs
                                           // [blockRuns[b], blockRuns[b + 1])
    AlignedVector<std::uint32_t> order;    // vertexCount: grouped index -> mesh vertex

    std::size_t blockCount() const { return blockRuns.empty() ? 0 : blockRuns.size() - 1; }
};

// The partition of counts.size() vertices whose non-zero influence counts are `counts`
// (0 is taken as 1). blockVertices >= 1.
//
// Each count's vertices in a block form up to two runs, both in mesh order: first those
// whose mesh successor is in the same block with at least their count (so written later:
// by a later run, or later in this one), which kernels may store with one 16-byte store
// that spills into that successor's x; then the others, stored exactly (3 floats). Moving
// the exact ones behind the others keeps both properties true: a successor only moves
// later. (Measured on AVX2: an exact 3-float store is 3 instructions, where the padded
// loops in mesh order store 16 bytes.)
InfluencePartition partitionByInfluenceCount(std::span<const std::uint8_t> counts,
                                             std::size_t blockVertices = kInfluenceBlock);

// Whether the influence-count paths pay for a mesh padded to `paddedSlots` slots per vertex:
// when its vertices average at most paddedSlots - 1 non-zero influences. (Measured: on the
// shipped body, 1.98 of 4, they are faster; on a mesh whose every vertex uses all 4 slots the
// padded loop is, since the grouped streams carry a 4-byte mesh index and 8-byte slots.)
bool influencePathsPay(const InfluencePartition& partition, int paddedSlots);

// [first, end) of the blocks whose first vertex lies in the mesh vertex range [begin, end).
std::pair<std::size_t, std::size_t> blocksOfRange(const InfluencePartition& partition,
                                                  std::size_t begin, std::size_t end);

// One non-zero influence of the grouped palette form: the float offset of its joint's
// skinning matrix (joint * kMatrixFloats) and its weight.
struct GroupedSlot {
    std::uint32_t matrix = 0;
    float weight = 0.0f;
};

// The bind-position form (palette_mesh.h) in grouped order.
struct GroupedPaletteForm {
    InfluencePartition partition;
    AlignedVector<float> points;            // 4 per vertex: bind x y z, then the bits of its
                                            // mesh index (one stream for both: fewer for the
                                            // prefetchers to follow)
    AlignedVector<GroupedSlot> influences;  // partition.slotCount: each run's vertices'
                                            // non-zero slots in turn, largest weight first
    AlignedVector<float> normals;           // bind normals, 3 per vertex + kNormalPadding

    // Bytes one vertex reads and writes per frame on average (the bandwidth bound's
    // numerator): point and mesh index, slots, the bind normal with normals, the outputs.
    std::size_t bytesPerVertex(bool withNormals) const;
};

GroupedPaletteForm groupPaletteMesh(const PaletteMesh& mesh,
                                    std::size_t blockVertices = kInfluenceBlock);

// The seed form (per influence: joint, weight, local position) in grouped order.
struct GroupedSeedForm {
    InfluencePartition partition;
    AlignedVector<Influence> influences;  // partition.slotCount, the non-zero ones
    AlignedVector<float> normals;         // bind normals, 3 per vertex + kNormalPadding

    std::size_t bytesPerVertex(bool withNormals) const;
};

// influences: perVertex slots per vertex; bindNormals: one per vertex.
GroupedSeedForm groupSeedInfluences(std::span<const Influence> influences, int perVertex,
                                    std::span<const glm::vec3> bindNormals,
                                    std::size_t blockVertices = kInfluenceBlock);

}  // namespace core::simd
