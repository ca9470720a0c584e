// SIMD linear blend skinning on the padded layouts (every vertex with the mesh's slot count,
// in mesh order), compiled once per Highway target (foreach_target.h) and dispatched at run
// time. Linear blend skinning: N. Magnenat-Thalmann et al., Graphics Interface 1988; the SIMD
// structure (a 3x4 matrix per register, the blend as FMAs with broadcast weights) follows the
// classic matrix-palette CPU skinners such as ozz-animation's SkinningJob. Highway:
// https://github.com/google/highway (1.0.3). The arithmetic is in internal/skinning_ops-inl.h;
// the influence-count paths are grouped_kernels.cpp.
//
// Full-width stores spill past a vertex only into vertices the same call writes later; the
// last ones of a range are written exactly (masked or 3-float stores), so threads on
// adjacent ranges never touch each other's outputs.
//
// The SCALAR target (CPUs without SSSE3, i.e. plain SSE2 x86-64) runs the same arithmetic
// as plain C++. (Highway 1.0.3 disables its EMU128 fallback under GCC < 12.3.)

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd/skinning_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/simd/internal/skinning_ops-inl.h"
#include "core/simd/skinning_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace core {
namespace simd {
namespace HWY_NAMESPACE {
namespace {

#if HWY_TARGET == HWY_SCALAR

void SkinPaletteRangeImpl(const PaletteKernelArgs& a, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
        Blend b{};
        const float* p;
        if (a.layout == PaletteLayout::Packed4) {
            const PaletteVertex& pv = a.packed[v];
            for (int k = 0; k < kPackedSlots; ++k)
                addScaled(b, a.matrices + kMatrixFloats * pv.joints[k], pv.weights[k]);
            p = pv.position;
        } else {
            const size_t s = static_cast<size_t>(a.slotCount);
            for (size_t k = 0; k < s; ++k)
                addScaled(b, a.matrices + kMatrixFloats * a.joints[s * v + k],
                          a.weights[s * v + k]);
            p = a.positions + 3 * v;
        }
        transform(b.m, p, a.outPositions + 3 * v);
        if (a.bindNormals)
            transformNormal(b.m, a.bindNormals + 3 * v, a.outNormals + 3 * v, a.renormalise);
    }
}

void SkinSeedRangeImpl(const SeedKernelArgs& a, size_t begin, size_t end) {
    const size_t s = static_cast<size_t>(a.slotCount);
    for (size_t v = begin; v < end; ++v) {
        float y[3] = {0, 0, 0};
        Blend nb{};
        for (size_t k = 0; k < s; ++k) {
            const Influence& in = a.influences[s * v + k];
            float t[3];
            transform(a.jointMatrices + kMatrixFloats * in.joint, &in.local.x, t);
            for (int i = 0; i < 3; ++i) y[i] += in.weight * t[i];
            if (a.bindNormals)
                addScaled(nb, a.normalMatrices + kMatrixFloats * in.joint, in.weight);
        }
        std::memcpy(a.outPositions + 3 * v, y, sizeof y);
        if (a.bindNormals)
            transformNormal(nb.m, a.bindNormals + 3 * v, a.outNormals + 3 * v, a.renormalise);
    }
}

#else  // SIMD targets

// One vertex from its products (pp: point, np: normal); n = its bind normal (kNormals),
// renormalised with kUnit.
template <bool kNormals, bool kUnit>
HWY_INLINE void finishOne(DF d, V pp, V np, const float* HWY_RESTRICT n, float* HWY_RESTRICT outP,
                          float* HWY_RESTRICT outN, bool last) {
    storeVec3(sumBlocks(d, pp), outP, last);
    if constexpr (kNormals) {
        const D4 d4;
        const hn::Vec<D4> sum = sumBlocks(d, np);
        storeVec3(kUnit ? normalizeBlocks(d4, sum, hn::LoadU(d4, n)) : sum, outN, last);
    } else {
        (void)np, (void)n, (void)outN;
    }
}

// Four vertices' results (16 lanes only) as [v0 | v1 | v2 | v3] blocks: positions, and
// with kNormals the unit normals (n = the first vertex's bind normal, 16 floats readable).
template <bool kNormals, bool kUnit, class Products>
HWY_INLINE void fourVertices(DF d, const Products& products, size_t v, const float* HWY_RESTRICT n,
                             V& positions, V& normals) {
    V pp[4], np[4] = {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)};
    // Written out: GCC keeps the four vertices in registers only when unrolled.
    products(v, pp[0], np[0]);
    products(v + 1, pp[1], np[1]);
    products(v + 2, pp[2], np[2]);
    products(v + 3, pp[3], np[3]);
    positions = sumFour(d, pp);
    if constexpr (kNormals && kUnit) {
        const V fallback =
            hn::TableLookupLanes(hn::LoadU(d, n), hn::SetTableIndices(d, kUnpackIndex));
        normals = normalizeBlocks(d, sumFour(d, np), fallback);
    } else if constexpr (kNormals) {
        (void)n;
        normals = sumFour(d, np);
    } else {
        (void)n, (void)normals;
    }
}

// Stores four [x y z _] blocks as 12 floats; `exact`: a masked store, else a full store
// whose last 4 floats the following vertices overwrite.
HWY_INLINE void storeTwelve(DF d, V blocks, float* HWY_RESTRICT out, bool exact) {
    const V packed = hn::TableLookupLanes(blocks, hn::SetTableIndices(d, kPackIndex));
    if (exact)
        hn::BlendedStore(packed, hn::FirstN(d, 12), d, out);
    else
        hn::StoreU(packed, d, out);
}

// Vertices per pass of normalizePacked() over the unit normals just written: 6 KB of
// outputs, still in the first-level cache when the pass reads them.
constexpr size_t kNormalChunk = 512;

// Runs `products(v, pp, np)` (the vertex's point and normal products) for every vertex of
// [begin, end) and stores the results, four at a time where the target has 16 lanes.
// (Non-temporal stores of whole output lines were measured slower here, even at 4M
// vertices, so outputs go through the caches.)
template <bool kNormals, bool kUnit, class Products>
HWY_INLINE void forEachVertexInChunk(size_t begin, size_t end, const float* HWY_RESTRICT normals,
                                     float* HWY_RESTRICT outP, float* HWY_RESTRICT outN,
                                     const Products& products) {
    const DF d;
    size_t v = begin;
    if constexpr (kBatch == 4) {
        for (; v + 4 <= end; v += 4) {
            V pos, nrm;
            fourVertices<kNormals, kUnit>(d, products, v, kNormals ? normals + 3 * v : nullptr, pos,
                                          nrm);
            const bool exact = v + 8 > end;
            storeTwelve(d, pos, outP + 3 * v, exact);
            if constexpr (kNormals) storeTwelve(d, nrm, outN + 3 * v, exact);
        }
    }
    for (; v < end; ++v) {
        V pp, np = hn::Zero(d);
        products(v, pp, np);
        finishOne<kNormals, kUnit>(d, pp, np, kNormals ? normals + 3 * v : nullptr, outP + 3 * v,
                                   kNormals ? outN + 3 * v : nullptr, v + 1 == end);
    }
}

// forEachVertexInChunk() over [begin, end). Where vertices are finished one at a time (fewer
// than 16 lanes), unit normals are written unnormalised chunk by chunk and normalised
// together after each chunk (measured on AVX2: 1.3-1.45x the speed of one 128-bit
// normalisation per vertex); with 16 lanes four vertices already share one normalisation,
// which measured as fast as the separate pass.
template <bool kNormals, bool kUnit, class Products>
HWY_INLINE void forEachVertex(size_t begin, size_t end, const float* HWY_RESTRICT normals,
                              float* HWY_RESTRICT outP, float* HWY_RESTRICT outN,
                              const Products& products) {
    if constexpr (kNormals && kUnit && kBatch == 1) {
        for (size_t c = begin; c < end; c += kNormalChunk) {
            const size_t chunkEnd = std::min(end, c + kNormalChunk);
            forEachVertexInChunk<true, false>(c, chunkEnd, normals, outP, outN, products);
            normalizePacked(outN + 3 * c, normals + 3 * c, chunkEnd - c);
        }
    } else {
        forEachVertexInChunk<kNormals, kUnit>(begin, end, normals, outP, outN, products);
    }
}

template <bool kNormals, bool kUnit>
void skinPacked(const PaletteKernelArgs& a, size_t begin, size_t end) {
    const DF d;
    const PaletteVertex* HWY_RESTRICT in = a.packed;
    const float* HWY_RESTRICT mats = a.matrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals, kUnit>(begin, end, normals, a.outPositions, a.outNormals,
                                   [&](size_t v, V& pp, V& np) HWY_ATTR {
                                       const Blend b = blendPacked(d, mats, in[v]);
                                       pp = columnProducts(d, b, in[v].position, 1.0f);
                                       if constexpr (kNormals)
                                           np = columnProducts(d, b, normals + 3 * v, 0.0f);
                                   });
}

template <bool kNormals, bool kUnit>
void skinWide(const PaletteKernelArgs& a, size_t begin, size_t end) {
    const DF d;
    const size_t s = static_cast<size_t>(a.slotCount);
    const float* HWY_RESTRICT positions = a.positions;
    const std::uint16_t* HWY_RESTRICT joints = a.joints;
    const float* HWY_RESTRICT weights = a.weights;
    const float* HWY_RESTRICT mats = a.matrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals, kUnit>(
        begin, end, normals, a.outPositions, a.outNormals, [&](size_t v, V& pp, V& np) HWY_ATTR {
            Blend b;
            blendFirst(d, b, matrix(mats, joints[s * v]), weights[s * v]);
            for (size_t k = 1; k < s; ++k)
                blendAdd(d, b, matrix(mats, joints[s * v + k]), weights[s * v + k]);
            pp = columnProducts(d, b, positions + 3 * v, 1.0f);
            if constexpr (kNormals) np = columnProducts(d, b, normals + 3 * v, 0.0f);
        });
}

// The kernel `Kernel<kNormals, kUnit>` for the arguments' normals and renormalisation.
template <template <bool, bool> class Kernel, class Args>
void dispatchNormals(const Args& a, size_t begin, size_t end) {
    if (!a.bindNormals)
        Kernel<false, false>::run(a, begin, end);
    else if (a.renormalise)
        Kernel<true, true>::run(a, begin, end);
    else
        Kernel<true, false>::run(a, begin, end);
}

template <bool kNormals, bool kUnit>
struct PackedKernel {
    static void run(const PaletteKernelArgs& a, size_t b, size_t e) {
        skinPacked<kNormals, kUnit>(a, b, e);
    }
};
template <bool kNormals, bool kUnit>
struct WideKernel {
    static void run(const PaletteKernelArgs& a, size_t b, size_t e) {
        skinWide<kNormals, kUnit>(a, b, e);
    }
};

void SkinPaletteRangeImpl(const PaletteKernelArgs& a, size_t begin, size_t end) {
    if (a.layout == PaletteLayout::Packed4)
        dispatchNormals<PackedKernel>(a, begin, end);
    else
        dispatchNormals<WideKernel>(a, begin, end);
}

template <bool kNormals, bool kUnit>
void skinSeed(const SeedKernelArgs& a, size_t begin, size_t end) {
    static_assert(offsetof(Influence, local) == offsetof(Influence, weight) + sizeof(float),
                  "seed influences read as [weight lx ly lz]");
    const DF d;
    const size_t s = static_cast<size_t>(a.slotCount);
    const Influence* HWY_RESTRICT influences = a.influences;
    const float* HWY_RESTRICT mats = a.jointMatrices;
    const float* HWY_RESTRICT normalMats = a.normalMatrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals, kUnit>(
        begin, end, normals, a.outPositions, a.outNormals, [&](size_t v, V& pp, V& np) HWY_ATTR {
            const Influence* slots = influences + s * v;
            pp = seedProducts(d, mats, slots, s);
            if constexpr (kNormals) {
                Blend nb;
                blendFirst(d, nb, matrix(normalMats, slots[0].joint), slots[0].weight);
                for (size_t k = 1; k < s; ++k)
                    blendAdd(d, nb, matrix(normalMats, slots[k].joint), slots[k].weight);
                np = columnProducts(d, nb, normals + 3 * v, 0.0f);
            }
        });
}

template <bool kNormals, bool kUnit>
struct SeedKernel {
    static void run(const SeedKernelArgs& a, size_t b, size_t e) {
        skinSeed<kNormals, kUnit>(a, b, e);
    }
};

void SkinSeedRangeImpl(const SeedKernelArgs& a, size_t begin, size_t end) {
    dispatchNormals<SeedKernel>(a, begin, end);
}

#endif  // HWY_TARGET == HWY_SCALAR

}  // namespace

