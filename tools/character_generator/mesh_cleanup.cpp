// Mesh clean-up: components, checks, simplification (the link-condition quadric edge
// collapse of edge_collapse.h, Garland & Heckbert 1997) and meshoptimizer's vertex-cache
// ordering.
#include "mesh_cleanup.h"

#include "edge_collapse.h"

#include <meshoptimizer.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numeric>
#include <utility>

namespace chargen {
namespace {

using glm::dvec3;

struct Adjacency {
    std::vector<std::uint32_t> offsets;    // vertexCount + 1
    std::vector<std::uint32_t> triangles;  // triangle ids around each vertex
};

Adjacency vertexTriangles(const TriMesh& m) {
    Adjacency a;
    a.offsets.assign(m.positions.size() + 1, 0);
    for (std::uint32_t v : m.indices) ++a.offsets[v + 1];
    for (size_t i = 1; i < a.offsets.size(); ++i) a.offsets[i] += a.offsets[i - 1];
    a.triangles.resize(m.indices.size());
    std::vector<std::uint32_t> fill(a.offsets.begin(), a.offsets.end() - 1);
    for (size_t i = 0; i < m.indices.size(); ++i)
        a.triangles[fill[m.indices[i]]++] = static_cast<std::uint32_t>(i / 3);
    return a;
}

dvec3 triNormal(const TriMesh& m, std::uint32_t t, const std::vector<dvec3>& pos) {
    const dvec3& a = pos[m.indices[3 * t]];
    const dvec3& b = pos[m.indices[3 * t + 1]];
    const dvec3& c = pos[m.indices[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

// Drops vertices no triangle uses, keeping the order of the rest.
void compact(TriMesh& m) {
    std::vector<std::uint32_t> remap(m.positions.size(), ~0u);
    std::vector<dvec3> kept;
    for (std::uint32_t& v : m.indices) {
        if (remap[v] == ~0u) {
            remap[v] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(m.positions[v]);
        }
        v = remap[v];
    }
    m.positions = std::move(kept);
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

std::vector<std::uint32_t> componentOf(const TriMesh& m) {
    std::vector<std::uint32_t> parent(m.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const std::uint32_t a = findRoot(parent, m.indices[t]);
        const std::uint32_t b = findRoot(parent, m.indices[t + 1]);
        const std::uint32_t c = findRoot(parent, m.indices[t + 2]);
        parent[b] = a;
        parent[findRoot(parent, c)] = a;
    }
    for (std::uint32_t v = 0; v < parent.size(); ++v) parent[v] = findRoot(parent, v);
    return parent;
}

// Vertex-cache order for the triangles, then vertices in first-use order.
void finishOrder(TriMesh& m) {
    meshopt_optimizeVertexCache(m.indices.data(), m.indices.data(), m.indices.size(),
                                m.positions.size());
    compact(m);
}

// Edge-length term of the collapse cost (see edge_collapse.h): keeps flat parts evenly
// tessellated so joints have vertices to bend with.
constexpr double kLengthWeight = 0.02;

}  // namespace

std::string MeshCheck::text() const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "boundary edges %d, non-manifold edges %d, non-manifold vertices %d, "
                  "degenerate triangles %d, components %d, Euler characteristic %d",
                  boundaryEdges, nonManifoldEdges, nonManifoldVertices, degenerateTriangles,
                  components, eulerCharacteristic);
    return buf;
}

MeshCheck checkMesh(const TriMesh& m) {
    MeshCheck c;
    const size_t triCount = m.indices.size() / 3;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    edges.reserve(m.indices.size());
    for (size_t t = 0; t < triCount; ++t) {
        const std::uint32_t* f = &m.indices[3 * t];
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
            ++c.degenerateTriangles;
            continue;
        }
        const dvec3 n = glm::cross(m.positions[f[1]] - m.positions[f[0]],
                                   m.positions[f[2]] - m.positions[f[0]]);
        if (0.5 * glm::length(n) < 1e-12) ++c.degenerateTriangles;
        for (int e = 0; e < 3; ++e) edges.emplace_back(f[e], f[(e + 1) % 3]);
    }
    std::sort(edges.begin(), edges.end());
    for (size_t i = 0; i < edges.size(); ++i) {
        if (i + 1 < edges.size() && edges[i] == edges[i + 1]) ++c.nonManifoldEdges;
        const auto rev = std::make_pair(edges[i].second, edges[i].first);
        if (!std::binary_search(edges.begin(), edges.end(), rev)) ++c.boundaryEdges;
    }
    // Vertex fans: following "next" around each vertex must give one cycle.
    const Adjacency adj = vertexTriangles(m);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> link;
    for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
        link.clear();
        for (std::uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
            const std::uint32_t* f = &m.indices[3 * adj.triangles[k]];
            const int at = f[0] == v ? 0 : (f[1] == v ? 1 : 2);
            link.emplace_back(f[(at + 1) % 3], f[(at + 2) % 3]);
        }
        if (link.empty()) continue;
        std::sort(link.begin(), link.end());
        size_t steps = 0;
        std::uint32_t cur = link.front().first;
        bool broken = false;
        do {
            auto it = std::lower_bound(link.begin(), link.end(), std::make_pair(cur, 0u));
            if (it == link.end() || it->first != cur) {
                broken = true;
                break;
            }
            cur = it->second;
            ++steps;
        } while (cur != link.front().first && steps <= link.size());
        if (broken || steps != link.size()) ++c.nonManifoldVertices;
    }
    const std::vector<std::uint32_t> comp = componentOf(m);
    std::vector<std::uint32_t> roots;
    std::vector<bool> used(m.positions.size(), false);
    for (std::uint32_t v : m.indices) used[v] = true;
    size_t usedCount = 0;
    for (std::uint32_t v = 0; v < comp.size(); ++v)
        if (used[v]) {
            ++usedCount;
            if (comp[v] == v) ++c.components;
        }
    c.eulerCharacteristic = static_cast<int>(usedCount) - static_cast<int>(edges.size() / 2) +
                            static_cast<int>(triCount);
    return c;
}

void keepLargestComponent(TriMesh& m) {
    const std::vector<std::uint32_t> comp = componentOf(m);
    std::vector<std::uint32_t> count(m.positions.size(), 0);
    for (size_t t = 0; t < m.indices.size(); t += 3) ++count[comp[m.indices[t]]];
    const std::uint32_t best =
        static_cast<std::uint32_t>(std::max_element(count.begin(), count.end()) - count.begin());
    std::vector<std::uint32_t> kept;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        if (comp[m.indices[t]] == best)
            kept.insert(kept.end(), {m.indices[t], m.indices[t + 1], m.indices[t + 2]});
    m.indices = std::move(kept);
    compact(m);
}

bool simplify(TriMesh& mesh, int targetVertices, std::string& log) {
    // Not meshopt_simplify: 0.18 does not test the link condition and leaves hundreds of
    // non-manifold edges on this mesh (docs/character.md), so its result was never usable.
    char line[400];
    TriMesh candidate = mesh;
    collapseEdges(candidate, targetVertices, kLengthWeight);
    const MeshCheck check = checkMesh(candidate);
    std::snprintf(line, sizeof line,
                  "link-condition edge collapse: %zu vertices, %zu triangles; %s\n",
                  candidate.positions.size(), candidate.indices.size() / 3, check.text().c_str());
    log += line;
    if (!check.ok()) return false;
    mesh = std::move(candidate);
    finishOrder(mesh);
    return true;
}

namespace {

// Whether every triangle around v, with v at p, faces along the field's gradient.
bool facesOutward(const TriMesh& mesh, const Adjacency& adj, std::vector<dvec3>& pos,
                  std::uint32_t v, const dvec3& p, const Body& body) {
    // Every primitive that matters within 3 cm of the vertex (triangles are ~1 cm).
    thread_local std::vector<int> cand;
    body.candidatesNear(p, 0.03, cand);
    const dvec3 old = pos[v];
    pos[v] = p;
    bool ok = true;
    for (std::uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1] && ok; ++k) {
        const std::uint32_t t = adj.triangles[k];
        const dvec3 n = triNormal(mesh, t, pos);
        const double len = glm::length(n);
        dvec3 c(0.0);
        for (int i = 0; i < 3; ++i) c += pos[mesh.indices[3 * t + i]];
        if (len < 1e-11 || glm::dot(n, body.gradient(c / 3.0, cand)) < 0.3 * len) ok = false;
    }
    pos[v] = old;
    return ok;
}

dvec3 newtonProject(const Body& body, dvec3 p) {
    thread_local std::vector<int> cand;
    body.candidatesNear(p, 0.01, cand);
    for (int it = 0; it < 4; ++it) {
        const double f = body.field(p, cand);
        if (std::abs(f) < 1e-7) break;
        p -= body.gradient(p, cand) * f;
    }
    return p;
}

}  // namespace

