// Influence-count paths of linear blend skinning (grouped_kernels.h), compiled once per
// Highway target. Linear blend skinning: N. Magnenat-Thalmann et al., Graphics Interface
// 1988; one specialised loop per influence count as in ozz-animation's SkinningJob. The
// arithmetic is internal/skinning_ops-inl.h's, shared with the padded kernels.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd/grouped_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <cstring>

#include "core/simd/grouped_kernels.h"
#include "core/simd/internal/skinning_ops-inl.h"

HWY_BEFORE_NAMESPACE();
namespace core {
namespace simd {
namespace HWY_NAMESPACE {
namespace {

#if HWY_TARGET == HWY_SCALAR

// The scalar form writes each vertex straight to its mesh index (no staging: one float at a
// time gains nothing from full-width stores).
template <template <std::size_t, bool, bool> class RunKernel, bool kNormals, bool kUnit, class Args>
void forOwnedBlocks(const Args& a, std::size_t begin, std::size_t end) {
    const InfluencePartition& p = a.form->partition;
    const auto [firstBlock, endBlock] = blocksOfRange(p, begin, end);
    if (firstBlock >= endBlock) return;
    for (std::uint32_t r = p.blockRuns[firstBlock]; r < p.blockRuns[endBlock]; ++r)
        RunKernel<0, kNormals, kUnit>::run(a, p.runs[r]);
}

template <std::size_t K, bool kNormals, bool kUnit>
struct PaletteRun {
    static void run(const GroupedPaletteArgs& a, const InfluenceRun& run) {
        const GroupedPaletteForm& f = *a.form;
        const std::size_t k = K ? K : run.influences;
        for (std::size_t i = 0; i < run.count; ++i) {
            const std::size_t g = run.first + i;
            const GroupedSlot* slots = f.influences.data() + run.firstSlot + k * i;
            Blend b{};
            for (std::size_t s = 0; s < k; ++s)
                addScaled(b, a.matrices + slots[s].matrix, slots[s].weight);
            const std::size_t dst = 3 * std::size_t(f.partition.order[g]);
            transform(b.m, f.points.data() + 4 * g, a.outPositions + dst);
            if constexpr (kNormals)
                transformNormal(b.m, f.normals.data() + 3 * g, a.outNormals + dst, kUnit);
        }
    }
};

template <std::size_t K, bool kNormals, bool kUnit>
struct SeedRun {
    static void run(const GroupedSeedArgs& a, const InfluenceRun& run) {
        const GroupedSeedForm& f = *a.form;
        const std::size_t k = K ? K : run.influences;
        for (std::size_t i = 0; i < run.count; ++i) {
            const std::size_t g = run.first + i;
            const Influence* slots = f.influences.data() + run.firstSlot + k * i;
            float y[3] = {0, 0, 0};
            Blend nb{};
            for (std::size_t s = 0; s < k; ++s) {
                float t[3];
                transform(a.jointMatrices + kMatrixFloats * slots[s].joint, &slots[s].local.x, t);
                for (int c = 0; c < 3; ++c) y[c] += slots[s].weight * t[c];
                if constexpr (kNormals)
                    addScaled(nb, a.normalMatrices + kMatrixFloats * slots[s].joint,
                              slots[s].weight);
            }
            const std::size_t dst = 3 * std::size_t(f.partition.order[g]);
            std::memcpy(a.outPositions + dst, y, sizeof y);
            if constexpr (kNormals)
                transformNormal(nb.m, f.normals.data() + 3 * g, a.outNormals + dst, kUnit);
        }
    }
};

#else  // SIMD targets

// Fetches the next block's output lines for writing, a line or two at a time between
// vertices: the runs' stores jump around inside a block, which the hardware prefetchers do
// not follow, and a burst of a hundred prefetches at once stalls on the fill buffers
// (measured: a fifth of the kernel's time).
struct OutputPrefetch {
    const char* positions = nullptr;
    const char* positionsEnd = nullptr;
    const char* normals = nullptr;
    const char* normalsEnd = nullptr;

