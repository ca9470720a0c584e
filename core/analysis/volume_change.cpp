// Local volume change against the bind shape (see volume_change.h). The candy-wrapper
// collapse it detects: L. Kavan, S. Collins, J. Zara, C. O'Sullivan, "Geometric skinning
// with approximate dual quaternion blending", ACM TOG 27(4), 2008.

#include "core/analysis/volume_change.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "core/assert.h"

namespace core {

namespace {

constexpr int kMinZoneVertices = 8;
constexpr double kMinZoneVolume = 1e-12;  // m^3
// A band's bind volume against the cube of its bind diagonal: a limb band (radius r,
// length ~2r) reads ~0.2; a flat strip (an ear, a fin) ~0, where the figure means nothing.
constexpr double kMinBandSolidity = 0.01;
const double kCollapsedRatio = std::exp2(double(kCollapsedLogRatio));

// Compressed rows: the items of row i are items[offsets[i] .. offsets[i + 1]).
struct Rows {
    std::vector<std::uint32_t> offsets{0};
    std::vector<std::uint32_t> items;

    std::span<const std::uint32_t> row(std::size_t i) const {
        return std::span<const std::uint32_t>(items).subspan(offsets[i],
                                                             offsets[i + 1] - offsets[i]);
    }
    void endRow() { offsets.push_back(std::uint32_t(items.size())); }
    void truncate(std::size_t rows) {
        items.resize(offsets[rows]);
        offsets.resize(rows + 1);
    }
    template <class Range>
    void addRow(const Range& range) {
        items.insert(items.end(), range.begin(), range.end());
        endRow();
    }
};

glm::dvec3 at(std::span<const glm::vec3> p, std::uint32_t i) {
    return glm::dvec3(p[i]);
}

double tetVolume(const glm::dvec3& c, const glm::dvec3& a, const glm::dvec3& b,
                 const glm::dvec3& d) {
    return glm::dot(a - c, glm::cross(b - c, d - c)) / 6.0;
}

glm::dvec3 mean(std::span<const glm::vec3> p, std::span<const std::uint32_t> vertices) {
    glm::dvec3 sum(0.0);
    for (std::uint32_t v : vertices) sum += at(p, v);
    return sum / double(vertices.size());
}

// The meter's tables (VolumeMeter::Data derives from it, so that the build steps below
// can take it by name).
struct MeterData {
    int vertexCount = 0;
    std::vector<std::uint32_t> triangles;  // 3 per triangle
    Rows rings;                            // per vertex: the triangles sharing it
    std::vector<double> bindRingArea;      // per vertex
    std::vector<BlendZone> zones;
    Rows zoneVertices;             // per zone
    Rows zoneTriangles;            // per zone: triangles with all 3 vertices in it
    std::vector<double> zoneSign;  // +1, or -1 where the winding makes V_bind < 0

