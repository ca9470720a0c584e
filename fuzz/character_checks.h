#pragma once
// Invariants of any skeleton and skinned mesh a reader or importer accepted, shared by
// fuzz_skeleton, fuzz_basemesh and fuzz_import_gltf: what the headers of core/skeleton.h and
// core/skinned_mesh.h promise about their tables.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vector_relational.hpp>

#include "core/skeleton.h"
#include "core/skinned_mesh.h"
#include "fuzz/fuzz_checks.h"

namespace fuzz {

inline void checkHierarchy(const core::Skeleton& s) {
    const int n = s.jointCount();
    FUZZ_CHECK(n >= 1 && n <= core::kMaxJoints, "joint count out of range");
    FUZZ_CHECK(int(s.parents().size()) == n && int(s.names().size()) == n, "table sizes");
    FUZZ_CHECK(!s.roots().empty(), "no root");
    for (int j = 0; j < n; ++j) {
        FUZZ_CHECK(s.parent(j) >= -1 && s.parent(j) < n && s.parent(j) != j, "parent out of range");
        FUZZ_CHECK(!s.name(j).empty() && s.findJoint(s.name(j)) == j,
                   "name does not find its joint");
        for (int c : s.children(j)) FUZZ_CHECK(c >= 0 && c < n && s.parent(c) == j, "child table");
    }
    // Parents first: each joint appears once, after its parent (so there is no cycle).
    std::vector<int> position(size_t(n), -1);
    const auto order = s.topologicalOrder();
    FUZZ_CHECK(int(order.size()) == n, "order does not cover every joint");
    for (int i = 0; i < n; ++i) {
        const int j = order[size_t(i)];
        FUZZ_CHECK(j >= 0 && j < n && position[size_t(j)] < 0, "order repeats a joint");
        position[size_t(j)] = i;
        const int p = s.parent(j);
        FUZZ_CHECK(p < 0 || position[size_t(p)] >= 0, "a child comes before its parent");
        FUZZ_CHECK(s.depth(j) == (p < 0 ? 0 : s.depth(p) + 1), "depth");
    }
}

inline void checkInfluences(const core::SkinnedMesh& mesh) {
    const int k = mesh.influencesPerVertex();
    FUZZ_CHECK(k >= 1 && k <= core::kMaxInfluences, "influences per vertex out of range");
    FUZZ_CHECK(mesh.influences().size() == size_t(mesh.vertexCount()) * size_t(k),
               "influence count is not vertices x influencesPerVertex");
    FUZZ_CHECK(mesh.jointCountUsed() >= 0 && mesh.jointCountUsed() <= core::kMaxJoints,
               "jointCountUsed out of range");
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        double sum = 0.0;
        for (const core::Influence& in : mesh.influences(v)) {
            FUZZ_CHECK(std::isfinite(in.weight) && in.weight >= 0.0f, "bad weight");
            FUZZ_CHECK(finite(in.local), "non-finite local position");
            FUZZ_CHECK(in.weight == 0.0f || int(in.joint) < mesh.jointCountUsed(),
                       "joint index at or past jointCountUsed");
            sum += in.weight;
        }
        FUZZ_CHECK(std::abs(sum - 1.0) < 1e-3, "weights do not sum to 1");
        const int slot = mesh.dominantSlot(v);
        FUZZ_CHECK(slot >= 0 && slot < k, "dominant slot out of range");
    }
}

inline void checkFaces(const core::SkinnedMesh& mesh) {
    const auto sizes = mesh.faceSizes();
    const auto offsets = mesh.faceOffsets();
    FUZZ_CHECK(offsets.size() == sizes.size() + 1 && offsets.front() == 0,
               "face offsets do not frame the faces");
    size_t triangles = 0;
    for (size_t f = 0; f < sizes.size(); ++f) {
        FUZZ_CHECK(sizes[f] >= 3, "face with fewer than 3 vertices");
        FUZZ_CHECK(offsets[f + 1] == offsets[f] + sizes[f], "face offsets disagree with sizes");
        triangles += sizes[f] - 2;
    }
    FUZZ_CHECK(offsets.back() == mesh.faceIndices().size(), "face indices count");
    FUZZ_CHECK(mesh.triangles().size() == 3 * triangles, "triangle count");
    const auto n = std::uint32_t(mesh.vertexCount());
    for (std::uint32_t i : mesh.faceIndices()) FUZZ_CHECK(i < n, "face index out of range");
    for (std::uint32_t i : mesh.triangles()) FUZZ_CHECK(i < n, "triangle index out of range");
}

// Every table of `mesh` agrees with the others and holds finite numbers.
inline void checkMesh(const core::SkinnedMesh& mesh) {
    FUZZ_CHECK(mesh.vertexCount() >= 1, "a mesh without vertices was accepted");
    const auto n = size_t(mesh.vertexCount());
    FUZZ_CHECK(mesh.uvs().size() == n && mesh.normals().size() == n, "per-vertex table sizes");
    for (size_t v = 0; v < n; ++v) {
        FUZZ_CHECK(finite(mesh.positions()[v]), "non-finite position");
        const glm::vec2 uv = mesh.uvs()[v];
        FUZZ_CHECK(std::isfinite(uv.x) && std::isfinite(uv.y), "non-finite uv");
        FUZZ_CHECK(finite(mesh.normals()[v]), "non-finite normal");
    }
    FUZZ_CHECK(glm::all(glm::lessThanEqual(mesh.boundsMin(), mesh.boundsMax())), "bounds");
    checkInfluences(mesh);
    checkFaces(mesh);
}

}  // namespace fuzz