    void aim(float* outP, float* outN, std::size_t first, std::size_t count) {
        positions = reinterpret_cast<const char*>(outP + 3 * first);
        positionsEnd = reinterpret_cast<const char*>(outP + 3 * (first + count));
        normals = outN ? reinterpret_cast<const char*>(outN + 3 * first) : nullptr;
        normalsEnd = outN ? reinterpret_cast<const char*>(outN + 3 * (first + count)) : nullptr;
    }
    HWY_INLINE void tick() {
        if (positions < positionsEnd) fetch(positions);
        if (normals < normalsEnd) fetch(normals);
    }
    static HWY_INLINE void fetch(const char*& line) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
        // PREFETCHW (every AVX2 CPU has it): the line arrives ready to be written, where a
        // read prefetch would still need an ownership request at the first store.
        asm volatile("prefetchw %0" : : "m"(*line));
#else
        __builtin_prefetch(line, 1, 3);
#endif
        line += 64;
    }
};

// Lanes 0..2 of r written to out[0..2]; with kSpill as one 16-byte store whose fourth float
// lands on the next vertex's x, which the run's partition guarantees is written later.
template <bool kSpill>
HWY_INLINE void storeVertex(hn::Vec<D4> r, float* HWY_RESTRICT out) {
    if constexpr (kSpill)
        hn::StoreU(r, D4(), out);
    else
        storeVec3Exact(r, out);
}

// The four [x y z _] blocks of v (16 lanes) written to the outputs of vertices dst(i + 0..3).
template <bool kSpill, class Dst>
HWY_INLINE void storeFour(V v, float* HWY_RESTRICT out, const Dst& dst, std::size_t i) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
    if constexpr (kLanes == 16) {
        storeVertex<kSpill>(hn::Vec<D4>{_mm512_castps512_ps128(v.raw)},
                            out + 3 * std::size_t(dst(i)));
        storeVertex<kSpill>(hn::Vec<D4>{_mm512_extractf32x4_ps(v.raw, 1)},
                            out + 3 * std::size_t(dst(i + 1)));
        storeVertex<kSpill>(hn::Vec<D4>{_mm512_extractf32x4_ps(v.raw, 2)},
                            out + 3 * std::size_t(dst(i + 2)));
        storeVertex<kSpill>(hn::Vec<D4>{_mm512_extractf32x4_ps(v.raw, 3)},
                            out + 3 * std::size_t(dst(i + 3)));
    }
#else
    (void)v, (void)out, (void)dst, (void)i;
#endif
}

// Runs products(i, pp, np) (vertex i of the run: its point and normal products) for every
// vertex of the run and writes the results to their mesh vertices dst(i), normals as they
// come (forOwnedBlocks() normalises them after the block). Four at a time on 16 lanes.
template <bool kNormals, bool kSpill, class Dst, class Products>
HWY_INLINE void forEachInRunStoring(OutputPrefetch& prefetch, std::size_t count, const Dst& dst,
                                    float* HWY_RESTRICT outP, float* HWY_RESTRICT outN,
                                    const Products& products) {
    const DF d;
    std::size_t i = 0;
    if constexpr (kBatch == 4) {
        for (; i + 4 <= count; i += 4) {
            prefetch.tick();
            V pp[4], np[4] = {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)};
            // Written out: GCC keeps the four vertices in registers only when unrolled.
            products(i, pp[0], np[0]);
            products(i + 1, pp[1], np[1]);
            products(i + 2, pp[2], np[2]);
            products(i + 3, pp[3], np[3]);
            storeFour<kSpill>(sumFour(d, pp), outP, dst, i);
            if constexpr (kNormals) storeFour<kSpill>(sumFour(d, np), outN, dst, i);
        }
    }
    for (; i < count; ++i) {
        if (i % 2 == 0) prefetch.tick();
        V pp, np = hn::Zero(d);
        products(i, pp, np);
        const std::size_t to = 3 * std::size_t(dst(i));
        storeVertex<kSpill>(sumBlocks(d, pp), outP + to);
        if constexpr (kNormals)
            storeVertex<kSpill>(sumBlocks(d, np), outN + to);
        else
            (void)outN;
    }
}

// forEachInRunStoring() for `run`, with 16-byte stores where its partition allows them.
template <bool kNormals, class Dst, class Products>
HWY_INLINE void forEachInRun(OutputPrefetch& prefetch, const InfluenceRun& run, const Dst& dst,
                             float* HWY_RESTRICT outP, float* HWY_RESTRICT outN,
                             const Products& products) {
    if (run.spill)
        forEachInRunStoring<kNormals, true>(prefetch, run.count, dst, outP, outN, products);
    else
        forEachInRunStoring<kNormals, false>(prefetch, run.count, dst, outP, outN, products);
}

// For every block owned by [begin, end): each run through RunKernel<K, kNormals, false> (K
// the run's count for 1..4, 0 for "read it at run time"), prefetching the next block's
// output lines as it goes (OutputPrefetch); with kUnit the block's normals are then
// normalised together (normalizePacked(), while they are still in the first-level cache).
template <template <std::size_t, bool, bool> class RunKernel, bool kNormals, bool kUnit, class Args>
void forOwnedBlocks(const Args& a, std::size_t begin, std::size_t end) {
    const InfluencePartition& p = a.form->partition;
    const auto [firstBlock, endBlock] = blocksOfRange(p, begin, end);
    OutputPrefetch prefetch;
    for (std::size_t b = firstBlock; b < endBlock; ++b) {
        if (b + 1 < endBlock) {
            const std::size_t next = (b + 1) * p.blockVertices;
            prefetch.aim(a.outPositions, kNormals ? a.outNormals : nullptr, next,
                         std::min(p.blockVertices, p.vertexCount - next));
        } else {
            prefetch = {};
        }
        for (std::uint32_t r = p.blockRuns[b]; r < p.blockRuns[b + 1]; ++r) {
            const InfluenceRun& run = p.runs[r];
            switch (run.influences) {
                case 1:
                    RunKernel<1, kNormals, false>::run(a, run, prefetch);
                    break;
                case 2:
                    RunKernel<2, kNormals, false>::run(a, run, prefetch);
                    break;
                case 3:
                    RunKernel<3, kNormals, false>::run(a, run, prefetch);
                    break;
                case 4:
                    RunKernel<4, kNormals, false>::run(a, run, prefetch);
                    break;
                default:
                    RunKernel<0, kNormals, false>::run(a, run, prefetch);
                    break;
            }
        }
        if constexpr (kUnit) {
            const std::size_t first = b * p.blockVertices;
            const std::size_t count = std::min(p.blockVertices, p.vertexCount - first);
            normalizePacked(a.outNormals + 3 * first, a.meshNormals + 3 * first, count);
        }
    }
}

template <std::size_t K, bool kNormals, bool kUnit>
struct PaletteRun {
    static void run(const GroupedPaletteArgs& a, const InfluenceRun& run,
                    OutputPrefetch& prefetch) {
        const DF d;
        const GroupedPaletteForm& f = *a.form;
        const std::size_t k = K ? K : run.influences;
        const GroupedSlot* HWY_RESTRICT slots = f.influences.data() + run.firstSlot;
        const float* HWY_RESTRICT points = f.points.data() + 4 * std::size_t(run.first);
        const float* HWY_RESTRICT normals = f.normals.data() + 3 * std::size_t(run.first);
        const float* HWY_RESTRICT mats = a.matrices;
        // The mesh index travels in the point's fourth float.
        const auto meshIndex = [points](std::size_t i) HWY_ATTR {
            std::uint32_t index;
            std::memcpy(&index, points + 4 * i + 3, sizeof index);
            return index;
        };
        static_assert(!kUnit, "unit normals are normalised per block (forOwnedBlocks)");
        forEachInRun<kNormals>(prefetch, run, meshIndex, a.outPositions, a.outNormals,
                               [&](std::size_t i, V& pp, V& np) HWY_ATTR {
                                   const GroupedSlot* s = slots + k * i;
                                   Blend b;
                                   blendFirst(d, b, mats + s[0].matrix, s[0].weight);
                                   for (std::size_t j = 1; j < k; ++j)
                                       blendAdd(d, b, mats + s[j].matrix, s[j].weight);
                                   pp = columnProducts(d, b, points + 4 * i, 1.0f);
                                   if constexpr (kNormals)
                                       np = columnProducts(d, b, normals + 3 * i, 0.0f);
                               });
    }
};

template <std::size_t K, bool kNormals, bool kUnit>
struct SeedRun {
    static void run(const GroupedSeedArgs& a, const InfluenceRun& run, OutputPrefetch& prefetch) {
        const DF d;
        const GroupedSeedForm& f = *a.form;
        const std::size_t k = K ? K : run.influences;
        const Influence* HWY_RESTRICT slots = f.influences.data() + run.firstSlot;
        const float* HWY_RESTRICT normals = f.normals.data() + 3 * std::size_t(run.first);
        const float* HWY_RESTRICT mats = a.jointMatrices;
        const float* HWY_RESTRICT normalMats = a.normalMatrices;
        const std::uint32_t* HWY_RESTRICT order = f.partition.order.data() + run.first;
        static_assert(!kUnit, "unit normals are normalised per block (forOwnedBlocks)");
        forEachInRun<kNormals>(
            prefetch, run, [order](std::size_t i) HWY_ATTR { return order[i]; }, a.outPositions,
            a.outNormals,
            [&](std::size_t i, V& pp, V& np) HWY_ATTR {
                const Influence* s = slots + k * i;
                pp = seedProducts(d, mats, s, k);
                if constexpr (kNormals) {
                    Blend nb;
                    blendFirst(d, nb, matrix(normalMats, s[0].joint), s[0].weight);
                    for (std::size_t j = 1; j < k; ++j)
                        blendAdd(d, nb, matrix(normalMats, s[j].joint), s[j].weight);
                    np = columnProducts(d, nb, normals + 3 * i, 0.0f);
                }
            });
    }
};

#endif  // HWY_TARGET == HWY_SCALAR

template <template <std::size_t, bool, bool> class RunKernel, class Args>
void dispatchRuns(const Args& a, std::size_t begin, std::size_t end) {
    if (!a.normals)
        forOwnedBlocks<RunKernel, false, false>(a, begin, end);
    else if (a.renormalise)
        forOwnedBlocks<RunKernel, true, true>(a, begin, end);
    else
        forOwnedBlocks<RunKernel, true, false>(a, begin, end);
}

}  // namespace

void SkinGroupedPaletteImpl(const GroupedPaletteArgs& a, std::size_t begin, std::size_t end) {
    dispatchRuns<PaletteRun>(a, begin, end);
}

void SkinGroupedSeedImpl(const GroupedSeedArgs& a, std::size_t begin, std::size_t end) {
    dispatchRuns<SeedRun>(a, begin, end);
}

}  // namespace HWY_NAMESPACE
}  // namespace simd
}  // namespace core
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace core::simd {

HWY_EXPORT(SkinGroupedPaletteImpl);
HWY_EXPORT(SkinGroupedSeedImpl);

void skinGroupedPaletteRange(const GroupedPaletteArgs& args, std::size_t begin, std::size_t end) {
    if (begin < end) HWY_DYNAMIC_DISPATCH(SkinGroupedPaletteImpl)(args, begin, end);
}

void skinGroupedSeedRange(const GroupedSeedArgs& args, std::size_t begin, std::size_t end) {
    if (begin < end) HWY_DYNAMIC_DISPATCH(SkinGroupedSeedImpl)(args, begin, end);
}

}  // namespace core::simd
#endif  // HWY_ONCE