    double triangleArea(std::span<const glm::vec3> p, std::uint32_t t) const {
        const glm::dvec3 a = at(p, triangles[3 * t]);
        return 0.5 * glm::length(glm::cross(at(p, triangles[3 * t + 1]) - a,
                                            at(p, triangles[3 * t + 2]) - a));
    }
    double ringArea(std::span<const glm::vec3> p, std::size_t v) const {
        double area = 0.0;
        for (std::uint32_t t : rings.row(v)) area += triangleArea(p, t);
        return area;
    }
    // The signed volume of zone z: tetrahedra from the zone's centroid to its triangles, in
    // winding order. For a band around a limb that is the band's solid less the two cones
    // over its open ends (2/3 of a cylinder's volume): it scales like the solid under
    // rigid motion, uniform scale and a ring shrinking towards the axis.
    double zoneVolume(std::span<const glm::vec3> p, std::size_t z) const {
        const glm::dvec3 c = mean(p, zoneVertices.row(z));
        double volume = 0.0;
        for (std::uint32_t t : zoneTriangles.row(z))
            volume += tetVolume(c, at(p, triangles[3 * t]), at(p, triangles[3 * t + 1]),
                                at(p, triangles[3 * t + 2]));
        return volume;
    }
};

using Data = MeterData;

void buildRings(const SkinnedMesh& mesh, Data& d) {
    d.triangles.assign(mesh.triangles().begin(), mesh.triangles().end());
    const std::size_t vertexCount = std::size_t(mesh.vertexCount());
    std::vector<std::vector<std::uint32_t>> rings(vertexCount);
    for (std::uint32_t t = 0; 3 * t < d.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::vector<std::uint32_t>& ring = rings[d.triangles[3 * t + std::uint32_t(k)]];
            // A degenerate polygon may name a vertex twice: its triangle counts once.
            if (ring.empty() || ring.back() != t) ring.push_back(t);
        }
    d.bindRingArea.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        d.rings.addRow(rings[v]);
        d.bindRingArea[v] = d.ringArea(mesh.positions(), v);
    }
}

// Per vertex (in a triangle), the joint pairs (a < b) whose weights are both
// >= kBlendZoneMinWeight, as keys a * 2^32 + b, ascending.
std::vector<std::vector<std::uint64_t>> vertexPairs(const SkinnedMesh& mesh, const Data& d) {
    std::vector<std::vector<std::uint64_t>> pairs(std::size_t(mesh.vertexCount()));
    std::vector<std::uint32_t> joints;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        if (d.rings.row(std::size_t(v)).empty()) continue;
        joints.clear();
        for (const Influence& in : mesh.influences(v))
            if (in.weight >= kBlendZoneMinWeight) joints.push_back(in.joint);
        std::sort(joints.begin(), joints.end());
        std::vector<std::uint64_t>& out = pairs[std::size_t(v)];
        for (std::size_t i = 0; i < joints.size(); ++i)
            for (std::size_t k = i + 1; k < joints.size(); ++k)
                out.push_back((std::uint64_t(joints[i]) << 32) | joints[k]);
        std::sort(out.begin(), out.end());
    }
    return pairs;
}

bool hasPair(const std::vector<std::uint64_t>& pairs, std::uint64_t key) {
    return std::binary_search(pairs.begin(), pairs.end(), key);
}

// The candidate zones (every pair found), their vertices and triangles.
struct Candidates {
    std::map<std::uint64_t, std::vector<std::uint32_t>> vertices;
    std::map<std::uint64_t, std::vector<std::uint32_t>> triangles;
};

Candidates collectZones(const std::vector<std::vector<std::uint64_t>>& pairs, const Data& d) {
    Candidates c;
    for (std::uint32_t v = 0; v < pairs.size(); ++v)
        for (std::uint64_t key : pairs[v]) c.vertices[key].push_back(v);
    for (std::uint32_t t = 0; 3 * t < d.triangles.size(); ++t) {
        const std::uint32_t* tri = &d.triangles[3 * t];
        for (std::uint64_t key : pairs[tri[0]])
            if (hasPair(pairs[tri[1]], key) && hasPair(pairs[tri[2]], key))
                c.triangles[key].push_back(t);
    }
    return c;
}

// Number of loops the zone's open edges form (edges used by one zone triangle only, joined
// at shared vertices): 2 for a band around a limb, 1 for a cup, 0 for a closed zone.
int openEdgeLoops(const Data& d, const std::vector<std::uint32_t>& tris) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::uint32_t t : tris)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = d.triangles[3 * t + std::uint32_t(k)];
            std::uint32_t b = d.triangles[3 * t + std::uint32_t((k + 1) % 3)];
            if (a > b) std::swap(a, b);
            if (a != b) ++uses[{a, b}];
        }
    // Union-find over the open edges' vertices.
    std::map<std::uint32_t, std::uint32_t> parent;
    const auto find = [&](std::uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& [edge, count] : uses)
        if (count == 1)
            for (std::uint32_t v : {edge.first, edge.second}) parent.try_emplace(v, v);
    for (const auto& [edge, count] : uses)
        if (count == 1) parent[find(edge.first)] = find(edge.second);
    int loops = 0;
    for (const auto& [v, p] : parent)
        if (v == p) ++loops;
    return loops;
}

