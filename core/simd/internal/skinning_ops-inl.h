// Building blocks of the CPU skinning kernels, compiled once per Highway target by every
// kernel file that includes it after <hwy/foreach_target.h> (the Highway "-inl.h" pattern:
// the include guard toggles with HWY_TARGET_TOGGLE). Internal to core/simd/.
//
// One skinning matrix is 16 floats [c0 | c1 | c2 | t] (skinning/palette_mesh.h). On a target of
// L float lanes a matrix fills kRegs = 16 / L registers (AVX-512: 1, AVX2: 2, SSE: 4). Per
// vertex:
//   B  = sum_k w_k M[j_k]                     (kRegs multiplies / FMAs per influence)
//   y  = c0 x + c1 y + c2 z + t of B          (with L >= 8: multiply by [x..|y..|z..|1..],
//                                             then add the 128-bit blocks together)
// With normals the same B's columns c0..c2 transform the bind normal; renormalising it (when
// asked) is an rsqrt estimate plus one Newton step. With 16 lanes four vertices are finished
// together: their block sums share shuffles, and one normalisation serves the four.

#if defined(CORE_SIMD_SKINNING_OPS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef CORE_SIMD_SKINNING_OPS_INL_H_
#undef CORE_SIMD_SKINNING_OPS_INL_H_
#else
#define CORE_SIMD_SKINNING_OPS_INL_H_
#endif

#include <hwy/highway.h>

#include <cmath>
#include <cstring>

#include "core/skinned_mesh.h"
#include "core/skinning/palette_mesh.h"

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
    for (int i = 0; i < 3; ++i)
        out[i] = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i];
}

