// Quadric error metric edge collapse with link-condition and flip checks.
// M. Garland, P. Heckbert, "Surface simplification using quadric error metrics", SIGGRAPH 1997.
// T. Dey, H. Edelsbrunner, S. Guha, D. Nekhayev, "Topology preserving edge contraction", 1999.
#include "edge_collapse.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <thread>

namespace chargen {
namespace {

using glm::dvec3;

struct Quadric {
    // Symmetric 4x4: xx xy xz xw yy yz yw zz zw ww, plus the area it was built from.
    double q[10] = {};
    double area = 0.0;

    void addPlane(const dvec3& n, double d, double w) {
        const double p[4] = {n.x, n.y, n.z, d};
        int k = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = i; j < 4; ++j) q[k++] += w * p[i] * p[j];
        area += w;
    }
    Quadric operator+(const Quadric& o) const {
        Quadric r;
        for (int i = 0; i < 10; ++i) r.q[i] = q[i] + o.q[i];
        r.area = area + o.area;
        return r;
    }
    double error(const dvec3& p) const {
        const double x = p.x, y = p.y, z = p.z;
        const double e = q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x +
                         q[4] * y * y + 2 * q[5] * y * z + 2 * q[6] * y + q[7] * z * z +
                         2 * q[8] * z + q[9];
        return std::max(e, 0.0) / std::max(area, 1e-30);
    }
    // The minimiser when the 3x3 part is well conditioned.
    bool optimum(dvec3& out) const {
        const glm::dmat3 a(q[0], q[1], q[2], q[1], q[4], q[5], q[2], q[5], q[7]);
        const double det = glm::determinant(a);
        const double scale = q[0] + q[4] + q[7];
        if (std::abs(det) < 1e-9 * scale * scale * scale || scale <= 0.0) return false;
        out = glm::inverse(a) * dvec3(-q[3], -q[6], -q[8]);
        return true;
    }
};

struct Candidate {
    double cost;
    std::uint32_t vertex, other, unusedA, unusedB;
};

class Collapser {
public:
    Collapser(TriMesh& mesh, double lengthWeight) : m(mesh), lambda(lengthWeight) {
        const size_t nv = m.positions.size(), nt = m.indices.size() / 3;
        quadrics.resize(nv);
        vtris.resize(nv);
        alive.assign(nt, true);
        removed.assign(nv, false);
        for (size_t t = 0; t < nt; ++t) {
            const std::uint32_t* f = &m.indices[3 * t];
            dvec3 n = glm::cross(m.positions[f[1]] - m.positions[f[0]],
                                 m.positions[f[2]] - m.positions[f[0]]);
            const double len = glm::length(n);
            if (len > 0.0) {
                n /= len;
                for (int k = 0; k < 3; ++k)
                    quadrics[f[k]].addPlane(n, -glm::dot(n, m.positions[f[0]]), 0.5 * len);
            }
            for (int k = 0; k < 3; ++k) vtris[f[k]].push_back(static_cast<std::uint32_t>(t));
        }
        remaining = nv;
    }

    // Passes over all edges sorted by cost; in each pass an edge is collapsed only when no
    // collapse has touched its neighbourhood yet (so its cost is still exact), and only the
    // cheaper half of the edges is tried. Sorting once per pass is far more cache-friendly
    // than a global priority queue over millions of edges.
    // Collapses the edges shorter than `length` (sub-millimetre leftovers of the marching
    // tetrahedra slivers), checking only the link condition and the orientation of the new
    // triangles: such an edge moves nothing visibly, and its old triangles' shape says
    // nothing useful.
    void removeShortEdges(double length) {
        relaxedChecks = true;
        for (int pass = 0; pass < 20; ++pass) {
            std::vector<std::pair<double, std::pair<std::uint32_t, std::uint32_t>>> shortEdges;
            for (size_t t = 0; t < alive.size(); ++t) {
                if (!alive[t]) continue;
                const std::uint32_t* f = &m.indices[3 * t];
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t u = f[k], w = f[(k + 1) % 3];
                    const double len = glm::length(m.positions[u] - m.positions[w]);
                    if (u < w && len < length) shortEdges.push_back({len, {u, w}});
                }
            }
            std::sort(shortEdges.begin(), shortEdges.end());
            std::vector<unsigned char> locked(m.positions.size(), 0);
            size_t collapsed = 0;
            for (const auto& [len, e] : shortEdges) {
                const auto [u, w] = e;
                if (locked[u] || locked[w]) continue;
                const dvec3 p = 0.5 * (m.positions[u] + m.positions[w]);
                if (!valid(u, w, p)) continue;
                collapse(u, w, p);
                ++collapsed;
                locked[u] = locked[w] = 1;
                for (std::uint32_t n : scratchB) locked[n] = 1;
            }
            if (collapsed == 0) break;
        }
        relaxedChecks = false;
    }