// Whether a zone is a band solid enough to measure a collapse on (BlendZone::band).
bool isBand(const SkinnedMesh& mesh, const Data& d, const std::vector<std::uint32_t>& vertices,
            const std::vector<std::uint32_t>& tris, double bindVolume) {
    if (openEdgeLoops(d, tris) != 2) return false;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (std::uint32_t v : vertices) {
        lo = glm::min(lo, at(mesh.positions(), v));
        hi = glm::max(hi, at(mesh.positions(), v));
    }
    const double diagonal = glm::length(hi - lo);
    return bindVolume >= kMinBandSolidity * diagonal * diagonal * diagonal;
}

// Adds one candidate zone, unless its bind volume is too small to measure against.
void addZone(const SkinnedMesh& mesh, std::uint64_t key, const std::vector<std::uint32_t>& vertices,
             const std::vector<std::uint32_t>& tris, Data& d) {
    const std::size_t z = d.zones.size();
    d.zoneVertices.addRow(vertices);
    d.zoneTriangles.addRow(tris);
    const double volume = d.zoneVolume(mesh.positions(), z);
    if (std::abs(volume) < kMinZoneVolume || !std::isfinite(volume)) {
        d.zoneVertices.truncate(z);
        d.zoneTriangles.truncate(z);
        return;
    }
    // The sign follows the triangles' winding: an inward-wound zone is flipped once here,
    // so that a loss is a loss whichever way the mesh was wound.
    d.zoneSign.push_back(volume < 0.0 ? -1.0 : 1.0);
    d.zones.push_back(BlendZone{int(key >> 32), int(key & 0xffffffffu), int(vertices.size()),
                                std::abs(volume),
                                isBand(mesh, d, vertices, tris, std::abs(volume))});
}

void buildZones(const SkinnedMesh& mesh, Data& d) {
    Candidates c = collectZones(vertexPairs(mesh, d), d);
    for (const auto& [key, vertices] : c.vertices)
        if (int(vertices.size()) >= kMinZoneVertices)
            addZone(mesh, key, vertices, c.triangles[key], d);
}

}  // namespace

struct VolumeMeter::Data : MeterData {};

VolumeMeter::VolumeMeter(const Character& character) {
    auto data = std::make_shared<Data>();
    data->vertexCount = character.mesh.vertexCount();
    buildRings(character.mesh, *data);
    buildZones(character.mesh, *data);
    m_data = std::move(data);
}

int VolumeMeter::vertexCount() const {
    return m_data ? m_data->vertexCount : 0;
}

std::span<const BlendZone> VolumeMeter::zones() const {
    return m_data ? std::span<const BlendZone>(m_data->zones) : std::span<const BlendZone>();
}

void VolumeMeter::measureVertices(std::span<const glm::vec3> deformed,
                                  std::span<float> logRatio) const {
    SKIN_ASSERT(deformed.size() == std::size_t(vertexCount()) &&
                    logRatio.size() == std::size_t(vertexCount()),
                "core::VolumeMeter::measureVertices(): sizes differ from the vertex count");
    for (std::size_t v = 0; v < logRatio.size(); ++v) {
        const double bind = m_data->bindRingArea[v];
        if (!(bind > 0.0)) {
            logRatio[v] = 0.0f;
            continue;
        }
        const double ratio = m_data->ringArea(deformed, v) / bind;
        // Also catches a NaN from non-finite positions: no area to speak of.
        logRatio[v] = ratio > kCollapsedRatio ? float(std::log2(ratio)) : kCollapsedLogRatio;
    }
}

void VolumeMeter::measureZones(std::span<const glm::vec3> deformed, std::span<double> loss) const {
    SKIN_ASSERT(deformed.size() == std::size_t(vertexCount()) && loss.size() == zones().size(),
                "core::VolumeMeter::measureZones(): sizes differ from the vertex or zone count");
    for (std::size_t z = 0; z < loss.size(); ++z) {
        const double volume = m_data->zoneSign[z] * m_data->zoneVolume(deformed, z);
        loss[z] = 1.0 - volume / m_data->zones[z].bindVolume;
    }
}

}  // namespace core
