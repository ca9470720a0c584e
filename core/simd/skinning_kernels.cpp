// SIMD linear blend skinning, compiled once per Highway target (foreach_target.h) and
// dispatched at run time. Linear blend skinning: N. Magnenat-Thalmann et al., Graphics
// Interface 1988; the SIMD structure (a 3x4 matrix per register, the blend as FMAs with
// broadcast weights) follows the classic matrix-palette CPU skinners such as ozz-animation's
// SkinningJob. Highway: https://github.com/google/highway (1.0.3).
//
// One skinning matrix is 16 floats [c0 | c1 | c2 | t] (skinning/palette_mesh.h). On a target of
// L float lanes a matrix fills kRegs = 16 / L registers (AVX-512: 1, AVX2: 2, SSE: 4). Per
// vertex:
//   B  = sum_k w_k M[j_k]                     (kRegs multiplies / FMAs per influence)
//   y  = c0 x + c1 y + c2 z + t of B          (with L >= 8: multiply by [x..|y..|z..|1..],
//                                             then add the 128-bit blocks together)
// With normals the same B's columns c0..c2 transform the bind normal, which is then
// renormalised (rsqrt estimate + one Newton step). With 16 lanes four vertices are finished
// together: their block sums share shuffles, then one normalisation and one 12-float store
// for the four. Full-width stores spill past a vertex only into vertices the same call
// writes later; the last ones of a range are written exactly (masked or 3-float stores), so
// threads on adjacent ranges never touch each other's outputs.
//
// The SCALAR target (CPUs without SSSE3, i.e. plain SSE2 x86-64) runs the same arithmetic
// as plain C++. (Highway 1.0.3 disables its EMU128 fallback under GCC < 12.3.)

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd/skinning_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <cmath>
#include <cstring>

#include "core/simd/skinning_kernels.h"

HWY_BEFORE_NAMESPACE();
namespace core {
namespace simd {
namespace HWY_NAMESPACE {
namespace {

#if HWY_TARGET == HWY_SCALAR

// ---- Portable scalar form (same arithmetic, one float at a time) ----------------------

struct Blend {
    float m[kMatrixFloats];
};

inline void addScaled(Blend& b, const float* matrix, float w) {
    for (int i = 0; i < kMatrixFloats; ++i) b.m[i] += w * matrix[i];
}

// m (kMatrixFloats layout) applied to the point p.
inline void transform(const float* m, const float* p, float* out) {
    for (int i = 0; i < 3; ++i) out[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i];
}

// The rotation part of m applied to n, renormalised (n itself where that has zero length).
inline void transformNormal(const float* m, const float* n, float* out) {
    float r[3];
    for (int i = 0; i < 3; ++i) r[i] = m[i] * n[0] + m[4 + i] * n[1] + m[8 + i] * n[2];
    const float len2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (len2 > 1e-30f) {
        const float inv = 1.0f / std::sqrt(len2);
        for (int i = 0; i < 3; ++i) out[i] = r[i] * inv;
    } else {
        for (int i = 0; i < 3; ++i) out[i] = n[i];
    }
}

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
                addScaled(b, a.matrices + kMatrixFloats * a.joints[s * v + k], a.weights[s * v + k]);
            p = a.positions + 3 * v;
        }
        transform(b.m, p, a.outPositions + 3 * v);
        if (a.bindNormals) transformNormal(b.m, a.bindNormals + 3 * v, a.outNormals + 3 * v);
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
            if (a.bindNormals) addScaled(nb, a.normalMatrices + kMatrixFloats * in.joint, in.weight);
        }
        std::memcpy(a.outPositions + 3 * v, y, sizeof y);
        if (a.bindNormals) transformNormal(nb.m, a.bindNormals + 3 * v, a.outNormals + 3 * v);
    }
}

#else  // SIMD targets

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using D4 = hn::Full128<float>;
using V = hn::Vec<DF>;
constexpr size_t kLanes = hn::MaxLanes(DF());
constexpr size_t kRegs = kMatrixFloats / kLanes;
static_assert(kLanes >= 4 && kLanes <= 16, "a matrix spans 1, 2 or 4 registers");
// With 16 lanes the un-reduced products of four vertices are summed together (sumFour):
// fewer shuffles, one normalisation and one store per four vertices.
constexpr size_t kBatch = kLanes == 16 ? 4 : 1;