int countFolds(const TriMesh& mesh, const Body& body) {
    int folds = 0;
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const dvec3 n = triNormal(mesh, static_cast<std::uint32_t>(t), mesh.positions);
        dvec3 c(0.0);
        for (int i = 0; i < 3; ++i) c += mesh.positions[mesh.indices[3 * t + i]];
        if (glm::dot(n, body.gradient(c / 3.0)) < 0.3 * glm::length(n)) ++folds;
    }
    return folds;
}

void projectToSurface(TriMesh& mesh, const Body& body) {
    const Adjacency adj = vertexTriangles(mesh);
    std::vector<dvec3>& pos = mesh.positions;
    for (std::uint32_t v = 0; v < pos.size(); ++v) {
        const dvec3 p = newtonProject(body, pos[v]);
        if (glm::length(p - pos[v]) > 0.004) continue;  // far jump: keep the vertex
        if (facesOutward(mesh, adj, pos, v, p, body)) pos[v] = p;
    }
}

void relax(TriMesh& mesh, const Body& body, int iterations) {
    const Adjacency adj = vertexTriangles(mesh);
    std::vector<dvec3>& pos = mesh.positions;
    // Gauss-Seidel in vertex order: each move is checked against its neighbours' current
    // positions, so an accepted move never folds a triangle.
    for (int iter = 0; iter < iterations; ++iter) {
        for (std::uint32_t v = 0; v < pos.size(); ++v) {
            dvec3 centroid(0.0), normal(0.0);
            double weight = 0.0;
            for (std::uint32_t k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k) {
                const std::uint32_t t = adj.triangles[k];
                const dvec3 n = triNormal(mesh, t, pos);
                const double area = 0.5 * glm::length(n);
                normal += n;
                dvec3 c(0.0);
                for (int i = 0; i < 3; ++i) c += pos[mesh.indices[3 * t + i]];
                centroid += area * c / 3.0;
                weight += area;
            }
            if (weight <= 0.0 || glm::length(normal) <= 0.0) continue;
            normal = glm::normalize(normal);
            dvec3 d = centroid / weight - pos[v];
            d -= glm::dot(d, normal) * normal;
            const dvec3 p = newtonProject(body, pos[v] + 0.5 * d);
            if (glm::length(p - pos[v]) > 0.004) continue;
            if (facesOutward(mesh, adj, pos, v, p, body)) pos[v] = p;
        }
    }
}

}  // namespace chargen
