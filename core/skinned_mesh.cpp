// Skinned mesh building: validation of a RawMesh, then the derived data (face offsets,
// fan triangulation, area-weighted normals, bounds).
//
// Normals: each polygon adds its vector area (sum of its fan triangles' cross products,
// i.e. twice the area times the unit normal) to each of its vertices, so large faces
// weigh more than slivers; see G. Thürmer and C. A. Wüthrich, "Computing vertex normals
// from polygonal facets" (JGT 1998) for the comparison of weighting schemes.
#include "core/skinned_mesh.h"

#include <climits>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/assert.h"
#include "core/internal/validation.h"
#include "core/skeleton.h"

namespace core {

namespace {

bool finite3(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool checkSizes(const RawMesh& raw, Report& report, const std::string& file) {
    const int k = raw.influencesPerVertex;
    if (k < 1 || k > kMaxInfluences) {
        report.error(file, 0,
                     "influences per vertex " + std::to_string(k) + " outside 1.." +
                         std::to_string(kMaxInfluences));
        return false;
    }
    const size_t v = raw.positions.size();
    if (v > static_cast<size_t>(INT_MAX) || raw.uvs.size() != v ||
        raw.influences.size() != v * static_cast<size_t>(k)) {
        report.error(file, 0,
                     std::to_string(v) + " positions, " + std::to_string(raw.uvs.size()) +
                         " uvs and " + std::to_string(raw.influences.size()) +
                         " influences do not match (" + std::to_string(k) +
                         " influences per vertex)");
        return false;
    }
    std::uint64_t indexCount = 0;
    for (std::uint32_t n : raw.faceSizes) indexCount += n;
    if (indexCount != raw.faceIndices.size() ||
        raw.faceSizes.size() > static_cast<size_t>(INT_MAX)) {
        report.error(file, 0,
                     "face sizes add up to " + std::to_string(indexCount) + " but there are " +
                         std::to_string(raw.faceIndices.size()) + " face indices");
        return false;
    }
    return true;
}

bool checkFinite(const RawMesh& raw, Report& report, const std::string& file) {
    const size_t k = static_cast<size_t>(raw.influencesPerVertex);
    for (size_t v = 0; v < raw.positions.size(); ++v) {
        bool ok =
            finite3(raw.positions[v]) && std::isfinite(raw.uvs[v].x) && std::isfinite(raw.uvs[v].y);
        for (size_t s = v * k; s < (v + 1) * k; ++s)
            ok = ok && std::isfinite(raw.influences[s].weight) && finite3(raw.influences[s].local);
        if (!ok) {
            report.error(file, 0, "vertex " + std::to_string(v) + ": a number is not finite");
            return false;
        }
    }
    return true;
}

// Per-vertex influence rules (internal::checkVertexSlots), fixing in place.
bool checkInfluences(RawMesh& raw, int jointCount, int& jointCountUsed, Report& report,
                     const std::string& file) {
    const size_t k = static_cast<size_t>(raw.influencesPerVertex);
    const int limit = jointCount > 0 ? jointCount : kMaxJoints;
    std::int64_t joints[kMaxInfluences];
    float weights[kMaxInfluences];
    int renormalised = 0, padding = 0;
    std::string error;
    for (size_t v = 0; v < raw.positions.size(); ++v) {
        Influence* slots = raw.influences.data() + v * k;
        for (size_t s = 0; s < k; ++s) {
            joints[s] = slots[s].joint;
            weights[s] = slots[s].weight;
        }
        internal::VertexFixes fixes;
        if (!internal::checkVertexSlots(static_cast<int>(v), {joints, k}, {weights, k}, limit,
                                        error, fixes)) {
            report.error(file, 0, error);
            return false;
        }
        renormalised += fixes.renormalised;
        padding += fixes.paddingReset;
        for (size_t s = 0; s < k; ++s) {
            slots[s].joint = static_cast<std::uint32_t>(joints[s]);
            slots[s].weight = weights[s];
            if (weights[s] > 0.0f && int(joints[s]) + 1 > jointCountUsed)
                jointCountUsed = int(joints[s]) + 1;
        }
    }
    if (renormalised > 0)
        report.warning(file, 0,
                       "weights of " + std::to_string(renormalised) +
                           " vertices did not sum to 1 and were renormalised");
    if (padding > 0)
        report.warning(file, 0,
                       std::to_string(padding) +
                           " vertices have zero-weight influences with a joint outside 0.." +
                           std::to_string(limit - 1) + ", reset to joint 0");
    return true;
}

bool checkFaces(const RawMesh& raw, Report& report, const std::string& file) {
    size_t at = 0;
    const std::uint32_t v = static_cast<std::uint32_t>(raw.positions.size());
    for (size_t f = 0; f < raw.faceSizes.size(); ++f) {
        const std::uint32_t n = raw.faceSizes[f];
        if (n < 3) {
            report.error(file, 0,
                         "face " + std::to_string(f) + ": " + std::to_string(n) +
                             " vertices, a face needs at least 3");
            return false;
        }
        for (std::uint32_t i = 0; i < n; ++i, ++at) {
            if (raw.faceIndices[at] >= v) {
                report.error(file, 0,
                             "face " + std::to_string(f) + ": vertex index " +
                                 std::to_string(raw.faceIndices[at]) + " outside 0.." +
                                 std::to_string(static_cast<long long>(v) - 1));
                return false;
            }
        }
    }
    return true;
}

}  // namespace

std::optional<SkinnedMesh> buildMesh(RawMesh raw, int jointCount, Report& report,
                                     const std::string& file) {
    int used = 0;
    if (!checkSizes(raw, report, file) || !checkFinite(raw, report, file) ||
        !checkInfluences(raw, jointCount, used, report, file) || !checkFaces(raw, report, file))
        return std::nullopt;

    SkinnedMesh m;
    m.m_influencesPerVertex = raw.influencesPerVertex;
    m.m_jointCountUsed = used;
    m.m_faceOffsets.reserve(raw.faceSizes.size() + 1);
    m.m_faceOffsets.push_back(0);
    size_t triangleCount = 0;
    for (std::uint32_t n : raw.faceSizes) {
        m.m_faceOffsets.push_back(m.m_faceOffsets.back() + n);
        triangleCount += n - 2;
    }
    // Fan triangulation (v0, vi, vi+1) keeps the polygon's winding.
    m.m_triangles.reserve(triangleCount * 3);
    m.m_normals.assign(raw.positions.size(), glm::vec3(0.0f));
    for (size_t f = 0; f < raw.faceSizes.size(); ++f) {
        const std::uint32_t* idx = raw.faceIndices.data() + m.m_faceOffsets[f];
        const std::uint32_t n = raw.faceSizes[f];
        const glm::vec3 p0 = raw.positions[idx[0]];
        glm::vec3 area(0.0f);
        for (std::uint32_t i = 1; i + 1 < n; ++i) {
            m.m_triangles.insert(m.m_triangles.end(), {idx[0], idx[i], idx[i + 1]});
            area += glm::cross(raw.positions[idx[i]] - p0, raw.positions[idx[i + 1]] - p0);
        }
        for (std::uint32_t i = 0; i < n; ++i) m.m_normals[idx[i]] += area;
    }
    for (glm::vec3& nrm : m.m_normals) {
        const float len = glm::length(nrm);
        // Isolated or degenerate vertices (and overflowing sums) get a fixed +Y.
        nrm = (len > 0.0f && std::isfinite(len)) ? nrm / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    if (!raw.positions.empty()) {
        m.m_boundsMin = m.m_boundsMax = raw.positions.front();
        for (const glm::vec3& p : raw.positions) {
            m.m_boundsMin = glm::min(m.m_boundsMin, p);
            m.m_boundsMax = glm::max(m.m_boundsMax, p);
        }
    }
    m.m_positions = std::move(raw.positions);
    m.m_uvs = std::move(raw.uvs);
    m.m_influences = std::move(raw.influences);
    m.m_faceSizes = std::move(raw.faceSizes);
    m.m_faceIndices = std::move(raw.faceIndices);
    return m;
}

std::span<const Influence> SkinnedMesh::influences(int vertex) const {
    SKIN_ASSERT(vertex >= 0 && vertex < vertexCount(),
                "core::SkinnedMesh::influences(): vertex out of range");
    return std::span<const Influence>(m_influences)
        .subspan(static_cast<size_t>(vertex) * static_cast<size_t>(m_influencesPerVertex),
                 static_cast<size_t>(m_influencesPerVertex));
}

int SkinnedMesh::dominantSlot(int vertex) const {
    const std::span<const Influence> slots = influences(vertex);
    int best = 0;
    for (size_t k = 1; k < slots.size(); ++k)
        if (slots[k].weight > slots[static_cast<size_t>(best)].weight) best = static_cast<int>(k);
    return best;
}

float SkinnedMesh::size() const {
    return glm::length(m_boundsMax - m_boundsMin);
}

RawMesh SkinnedMesh::toRaw() const {
    RawMesh raw;
    raw.positions = m_positions;
    raw.uvs = m_uvs;
    raw.influencesPerVertex = m_influencesPerVertex;
    raw.influences = m_influences;
    raw.faceSizes = m_faceSizes;
    raw.faceIndices = m_faceIndices;
    return raw;
}

}  // namespace core
