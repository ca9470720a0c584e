// Sparse marching tetrahedra (Doi & Koide 1991, "An efficient method of triangulating
// equi-valued surfaces by using tetrahedral cells"), with the Kuhn/Freudenthal 6-tetrahedron
// split of each cube so adjacent cubes triangulate shared faces identically.
#include "polygonise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>
#include <unordered_map>

namespace chargen {
namespace {

constexpr int kBlock = 8;

struct Blocks {
    int bx = 0, by = 0, bz = 0;
    std::vector<int> slot;              // block index -> slot in values, -1 when not evaluated
    std::vector<float> values;          // kBlock^3 corner values per evaluated block
    std::vector<unsigned char> active;  // block may hold surface (cells are polygonised)

    int index(int x, int y, int z) const { return x + bx * (y + by * z); }
};

// Corner value at grid corner (i, j, k); corners of blocks never evaluated are far outside
// or inside and never read (only cells of active blocks are visited).
float cornerValue(const Blocks& b, int i, int j, int k) {
    const int s = b.slot[static_cast<size_t>(b.index(i / kBlock, j / kBlock, k / kBlock))];
    const int li = i % kBlock, lj = j % kBlock, lk = k % kBlock;
    return b.values[static_cast<size_t>(s) * kBlock * kBlock * kBlock +
                    static_cast<size_t>(li + kBlock * (lj + kBlock * lk))];
}

Blocks evaluate(const Body& body, const GridSpec& g, int threads) {
    Blocks b;
    b.bx = g.cellsX / kBlock + 1;  // one more block row holds the last corner layer
    b.by = g.cellsY / kBlock + 1;
    b.bz = g.cellsZ / kBlock + 1;
    const size_t n = static_cast<size_t>(b.bx) * b.by * b.bz;
    b.active.assign(n, 0);
    b.slot.assign(n, -1);
    const double blockSize = kBlock * g.cell;
    const double halfDiag = 0.5 * std::sqrt(3.0) * blockSize;
    auto centreOf = [&](int x, int y, int z) {
        return g.origin + glm::dvec3(x + 0.5, y + 0.5, z + 0.5) * blockSize;
    };
    for (int z = 0; z < b.bz - 1; ++z)
        for (int y = 0; y < b.by - 1; ++y)
            for (int x = 0; x < b.bx - 1; ++x)
                if (std::abs(body.field(centreOf(x, y, z))) <= halfDiag * 1.01 + 1e-5)
                    b.active[static_cast<size_t>(b.index(x, y, z))] = 1;
    // Evaluate active blocks and their +x/+y/+z neighbours (the far corners of their cells).
    std::vector<int> todo;
    for (int z = 0; z < b.bz; ++z)
        for (int y = 0; y < b.by; ++y)
            for (int x = 0; x < b.bx; ++x) {
                bool need = false;
                for (int dz = 0; dz <= 1 && !need; ++dz)
                    for (int dy = 0; dy <= 1 && !need; ++dy)
                        for (int dx = 0; dx <= 1 && !need; ++dx) {
                            const int sx = x - dx, sy = y - dy, sz = z - dz;
                            if (sx >= 0 && sy >= 0 && sz >= 0 &&
                                b.active[static_cast<size_t>(b.index(sx, sy, sz))])
                                need = true;
                        }
                if (need) {
                    b.slot[static_cast<size_t>(b.index(x, y, z))] = static_cast<int>(todo.size());
                    todo.push_back(b.index(x, y, z));
                }
            }
    constexpr int kPerBlock = kBlock * kBlock * kBlock;
    b.values.assign(todo.size() * kPerBlock, 0.0f);
    auto work = [&](int first, int step) {
        std::vector<int> cand;
        for (size_t t = static_cast<size_t>(first); t < todo.size();
             t += static_cast<size_t>(step)) {
            const int id = todo[t];
            const int x = id % b.bx, y = (id / b.bx) % b.by, z = id / (b.bx * b.by);
            body.candidatesNear(centreOf(x, y, z), halfDiag, cand);
            float* out = &b.values[t * kPerBlock];
            for (int k = 0; k < kBlock; ++k)
                for (int j = 0; j < kBlock; ++j)
                    for (int i = 0; i < kBlock; ++i) {
                        const glm::dvec3 p =
                            g.origin +
                            glm::dvec3(x * kBlock + i, y * kBlock + j, z * kBlock + k) * g.cell;
                        float v = static_cast<float>(body.field(p, cand));
                        // No corner exactly on the surface: keeps every crossing inside an edge.
                        if (std::abs(v) < 1e-7f) v = 1e-7f;
                        out[i + kBlock * (j + kBlock * k)] = v;
                    }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
    work(0, std::max(threads, 1));
    for (std::thread& th : pool) th.join();
    return b;
}

// The 6 tetrahedra of a cube: corners as bit masks (x=1, y=2, z=4) along each axis order.
const int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                         {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

struct Extractor {
    const GridSpec& g;
    const Blocks& b;
    TriMesh mesh;
    std::unordered_map<std::uint64_t, std::uint32_t> edgeVertex;  // lookups only

    std::uint64_t cornerId(const std::array<int, 3>& c) const {
        return static_cast<std::uint64_t>(c[0]) +
               static_cast<std::uint64_t>(g.cellsX + 1) *
                   (static_cast<std::uint64_t>(c[1]) +
                    static_cast<std::uint64_t>(g.cellsY + 1) * static_cast<std::uint64_t>(c[2]));
    }

    std::uint32_t vertexOn(const std::array<int, 3>& c0, float v0, const std::array<int, 3>& c1,
                           float v1) {
        std::uint64_t a = cornerId(c0), bb = cornerId(c1);
        const bool swapped = a > bb;
        const std::uint64_t key = swapped ? (bb << 32) | a : (a << 32) | bb;
        auto it = edgeVertex.find(key);
        if (it != edgeVertex.end()) return it->second;
        // Interpolate from the lower id so both cells sharing the edge compute the same point.
        const std::array<int, 3>& lo = swapped ? c1 : c0;
        const std::array<int, 3>& hi = swapped ? c0 : c1;
        const double vlo = swapped ? v1 : v0, vhi = swapped ? v0 : v1;
        double t = vlo / (vlo - vhi);
        t = std::clamp(t, 0.02, 0.98);  // avoids coincident vertices (zero-area slivers)
        const glm::dvec3 plo(lo[0], lo[1], lo[2]), phi(hi[0], hi[1], hi[2]);
        const glm::dvec3 p = g.origin + (plo + (phi - plo) * t) * g.cell;
        const auto idx = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(p);
        edgeVertex.emplace(key, idx);
        return idx;
    }

    static int det(const std::array<int, 3>& o, const std::array<int, 3>& a,
                   const std::array<int, 3>& b, const std::array<int, 3>& c) {
        const int ax = a[0] - o[0], ay = a[1] - o[1], az = a[2] - o[2];
        const int bx = b[0] - o[0], by = b[1] - o[1], bz = b[2] - o[2];
        const int cx = c[0] - o[0], cy = c[1] - o[1], cz = c[2] - o[2];
        return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }

    void tet(const std::array<int, 3> c[4], const float v[4]) {
        int inside[4], outside[4], ni = 0, no = 0;
        for (int i = 0; i < 4; ++i) (v[i] < 0.0f ? inside[ni++] : outside[no++]) = i;
        if (ni == 0 || ni == 4) return;
        auto emit = [&](std::uint32_t a, std::uint32_t bb, std::uint32_t cc) {
            mesh.indices.insert(mesh.indices.end(), {a, bb, cc});
        };
        auto vert = [&](int i, int j) { return vertexOn(c[i], v[i], c[j], v[j]); };
        if (ni == 1 || ni == 3) {
            // Lone vertex L; the triangle faces away from L when L is inside.
            const int L = ni == 1 ? inside[0] : outside[0];
            int o[3];
            const int* others = ni == 1 ? outside : inside;
            for (int i = 0; i < 3; ++i) o[i] = others[i];
            bool positive = det(c[L], c[o[0]], c[o[1]], c[o[2]]) > 0;
            if (ni == 3) positive = !positive;
            if (!positive) std::swap(o[1], o[2]);
            emit(vert(L, o[0]), vert(L, o[1]), vert(L, o[2]));
            return;
        }
        int a = inside[0], bb = inside[1], cc = outside[0], d = outside[1];
        if (det(c[a], c[bb], c[cc], c[d]) < 0) std::swap(cc, d);
        const std::uint32_t ac = vert(a, cc), ad = vert(a, d), bd = vert(bb, d), bc = vert(bb, cc);
        emit(ac, ad, bd);
        emit(ac, bd, bc);
    }

    void cell(int i, int j, int k) {
        std::array<int, 3> corner[8];
        float value[8];
        bool anyIn = false, anyOut = false;
        for (int m = 0; m < 8; ++m) {
            corner[m] = {i + (m & 1), j + ((m >> 1) & 1), k + ((m >> 2) & 1)};
            value[m] = cornerValue(b, corner[m][0], corner[m][1], corner[m][2]);
            (value[m] < 0.0f ? anyIn : anyOut) = true;
        }
        if (!anyIn || !anyOut) return;
        for (const auto& t : kTets) {
            const std::array<int, 3> c[4] = {corner[t[0]], corner[t[1]], corner[t[2]],
                                             corner[t[3]]};
            const float v[4] = {value[t[0]], value[t[1]], value[t[2]], value[t[3]]};
            tet(c, v);
        }
    }
};

}  // namespace

TriMesh polygonise(const Body& body, const GridSpec& grid, int threads) {
    const Blocks blocks = evaluate(body, grid, threads);
    Extractor ex{grid, blocks, {}, {}};
    for (int bz = 0; bz < blocks.bz - 1; ++bz)
        for (int by = 0; by < blocks.by - 1; ++by)
            for (int bx = 0; bx < blocks.bx - 1; ++bx) {
                if (!blocks.active[static_cast<size_t>(blocks.index(bx, by, bz))]) continue;
                for (int k = 0; k < kBlock; ++k)
                    for (int j = 0; j < kBlock; ++j)
                        for (int i = 0; i < kBlock; ++i)
                            ex.cell(bx * kBlock + i, by * kBlock + j, bz * kBlock + k);
            }
    return std::move(ex.mesh);
}

}  // namespace chargen
