#pragma once
// The skinned mesh: bind positions, polygons, UVs and per-vertex joint influences.
//
// Influences use the seed's form: for each vertex, `influencesPerVertex` slots of
// (joint index, weight, position of the vertex in that joint's bind frame). A slot of
// weight 0 is padding (its joint index is 0 and its local position unused). The seed
// format has exactly 4 slots; other counts are allowed (imports with more influences).
// Bind-matrix backends derive their form from this plus the character's bind pose.
//
// RawMesh is editable; buildMesh() validates it into the immutable, move-only SkinnedMesh.

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/report.h"

namespace core {

inline constexpr int kSeedInfluences = 4;            // influences per vertex in the seed format
inline constexpr int kMaxInfluences = 16;            // largest influencesPerVertex accepted
inline constexpr float kWeightSumTolerance = 1e-4f;  // |sum - 1| above this is renormalised

struct Influence {
    std::uint32_t joint = 0;  // index into the skeleton
    float weight = 0.0f;      // >= 0; a vertex's weights sum to 1
    glm::vec3 local{0.0f};    // vertex position in the joint's bind frame, metres
    friend bool operator==(const Influence&, const Influence&) = default;
};

struct RawMesh {
    std::vector<glm::vec3> positions;  // bind (rest) positions, one per vertex
    std::vector<glm::vec2> uvs;        // one per vertex
    int influencesPerVertex = kSeedInfluences;
    std::vector<Influence> influences;       // positions.size() * influencesPerVertex
    std::vector<std::uint32_t> faceSizes;    // vertex count of each polygon (>= 3)
    std::vector<std::uint32_t> faceIndices;  // all polygons' vertex indices, concatenated
};

class SkinnedMesh {
public:
    SkinnedMesh() = default;
    SkinnedMesh(const SkinnedMesh&) = delete;
    SkinnedMesh& operator=(const SkinnedMesh&) = delete;
    SkinnedMesh(SkinnedMesh&&) noexcept = default;
    SkinnedMesh& operator=(SkinnedMesh&&) noexcept = default;

    int vertexCount() const { return static_cast<int>(m_positions.size()); }
    int faceCount() const { return static_cast<int>(m_faceSizes.size()); }
    int triangleCount() const { return static_cast<int>(m_triangles.size() / 3); }
    int influencesPerVertex() const { return m_influencesPerVertex; }
    // One past the largest joint index any non-padding influence uses (0 when none).
    int jointCountUsed() const { return m_jointCountUsed; }

    std::span<const glm::vec3> positions() const { return m_positions; }
    std::span<const glm::vec2> uvs() const { return m_uvs; }
    // Area-weighted vertex normals of the bind shape (unit length; +Y for isolated vertices).
    std::span<const glm::vec3> normals() const { return m_normals; }
    // All influences, vertexCount() * influencesPerVertex() entries, vertex-major.
    std::span<const Influence> influences() const { return m_influences; }
    // The influencesPerVertex() slots of one vertex.
    std::span<const Influence> influences(int vertex) const;
    std::span<const std::uint32_t> faceSizes() const { return m_faceSizes; }
    std::span<const std::uint32_t> faceIndices() const { return m_faceIndices; }
    // Start of each polygon in faceIndices() (faceCount() + 1 entries).
    std::span<const std::uint32_t> faceOffsets() const { return m_faceOffsets; }
    // Polygons fan-triangulated for drawing (3 indices per triangle, winding kept).
    std::span<const std::uint32_t> triangles() const { return m_triangles; }
    // Index of the influence slot with the largest weight of `vertex` (first on ties).
    int dominantSlot(int vertex) const;
    // Axis-aligned bounds of the bind positions and the diagonal length (model size).
    glm::vec3 boundsMin() const { return m_boundsMin; }
    glm::vec3 boundsMax() const { return m_boundsMax; }
    float size() const;

    RawMesh toRaw() const;

private:
    friend std::optional<SkinnedMesh> buildMesh(RawMesh, int, Report&, const std::string&);
    std::vector<glm::vec3> m_positions;
    std::vector<glm::vec2> m_uvs;
    std::vector<glm::vec3> m_normals;
    int m_influencesPerVertex = kSeedInfluences;
    int m_jointCountUsed = 0;
    std::vector<Influence> m_influences;
    std::vector<std::uint32_t> m_faceSizes;
    std::vector<std::uint32_t> m_faceIndices;
    std::vector<std::uint32_t> m_faceOffsets;
    std::vector<std::uint32_t> m_triangles;
    glm::vec3 m_boundsMin{0.0f};
    glm::vec3 m_boundsMax{0.0f};
};

// Validates and builds. `jointCount` is the skeleton's joint count (indices must be below
// it), or 0 when not known yet (indices must then be below kMaxJoints).
// Errors: sizes that disagree, influencesPerVertex outside 1..kMaxInfluences, non-finite
// numbers, negative weights, all-zero weights, the same joint in two non-zero slots of a
// vertex, joint index out of range in a non-zero slot, a face with < 3 vertices or an
// index outside 0..vertexCount-1. Warnings (with counts): weights whose sum differs from 1
// by more than kWeightSumTolerance are renormalised; zero-weight slots pointing outside
// the skeleton are reset to joint 0. Returns nullopt when an error was reported.
// Messages name "vertex V, influence K" or "face F"; readers that know line numbers
// validate line by line first, so this is the last line of defence for programmatic input.
std::optional<SkinnedMesh> buildMesh(RawMesh raw, int jointCount, Report& report,
                                     const std::string& file = {});

}  // namespace core