// Lane -> component of a [x y z w] block: columns c0, c1, c2 take x, y, z; the translation
// column takes lane 3 (replaced by 1, or 0 for normals, through translationLanes()).
alignas(64) constexpr int32_t kPointIndex[16] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
// Seed influences are [weight lx ly lz] in memory: columns take lanes 1, 2, 3, and 0.
alignas(64) constexpr int32_t kSeedIndex[16] = {1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 0, 0, 0, 0};
// Four [x y z _] blocks <-> 12 packed floats (x0 y0 z0 x1 ...).
alignas(64) constexpr int32_t kPackIndex[16] = {0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15};
alignas(64) constexpr int32_t kUnpackIndex[16] = {0, 1, 2, 2, 3, 4, 5, 5, 6, 7, 8, 8, 9, 10, 11, 11};

// A blended matrix: kRegs registers of D (a template so that `if constexpr` on the lane
// count discards the other targets' branches).
template <class D>
struct BlendOf {
    hn::Vec<D> r[kRegs];
};
using Blend = BlendOf<DF>;

// The translation column's lanes in the last register (used only when kRegs < 4).
template <class D>
HWY_INLINE auto translationLanes(D d) {
    return hn::Not(hn::FirstN(d, hn::MaxLanes(d) - 4));
}

HWY_INLINE void blendFirst(DF d, Blend& b, const float* HWY_RESTRICT m, float w) {
    const V wv = hn::Set(d, w);
    for (size_t r = 0; r < kRegs; ++r) b.r[r] = hn::Mul(wv, hn::Load(d, m + r * kLanes));
}

HWY_INLINE void blendAdd(DF d, Blend& b, const float* HWY_RESTRICT m, float w) {
    const V wv = hn::Set(d, w);
    for (size_t r = 0; r < kRegs; ++r) b.r[r] = hn::MulAdd(wv, hn::Load(d, m + r * kLanes), b.r[r]);
}

HWY_INLINE const float* matrix(const float* HWY_RESTRICT matrices, size_t joint) {
    return matrices + joint * kMatrixFloats;
}

HWY_INLINE Blend blendPacked(DF d, const float* HWY_RESTRICT mats, const PaletteVertex& pv) {
    Blend b;
    blendFirst(d, b, matrix(mats, pv.joints[0]), pv.weights[0]);
    blendAdd(d, b, matrix(mats, pv.joints[1]), pv.weights[1]);
    blendAdd(d, b, matrix(mats, pv.joints[2]), pv.weights[2]);
    blendAdd(d, b, matrix(mats, pv.joints[3]), pv.weights[3]);
    return b;
}

// The registers' lane-wise products M (.) [x..|y..|z..|t..] summed over registers: with 4
// lanes the transformed vector itself, with more its 128-bit blocks still to be added.
// `p` has 4 readable floats; `fourth` is the translation column's factor (1 or 0).
template <class D>
HWY_INLINE hn::Vec<D> columnProducts(D d, const BlendOf<D>& b, const float* HWY_RESTRICT p,
                                     float fourth) {
    if constexpr (hn::MaxLanes(D()) == 4) {
        const hn::Vec<D> last = fourth != 0.0f ? b.r[3] : hn::Zero(d);
        return hn::MulAdd(b.r[0], hn::Set(d, p[0]),
                          hn::MulAdd(b.r[1], hn::Set(d, p[1]), hn::MulAdd(b.r[2], hn::Set(d, p[2]), last)));
    } else {
        const hn::Vec<D> dup = hn::LoadDup128(d, p);
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
        if constexpr (hn::MaxLanes(D()) == 16) {
            // One masked permute instead of permute + blend (GCC does not fuse them).
            const __m512i idx = _mm512_load_si512(kPointIndex);
            const hn::Vec<D> x{_mm512_mask_permutexvar_ps(hn::Set(d, fourth).raw, 0x0FFF, idx, dup.raw)};
            return hn::Mul(b.r[0], x);
        }
#endif
        hn::Vec<D> sum = hn::Zero(d);
        for (size_t r = 0; r < kRegs; ++r) {
            hn::Vec<D> x = hn::TableLookupLanes(dup, hn::SetTableIndices(d, kPointIndex + r * kLanes));
            if (r == kRegs - 1) x = hn::IfThenElse(translationLanes(d), hn::Set(d, fourth), x);
            sum = r == 0 ? hn::Mul(b.r[0], x) : hn::MulAdd(b.r[r], x, sum);
        }
        return sum;
    }
}