// The rotation part of m applied to n; with `unit` renormalised (n itself where that has
// zero length).
inline void transformNormal(const float* m, const float* n, float* out, bool unit) {
    float r[3];
    for (int i = 0; i < 3; ++i) r[i] = m[i] * n[0] + m[4 + i] * n[1] + m[8 + i] * n[2];
    const float len2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (!unit) {
        std::memcpy(out, r, sizeof r);
    } else if (len2 > 1e-30f) {
        const float inv = 1.0f / std::sqrt(len2);
        for (int i = 0; i < 3; ++i) out[i] = r[i] * inv;
    } else {
        for (int i = 0; i < 3; ++i) out[i] = n[i];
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
alignas(64) constexpr int32_t kPackIndex[16] = {0,  1,  2,  4,  5,  6,  8,  9,
                                                10, 12, 13, 14, 15, 15, 15, 15};
alignas(64) constexpr int32_t kUnpackIndex[16] = {0, 1, 2, 2, 3, 4,  5,  5,
                                                  6, 7, 8, 8, 9, 10, 11, 11};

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
        return hn::MulAdd(
            b.r[0], hn::Set(d, p[0]),
            hn::MulAdd(b.r[1], hn::Set(d, p[1]), hn::MulAdd(b.r[2], hn::Set(d, p[2]), last)));
    } else {
        const hn::Vec<D> dup = hn::LoadDup128(d, p);
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
        if constexpr (hn::MaxLanes(D()) == 16) {
            // One masked permute instead of permute + blend (GCC does not fuse them).
            const __m512i idx = _mm512_load_si512(kPointIndex);
            const hn::Vec<D> x{
                _mm512_mask_permutexvar_ps(hn::Set(d, fourth).raw, 0x0FFF, idx, dup.raw)};
            return hn::Mul(b.r[0], x);
        }
#endif
        hn::Vec<D> sum = hn::Zero(d);
        for (size_t r = 0; r < kRegs; ++r) {
            hn::Vec<D> x =
                hn::TableLookupLanes(dup, hn::SetTableIndices(d, kPointIndex + r * kLanes));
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
    const hn::Vec<D> s01 = hn::Add(hn::OddEvenBlocks(p[1], p[0]),
                                   hn::SwapAdjacentBlocks(hn::OddEvenBlocks(p[0], p[1])));
    const hn::Vec<D> s23 = hn::Add(hn::OddEvenBlocks(p[3], p[2]),
                                   hn::SwapAdjacentBlocks(hn::OddEvenBlocks(p[2], p[3])));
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

// Normalises `count` packed xyz normals n in place, each one of ~zero length replaced by
// the same vertex's `fallback` (packed xyz too). The same arithmetic as normalizeBlocks()
// (rsqrt estimate plus one Newton step), but on kLanes vertices at once: the kernels write
// a block of unnormalised normals and then pass over it here while it is still in the
// first-level cache, which costs less than one 128-bit normalisation per vertex.
HWY_INLINE void normalizePacked(float* HWY_RESTRICT n, const float* HWY_RESTRICT fallback,
                                size_t count) {
    const DF d;
    const V tiny = hn::Set(d, 1e-30f), half = hn::Set(d, 0.5f), threeHalves = hn::Set(d, 1.5f);
    size_t i = 0;
    for (; i + kLanes <= count; i += kLanes) {
        V x, y, z;
        hn::LoadInterleaved3(d, n + 3 * i, x, y, z);
        const V len2 = hn::MulAdd(z, z, hn::MulAdd(y, y, hn::Mul(x, x)));
        const V r = hn::ApproximateReciprocalSqrt(len2);
        const V inv = hn::Mul(r, hn::NegMulAdd(hn::Mul(half, len2), hn::Mul(r, r), threeHalves));
        x = hn::Mul(x, inv);
        y = hn::Mul(y, inv);
        z = hn::Mul(z, inv);
        const auto usable = hn::Gt(len2, tiny);
        if (!hn::AllTrue(d, usable)) {
            V fx, fy, fz;
            hn::LoadInterleaved3(d, fallback + 3 * i, fx, fy, fz);
            x = hn::IfThenElse(usable, x, fx);
            y = hn::IfThenElse(usable, y, fy);
            z = hn::IfThenElse(usable, z, fz);
        }
        hn::StoreInterleaved3(x, y, z, d, n + 3 * i);
    }
    for (; i < count; ++i) {
        float* v = n + 3 * i;
        const float len2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        if (len2 > 1e-30f) {
            const float inv = 1.0f / std::sqrt(len2);
            for (int c = 0; c < 3; ++c) v[c] *= inv;
        } else {
            std::memcpy(v, fallback + 3 * i, 3 * sizeof(float));
        }
    }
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

// Writes lanes 0..2 of r to out[0..2] and nothing else (out[3] may belong to a vertex
// written earlier): 8 + 4 bytes on x86 (an AVX-512 masked store measured no faster).
HWY_INLINE void storeVec3Exact(hn::Vec<D4> r, float* HWY_RESTRICT out) {
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_SSSE3
    _mm_storel_pi(reinterpret_cast<__m64*>(out), r.raw);
    _mm_store_ss(out + 2, _mm_movehl_ps(r.raw, r.raw));
#else  // EMU128 (clang builds) and other architectures
    alignas(16) float lanes[4];
    hn::Store(r, D4(), lanes);
    std::memcpy(out, lanes, 3 * sizeof(float));
#endif
}

// sum_k w_k M_jk (.) [lx..|ly..|lz..|1..] over the vertex's influences, summed over
// registers: the seed formula's point products (see columnProducts()).
template <class D>
HWY_INLINE hn::Vec<D> seedProducts(D d, const float* HWY_RESTRICT mats, const Influence* slots,
                                   size_t s) {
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
                const hn::Vec<D> x =
                    hn::TableLookupLanes(dup, hn::SetTableIndices(d, kSeedIndex + r * kLanes));
                const hn::Vec<D> scale =
                    r == kRegs - 1 ? hn::IfThenElse(translationLanes(d), hn::Set(d, 1.0f), wv) : wv;
                acc = hn::MulAdd(hn::Load(d, m + r * kLanes), hn::Mul(x, scale), acc);
            }
        }
        return acc;
    }
}

#endif  // HWY_TARGET == HWY_SCALAR

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace simd
}  // namespace core
HWY_AFTER_NAMESPACE();

#endif  // include guard
