// Geodesic blend weights over a rigid segmentation (see weights.h). The falloff is the
// smooth compact kernel (1 - x^2)^2 (Wendland-like), whose zero slope at x = 0 makes the
// weight ratio continuous and smooth across each part boundary.
#include "weights.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "skeleton_def.h"

namespace chargen {
namespace {

struct Graph {
    std::vector<std::uint32_t> offsets;
    std::vector<std::uint32_t> targets;
    std::vector<double> lengths;
};

Graph edgeGraph(const TriMesh& m) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k)
            edges.emplace_back(m.indices[t + k], m.indices[t + (k + 1) % 3]);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    Graph g;
    g.offsets.assign(m.positions.size() + 1, 0);
    for (const auto& e : edges) ++g.offsets[e.first + 1];
    for (size_t i = 1; i < g.offsets.size(); ++i) g.offsets[i] += g.offsets[i - 1];
    for (const auto& e : edges) {
        g.targets.push_back(e.second);
        g.lengths.push_back(glm::length(m.positions[e.first] - m.positions[e.second]));
    }
    return g;
}

// Blend radius of each joint's part, metres.
double blendRadius(const std::string& n) {
    auto starts = [&](const char* p) { return n.rfind(p, 0) == 0; };
    if (starts("spine")) return 0.08;
    if (starts("hips")) return 0.07;
    if (starts("neck")) return 0.05;
    if (starts("head")) return 0.04;
    if (starts("jaw")) return 0.03;
    if (starts("eye")) return 0.008;
    if (starts("clavicle")) return 0.07;
    if (starts("upperarm_twist")) return 0.07;
    if (starts("upperarm")) return 0.08;
    if (starts("forearm_twist")) return 0.06;
    if (starts("forearm")) return 0.045;
    if (starts("hand")) return 0.025;
    if (starts("thumb_01")) return 0.02;
    if (starts("thumb") || starts("index") || starts("middle") || starts("ring") || starts("pinky"))
        return 0.011;
    if (starts("thigh")) return 0.08;
    if (starts("shin")) return 0.06;
    if (starts("foot")) return 0.04;
    if (starts("toe")) return 0.025;
    return 0.03;
}

// "index_02_l" -> "index_l"; "" for joints that are not part of a finger.
std::string fingerOf(const std::string& n) {
    for (const char* f : {"thumb", "index", "middle", "ring", "pinky"})
        if (n.rfind(f, 0) == 0) return std::string(f) + n.substr(n.size() - 2);
    return {};
}

char sideOf(const std::string& n) {
    if (n.size() > 2 && n[n.size() - 2] == '_' && (n.back() == 'l' || n.back() == 'r'))
        return n.back();
    return 'c';
}

// Whether parts a and b may share vertices.
bool mayBlend(const std::string& a, const std::string& b) {
    const char sa = sideOf(a), sb = sideOf(b);
    if (sa != 'c' && sb != 'c' && sa != sb) return false;
    const std::string fa = fingerOf(a), fb = fingerOf(b);
    if (!fa.empty() && !fb.empty() && fa != fb) return false;
    return true;
}

using Sparse = std::map<int, double>;  // joint -> weight; ordered, so iteration is stable

// Step 2: each part's weight spreads over the geodesic neighbourhood of the part.
std::vector<Sparse> blendAcrossParts(const TriMesh& mesh, const Graph& g,
                                     const std::vector<int>& label) {
    const Rig& r = rig();
    const size_t nv = mesh.positions.size();
    std::vector<Sparse> w(nv);
    for (size_t v = 0; v < nv; ++v) w[v][label[v]] = 1.0;
    std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
    std::vector<std::uint32_t> touched;
    using Item = std::pair<double, std::uint32_t>;
    for (int k = 0; k < r.jointCount(); ++k) {
        if (!r.deforms[static_cast<size_t>(k)]) continue;
        const double rk = blendRadius(r.names[static_cast<size_t>(k)]);
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        for (std::uint32_t v = 0; v < nv; ++v)
            if (label[v] == k) {
                dist[v] = 0.0;
                touched.push_back(v);
                queue.push({0.0, v});
            }
        while (!queue.empty()) {
            const auto [d, v] = queue.top();
            queue.pop();
            if (d > dist[v]) continue;
            for (std::uint32_t e = g.offsets[v]; e < g.offsets[v + 1]; ++e) {
                const std::uint32_t u = g.targets[e];
                const double nd = d + g.lengths[e];
                if (nd < dist[u] && nd < rk) {
                    if (dist[u] == std::numeric_limits<double>::infinity()) touched.push_back(u);
                    dist[u] = nd;
                    queue.push({nd, u});
                }
            }
        }
        for (std::uint32_t v : touched) {
            const int j = label[v];
            if (j != k &&
                mayBlend(r.names[static_cast<size_t>(j)], r.names[static_cast<size_t>(k)])) {
                const double radius = std::min(rk, blendRadius(r.names[static_cast<size_t>(j)]));
                const double x = dist[v] / radius;
                if (x < 1.0) w[v][k] = (1.0 - x * x) * (1.0 - x * x);
            }
            dist[v] = std::numeric_limits<double>::infinity();
        }
        touched.clear();
    }
    for (Sparse& sp : w) {  // normalise before smoothing
        double sum = 0.0;
        for (const auto& [j, x] : sp) sum += x;
        for (auto& [j, x] : sp) x /= sum;
    }
    return w;
}

// Step 3a: two rounds of neighbour averaging (half own, half the neighbours' mean).
void smooth(std::vector<Sparse>& w, const Graph& g, const std::vector<int>& label) {
    const Rig& r = rig();
    for (int round = 0; round < 2; ++round) {
        std::vector<Sparse> next(w.size());
        for (std::uint32_t v = 0; v < w.size(); ++v) {
            Sparse sp;
            for (const auto& [j, x] : w[v]) sp[j] += 0.5 * x;
            const double n = g.offsets[v + 1] - g.offsets[v];
            for (std::uint32_t e = g.offsets[v]; e < g.offsets[v + 1]; ++e)
                for (const auto& [j, x] : w[g.targets[e]])
                    if (mayBlend(r.names[static_cast<size_t>(j)],
                                 r.names[static_cast<size_t>(label[v])]))
                        sp[j] += 0.5 * x / n;
            next[v] = std::move(sp);
        }
        w = std::move(next);
    }
}

// Step 3b: the 4 largest weights (ties by joint index), normalised.
VertexWeights strongestFour(const Sparse& sp) {
    std::vector<std::pair<double, int>> items;
    for (const auto& [j, x] : sp)
        if (x > 1e-4) items.emplace_back(-x, j);
    std::sort(items.begin(), items.end());
    if (items.size() > 4) items.resize(4);
    double sum = 0.0;
    for (const auto& it : items) sum -= it.first;
    VertexWeights out;
    for (size_t i = 0; i < items.size(); ++i) {
        out.joints[i] = items[i].second;
        out.weights[i] = -items[i].first / sum;
    }
    return out;
}

}  // namespace

std::vector<VertexWeights> computeWeights(const TriMesh& mesh, const Body& body) {
    std::vector<int> label(mesh.positions.size());
    for (size_t v = 0; v < label.size(); ++v) label[v] = body.jointAt(mesh.positions[v]);
    const Graph g = edgeGraph(mesh);
    std::vector<Sparse> w = blendAcrossParts(mesh, g, label);
    smooth(w, g, label);
    std::vector<VertexWeights> out;
    out.reserve(w.size());
    for (const Sparse& sp : w) out.push_back(strongestFour(sp));
    return out;
}

}  // namespace chargen