// Adds the 128-bit blocks of v: [a | b | c | d] -> a + b + c + d.
template <class D>
HWY_INLINE hn::Vec<D4> sumBlocks(D d, hn::Vec<D> v) {
    if constexpr (hn::MaxLanes(D()) == 4) {
        (void)d;
        return v;
    } else {
        const hn::Half<D> dh;
        return sumBlocks(dh, hn::Add(hn::LowerHalf(dh, v), hn::UpperHalf(dh, v)));
    }
}

// Four vertices' 16-lane products -> [vertex 0 | vertex 1 | vertex 2 | vertex 3], each
// block the sum of that vertex's four blocks (pairwise block swaps, then 256-bit halves).
template <class D>
HWY_INLINE hn::Vec<D> sumFour(D d, const hn::Vec<D> (&p)[4]) {
    const hn::Vec<D> s01 =
        hn::Add(hn::OddEvenBlocks(p[1], p[0]), hn::SwapAdjacentBlocks(hn::OddEvenBlocks(p[0], p[1])));
    const hn::Vec<D> s23 =
        hn::Add(hn::OddEvenBlocks(p[3], p[2]), hn::SwapAdjacentBlocks(hn::OddEvenBlocks(p[2], p[3])));
    return hn::Add(hn::ConcatLowerLower(d, s23, s01), hn::ConcatUpperUpper(d, s23, s01));
}

// Each 128-bit block [x y z 0] of n normalised, or the block of `fallback` where n is ~0.
// rsqrt estimate plus one Newton step: relative error ~1e-7.
template <class D>
HWY_INLINE hn::Vec<D> normalizeBlocks(D d, hn::Vec<D> n, hn::Vec<D> fallback) {
    const hn::Vec<D> sq = hn::Mul(n, n);
    const hn::Vec<D> pairs = hn::Add(sq, hn::Shuffle2301(sq));
    const hn::Vec<D> len2 = hn::Add(pairs, hn::Shuffle1032(pairs));
    const hn::Vec<D> y = hn::ApproximateReciprocalSqrt(len2);
    const hn::Vec<D> halfLen2 = hn::Mul(hn::Set(d, 0.5f), len2);
    const hn::Vec<D> inv = hn::Mul(y, hn::NegMulAdd(halfLen2, hn::Mul(y, y), hn::Set(d, 1.5f)));
    return hn::IfThenElse(hn::Gt(len2, hn::Set(d, 1e-30f)), hn::Mul(n, inv), fallback);
}

// Writes lanes 0..2 of r to out[0..2]; `last`: without touching out[3].
HWY_INLINE void storeVec3(hn::Vec<D4> r, float* HWY_RESTRICT out, bool last) {
    const D4 d4;
    if (!last) {
        hn::StoreU(r, d4, out);
        return;
    }
    alignas(16) float tmp[4];
    hn::Store(r, d4, tmp);
    std::memcpy(out, tmp, 3 * sizeof(float));
}

// One vertex from its products (pp: point, np: normal); n = its bind normal (kNormals).
template <bool kNormals>
HWY_INLINE void finishOne(DF d, V pp, V np, const float* HWY_RESTRICT n, float* HWY_RESTRICT outP,
                          float* HWY_RESTRICT outN, bool last) {
    storeVec3(sumBlocks(d, pp), outP, last);
    if constexpr (kNormals) {
        const D4 d4;
        storeVec3(normalizeBlocks(d4, sumBlocks(d, np), hn::LoadU(d4, n)), outN, last);
    } else {
        (void)np, (void)n, (void)outN;
    }
}