    void run(size_t target) {
        std::vector<Candidate> edges;
        std::vector<unsigned char> locked(m.positions.size());
        for (int pass = 0; pass < 200 && remaining > target; ++pass) {
            edges.clear();
            for (size_t t = 0; t < alive.size(); ++t) {
                if (!alive[t]) continue;
                const std::uint32_t* f = &m.indices[3 * t];
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t u = f[k], w = f[(k + 1) % 3];
                    if (u < w) edges.push_back({0.0, u, w, 0, 0});  // each edge once (closed mesh)
                }
            }
            // Costs in parallel (each edge independent; the result does not depend on it).
            const unsigned workers =
                std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
            std::vector<std::thread> pool;
            for (unsigned k = 0; k < workers; ++k)
                pool.emplace_back([&, k] {
                    for (size_t i = k; i < edges.size(); i += workers)
                        edges[i].cost = cost(edges[i].vertex, edges[i].other);
                });
            for (std::thread& th : pool) th.join();
            std::sort(edges.begin(), edges.end(), [](const Candidate& x, const Candidate& y) {
                if (x.cost != y.cost) return x.cost < y.cost;
                if (x.vertex != y.vertex) return x.vertex < y.vertex;
                return x.other < y.other;
            });
            std::fill(locked.begin(), locked.end(), 0);
            const size_t tries = std::max<size_t>(edges.size() / 2, 1);
            size_t collapsed = 0;
            for (size_t i = 0; i < tries && remaining > target; ++i) {
                const std::uint32_t u = edges[i].vertex, w = edges[i].other;
                if (locked[u] || locked[w]) continue;
                dvec3 p;
                placement(u, w, p);
                if (!valid(u, w, p)) continue;
                collapse(u, w, p);
                ++collapsed;
                locked[u] = locked[w] = 1;
                for (std::uint32_t n : scratchB) locked[n] = 1;
            }
            if (collapsed == 0) break;
        }
    }