const char* TargetNameImpl() {
    return hwy::TargetName(HWY_TARGET);
}

}  // namespace HWY_NAMESPACE
}  // namespace simd
}  // namespace core
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace core::simd {

HWY_EXPORT(SkinPaletteRangeImpl);
HWY_EXPORT(SkinSeedRangeImpl);
HWY_EXPORT(TargetNameImpl);

void skinPaletteRange(const PaletteKernelArgs& args, std::size_t begin, std::size_t end) {
    if (begin < end) HWY_DYNAMIC_DISPATCH(SkinPaletteRangeImpl)(args, begin, end);
}

void skinSeedRange(const SeedKernelArgs& args, std::size_t begin, std::size_t end) {
    if (begin < end) HWY_DYNAMIC_DISPATCH(SkinSeedRangeImpl)(args, begin, end);
}

std::string dispatchedTargetName() {
    return HWY_DYNAMIC_DISPATCH(TargetNameImpl)();
}

std::vector<KernelTarget> availableKernelTargets() {
    std::vector<KernelTarget> out;
    for (std::int64_t bits : hwy::SupportedAndGeneratedTargets())
        out.push_back({bits, hwy::TargetName(bits)});
    return out;
}

ScopedKernelTarget::ScopedKernelTarget(std::int64_t bits) {
    hwy::SetSupportedTargetsForTest(bits);
}
ScopedKernelTarget::~ScopedKernelTarget() {
    hwy::SetSupportedTargetsForTest(0);
}

}  // namespace core::simd
#endif  // HWY_ONCE