// Four vertices' results (16 lanes only) as [v0 | v1 | v2 | v3] blocks: positions, and
// with kNormals the unit normals (n = the first vertex's bind normal, 16 floats readable).
template <bool kNormals, class Products>
HWY_INLINE void fourVertices(DF d, const Products& products, size_t v, const float* HWY_RESTRICT n,
                             V& positions, V& normals) {
    V pp[4], np[4] = {hn::Zero(d), hn::Zero(d), hn::Zero(d), hn::Zero(d)};
    // Written out: GCC keeps the four vertices in registers only when unrolled.
    products(v, pp[0], np[0]);
    products(v + 1, pp[1], np[1]);
    products(v + 2, pp[2], np[2]);
    products(v + 3, pp[3], np[3]);
    positions = sumFour(d, pp);
    if constexpr (kNormals) {
        const V fallback = hn::TableLookupLanes(hn::LoadU(d, n), hn::SetTableIndices(d, kUnpackIndex));
        normals = normalizeBlocks(d, sumFour(d, np), fallback);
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

// Runs `products(v, pp, np)` (the vertex's point and normal products) for every vertex of
// [begin, end) and stores the results, four at a time where the target has 16 lanes.
// (Non-temporal stores of whole output lines were measured slower here, even at 4M
// vertices, so outputs go through the caches.)
template <bool kNormals, class Products>
HWY_INLINE void forEachVertex(size_t begin, size_t end, const float* HWY_RESTRICT normals,
                              float* HWY_RESTRICT outP, float* HWY_RESTRICT outN,
                              const Products& products) {
    const DF d;
    size_t v = begin;
    if constexpr (kBatch == 4) {
        for (; v + 4 <= end; v += 4) {
            V pos, nrm;
            fourVertices<kNormals>(d, products, v, kNormals ? normals + 3 * v : nullptr, pos, nrm);
            const bool exact = v + 8 > end;
            storeTwelve(d, pos, outP + 3 * v, exact);
            if constexpr (kNormals) storeTwelve(d, nrm, outN + 3 * v, exact);
        }
    }
    for (; v < end; ++v) {
        V pp, np = hn::Zero(d);
        products(v, pp, np);
        finishOne<kNormals>(d, pp, np, kNormals ? normals + 3 * v : nullptr, outP + 3 * v,
                            kNormals ? outN + 3 * v : nullptr, v + 1 == end);
    }
}

template <bool kNormals>
void skinPacked(const PaletteKernelArgs& a, size_t begin, size_t end) {
    const DF d;
    const PaletteVertex* HWY_RESTRICT in = a.packed;
    const float* HWY_RESTRICT mats = a.matrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals>(begin, end, normals, a.outPositions, a.outNormals,
                            [&](size_t v, V& pp, V& np) HWY_ATTR {
                                const Blend b = blendPacked(d, mats, in[v]);
                                pp = columnProducts(d, b, in[v].position, 1.0f);
                                if constexpr (kNormals) np = columnProducts(d, b, normals + 3 * v, 0.0f);
                            });
}

template <bool kNormals>
void skinWide(const PaletteKernelArgs& a, size_t begin, size_t end) {
    const DF d;
    const size_t s = static_cast<size_t>(a.slotCount);
    const float* HWY_RESTRICT positions = a.positions;
    const std::uint16_t* HWY_RESTRICT joints = a.joints;
    const float* HWY_RESTRICT weights = a.weights;
    const float* HWY_RESTRICT mats = a.matrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals>(begin, end, normals, a.outPositions, a.outNormals,
                            [&](size_t v, V& pp, V& np) HWY_ATTR {
                                Blend b;
                                blendFirst(d, b, matrix(mats, joints[s * v]), weights[s * v]);
                                for (size_t k = 1; k < s; ++k)
                                    blendAdd(d, b, matrix(mats, joints[s * v + k]), weights[s * v + k]);
                                pp = columnProducts(d, b, positions + 3 * v, 1.0f);
                                if constexpr (kNormals) np = columnProducts(d, b, normals + 3 * v, 0.0f);
                            });
}

void SkinPaletteRangeImpl(const PaletteKernelArgs& a, size_t begin, size_t end) {
    const bool normals = a.bindNormals != nullptr;
    if (a.layout == PaletteLayout::Packed4)
        normals ? skinPacked<true>(a, begin, end) : skinPacked<false>(a, begin, end);
    else
        normals ? skinWide<true>(a, begin, end) : skinWide<false>(a, begin, end);
}

// sum_k w_k M_jk (.) [lx..|ly..|lz..|1..] over the vertex's influences, summed over
// registers: the seed formula's point products (see columnProducts()).
template <class D>
HWY_INLINE hn::Vec<D> seedProducts(D d, const float* HWY_RESTRICT mats, const Influence* slots, size_t s) {
    if constexpr (hn::MaxLanes(D()) == 4) {
        hn::Vec<D> acc = hn::Zero(d);
        for (size_t k = 0; k < s; ++k) {
            const float* m = matrix(mats, slots[k].joint);
            const glm::vec3& l = slots[k].local;
            const hn::Vec<D> t = hn::MulAdd(
                hn::Load(d, m), hn::Set(d, l.x),
                hn::MulAdd(hn::Load(d, m + 4), hn::Set(d, l.y),
                           hn::MulAdd(hn::Load(d, m + 8), hn::Set(d, l.z), hn::Load(d, m + 12))));
            acc = hn::MulAdd(hn::Set(d, slots[k].weight), t, acc);
        }
        return acc;
    } else {
        // [w lx ly lz] -> [lx.. | ly.. | lz.. | w..], times [w.. | w.. | w.. | 1..].
        hn::Vec<D> acc = hn::Zero(d);
        for (size_t k = 0; k < s; ++k) {
            const float* m = matrix(mats, slots[k].joint);
            const hn::Vec<D> dup = hn::LoadDup128(d, &slots[k].weight);
            const hn::Vec<D> wv = hn::Set(d, slots[k].weight);
            for (size_t r = 0; r < kRegs; ++r) {
                const hn::Vec<D> x = hn::TableLookupLanes(dup, hn::SetTableIndices(d, kSeedIndex + r * kLanes));
                const hn::Vec<D> scale =
                    r == kRegs - 1 ? hn::IfThenElse(translationLanes(d), hn::Set(d, 1.0f), wv) : wv;
                acc = hn::MulAdd(hn::Load(d, m + r * kLanes), hn::Mul(x, scale), acc);
            }
        }
        return acc;
    }
}

template <bool kNormals>
void skinSeed(const SeedKernelArgs& a, size_t begin, size_t end) {
    static_assert(offsetof(Influence, local) == offsetof(Influence, weight) + sizeof(float),
                  "seed influences read as [weight lx ly lz]");
    const DF d;
    const size_t s = static_cast<size_t>(a.slotCount);
    const Influence* HWY_RESTRICT influences = a.influences;
    const float* HWY_RESTRICT mats = a.jointMatrices;
    const float* HWY_RESTRICT normalMats = a.normalMatrices;
    const float* HWY_RESTRICT normals = a.bindNormals;
    forEachVertex<kNormals>(begin, end, normals, a.outPositions, a.outNormals,
                            [&](size_t v, V& pp, V& np) HWY_ATTR {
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

void SkinSeedRangeImpl(const SeedKernelArgs& a, size_t begin, size_t end) {
    if (a.bindNormals)
        skinSeed<true>(a, begin, end);
    else
        skinSeed<false>(a, begin, end);
}

#endif  // HWY_TARGET == HWY_SCALAR

}  // namespace

const char* TargetNameImpl() { return hwy::TargetName(HWY_TARGET); }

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

std::string dispatchedTargetName() { return HWY_DYNAMIC_DISPATCH(TargetNameImpl)(); }

std::vector<KernelTarget> availableKernelTargets() {
    std::vector<KernelTarget> out;
    for (std::int64_t bits : hwy::SupportedAndGeneratedTargets())
        out.push_back({bits, hwy::TargetName(bits)});
    return out;
}

ScopedKernelTarget::ScopedKernelTarget(std::int64_t bits) { hwy::SetSupportedTargetsForTest(bits); }
ScopedKernelTarget::~ScopedKernelTarget() { hwy::SetSupportedTargetsForTest(0); }

}  // namespace core::simd
#endif  // HWY_ONCE