private:
    TriMesh& m;
    double lambda;
    std::vector<Quadric> quadrics;
    std::vector<std::vector<std::uint32_t>> vtris;
    std::vector<bool> alive;
    std::vector<bool> removed;
    size_t remaining = 0;
    bool relaxedChecks = false;
    std::vector<std::uint32_t> scratchA, scratchB;

    void neighbours(std::uint32_t v, std::vector<std::uint32_t>& out) const {
        out.clear();
        for (std::uint32_t t : vtris[v])
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t w = m.indices[3 * t + k];
                if (w != v) out.push_back(w);
            }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }

    bool placement(std::uint32_t u, std::uint32_t w, dvec3& p) const {
        const Quadric q = quadrics[u] + quadrics[w];
        const dvec3 a = m.positions[u], b = m.positions[w];
        const dvec3 mid = 0.5 * (a + b);
        dvec3 best = mid;
        double bestErr = q.error(mid);
        dvec3 opt;
        if (q.optimum(opt) && glm::length(opt - mid) <= 0.5 * glm::length(b - a)) {
            const double e = q.error(opt);
            if (e < bestErr) best = opt, bestErr = e;
        }
        for (const dvec3& c : {a, b}) {
            const double e = q.error(c);
            if (e < bestErr) best = c, bestErr = e;
        }
        p = best;
        return true;
    }

    double cost(std::uint32_t u, std::uint32_t w) const {
        dvec3 p;
        placement(u, w, p);
        const double len2 =
            glm::dot(m.positions[u] - m.positions[w], m.positions[u] - m.positions[w]);
        return (quadrics[u] + quadrics[w]).error(p) + lambda * len2;
    }

    static double longestSquared(const dvec3 t[3]) {
        return std::max({glm::dot(t[1] - t[0], t[1] - t[0]), glm::dot(t[2] - t[1], t[2] - t[1]),
                         glm::dot(t[0] - t[2], t[0] - t[2]), 1e-30});
    }

    // Link condition (exactly two shared neighbours), and no triangle around either end
    // flips or becomes a sliver when the pair moves to p.
    bool valid(std::uint32_t u, std::uint32_t w, const dvec3& p) {
        neighbours(u, scratchA);
        neighbours(w, scratchB);
        if (scratchA.size() + scratchB.size() < 8) return false;  // would leave a tetrahedron
        size_t shared = 0;
        std::uint32_t common[2] = {0, 0};
        for (size_t i = 0, j = 0; i < scratchA.size() && j < scratchB.size();) {
            if (scratchA[i] < scratchB[j])
                ++i;
            else if (scratchA[i] > scratchB[j])
                ++j;
            else {
                if (shared < 2) common[shared] = scratchA[i];
                ++shared, ++i, ++j;
            }
        }
        if (shared != 2) return false;
        // Each shared neighbour loses an edge; valence 2 would make back-to-back triangles.
        for (std::uint32_t s : common)
            if (vtris[s].size() <= 3) return false;
        // Quality: twice the area over the longest edge squared (0.87 equilateral, 0 sliver).
        // The worst triangle around the pair may not get worse than it was, unless it stays
        // above 0.05; flips are never allowed.
        double oldWorst = 1.0, newWorst = 1.0;
        // The pair's surface normal (area-weighted, over both fans before the collapse):
        // every new triangle must face the same way, which also catches flips of triangles
        // that were slivers before (their own normals mean little).
        dvec3 fan(0.0);
        for (std::uint32_t end : {u, w})
            for (std::uint32_t t : vtris[end]) {
                const std::uint32_t* f = &m.indices[3 * t];
                fan += glm::cross(m.positions[f[1]] - m.positions[f[0]],
                                  m.positions[f[2]] - m.positions[f[0]]);
            }
        const double fanLen = glm::length(fan);
        for (std::uint32_t end : {u, w}) {
            for (std::uint32_t t : vtris[end]) {
                const std::uint32_t* f = &m.indices[3 * t];
                dvec3 q[3], r[3];
                for (int k = 0; k < 3; ++k) {
                    q[k] = m.positions[f[k]];
                    r[k] = f[k] == end ? p : q[k];
                }
                const dvec3 n0 = glm::cross(q[1] - q[0], q[2] - q[0]);
                const double l0 = glm::length(n0);
                const double q0 = l0 / longestSquared(q);
                oldWorst = std::min(oldWorst, q0);
                if (f[0] == u + w - end || f[1] == u + w - end || f[2] == u + w - end) continue;
                const dvec3 n1 = glm::cross(r[1] - r[0], r[2] - r[0]);
                const double l1 = glm::length(n1);
                const double q1 = l1 / longestSquared(r);
                newWorst = std::min(newWorst, q1);
                if (glm::dot(n1, fan) <= 0.2 * l1 * fanLen) return false;
                // Normals of reasonable triangles must not turn by more than ~70 degrees.
                if (!relaxedChecks && q0 > 0.1 && q1 > 0.1 && glm::dot(n0, n1) < 0.35 * l0 * l1)
                    return false;
            }
        }
        if (!relaxedChecks && newWorst < 0.05 && newWorst < oldWorst) return false;
        return true;
    }

    void collapse(std::uint32_t u, std::uint32_t w, const dvec3& p) {
        for (std::uint32_t t : vtris[u]) {
            std::uint32_t* f = &m.indices[3 * t];
            if (f[0] == w || f[1] == w || f[2] == w) {
                alive[t] = false;
                for (int k = 0; k < 3; ++k) {
                    if (f[k] == u) continue;
                    auto& list = vtris[f[k]];
                    list.erase(std::find(list.begin(), list.end(), t));
                }
            } else {
                for (int k = 0; k < 3; ++k)
                    if (f[k] == u) f[k] = w;
                vtris[w].push_back(t);
            }
        }
        vtris[u].clear();
        vtris[u].shrink_to_fit();
        removed[u] = true;
        --remaining;
        quadrics[w] = quadrics[w] + quadrics[u];
        m.positions[w] = p;
        neighbours(w, scratchB);
    }

public:
    void finish() {
        std::vector<std::uint32_t> kept;
        for (size_t t = 0; t < alive.size(); ++t)
            if (alive[t])
                kept.insert(kept.end(), m.indices.begin() + 3 * t, m.indices.begin() + 3 * t + 3);
        m.indices = std::move(kept);
    }
};

}  // namespace

void collapseEdges(TriMesh& mesh, int targetVertices, double lengthWeight) {
    Collapser c(mesh, lengthWeight);
    c.run(static_cast<size_t>(std::max(targetVertices, 4)));
    c.removeShortEdges(0.0005);
    c.finish();
    // Renumber vertices in first-use order.
    std::vector<std::uint32_t> remap(mesh.positions.size(), ~0u);
    std::vector<dvec3> kept;
    for (std::uint32_t& v : mesh.indices) {
        if (remap[v] == ~0u) {
            remap[v] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(mesh.positions[v]);
        }
        v = remap[v];
    }
    mesh.positions = std::move(kept);
}

}  // namespace chargen
