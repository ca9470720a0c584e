// Dual quaternion skinning kernels, compiled once per Highway target (foreach_target.h) and
// dispatched at run time like skinning_kernels.cpp. The method: L. Kavan, S. Collins,
// J. Zara, C. O'Sullivan, "Geometric skinning with approximate dual quaternion blending",
// ACM TOG 27(4), 2008 (core/skinning/dqs.h has the formulas).
//
// Layout: every 128-bit block holds one vertex's 4-vector ([x y z w] of a quaternion part, a
// position or a normal), so a register of L lanes works on B = L / 4 vertices at once
// (AVX-512: 4, AVX2: 2, SSE4: 1) and all the arithmetic, cross products included, stays
// inside blocks (in-block permutes, no gathers). Per group of B vertices and influence k:
// the joints' [real | dual] records (32 bytes each) are loaded whole and split into a real
// and a dual register with one block shuffle each; the weight of slot k is broadcast inside
// each vertex's block; the sign of dot(real_k, real_0) flips it (antipodality). Then the
// blend is normalised (rsqrt estimate + one Newton step), and position and normal are
// transformed. A group with a degenerate blend is redone vertex by vertex by the scalar
// code (skinDqsVertex), which falls back to linear blend and counts it. Ranges shorter than
// a group and the Wide layout use one vertex per 128-bit register. The SCALAR target (plain
// SSE2 x86-64) runs skinDqsVertex for every vertex.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/simd/dqs_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <cstring>

#include "core/skinning/dqs.h"

HWY_BEFORE_NAMESPACE();
namespace core {
namespace simd {
namespace HWY_NAMESPACE {
namespace {

// EMU128 (Highway's portable fallback, which clang builds where GCC builds SCALAR) has no
// x86 registers for the in-block permutes either: it takes the per-vertex path too.
#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128

void SkinDqsRangeImpl(const DqsKernelArgs& a, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) skinDqsVertex(a, v);
}

#else  // SIMD targets

static_assert(HWY_ARCH_X86, "the in-block permutes below use x86 intrinsics");

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::ScalableTag<float>;
using D4 = hn::Full128<float>;

// The same permutation of every 128-bit block (immediate as _MM_SHUFFLE).
template <int kImm>
HWY_INLINE __m128 permuteBlocks(__m128 v) {
    return _mm_shuffle_ps(v, v, kImm);
}
#if HWY_TARGET <= HWY_AVX2
template <int kImm>
HWY_INLINE __m256 permuteBlocks(__m256 v) {
    return _mm256_permute_ps(v, kImm);
}
#endif
#if HWY_TARGET <= HWY_AVX3
template <int kImm>
HWY_INLINE __m512 permuteBlocks(__m512 v) {
    return _mm512_permute_ps(v, kImm);
}
#endif

constexpr int kYzxw = _MM_SHUFFLE(3, 0, 2, 1);

template <class V>
HWY_INLINE V yzxw(V v) {
    return V{permuteBlocks<kYzxw>(v.raw)};
}

// a x b in every block (lane 3: a.w b.w - a.w b.w = 0): (a * b.yzx - a.yzx * b).yzx.
template <class V>
HWY_INLINE V cross(V a, V b) {
    return yzxw(hn::MulSub(a, yzxw(b), hn::Mul(yzxw(a), b)));
}

// The 4-lane dot product of every block, broadcast inside the block.
template <class V>
HWY_INLINE V dot4(V a, V b) {
    const V sq = hn::Mul(a, b);
    const V pairs = hn::Add(sq, hn::Shuffle2301(sq));
    return hn::Add(pairs, hn::Shuffle1032(pairs));
}

// Lanes 0..2 of every block kept, lane 3 cleared (positions read with a neighbour's bytes).
alignas(64) constexpr int32_t kXyzBits[16] = {-1, -1, -1, 0, -1, -1, -1, 0,
                                              -1, -1, -1, 0, -1, -1, -1, 0};
// Packed xyz triples <-> [x y z _] blocks, for 2 and 4 blocks.
alignas(64) constexpr int32_t kUnpack4[16] = {0, 1, 2, 2, 3, 4, 5, 5, 6, 7, 8, 8, 9, 10, 11, 11};
alignas(64) constexpr int32_t kPack4[16] = {0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 15, 15, 15, 15};
alignas(32) constexpr int32_t kUnpack2[8] = {0, 1, 2, 2, 3, 4, 5, 5};
alignas(32) constexpr int32_t kPack2[8] = {0, 1, 2, 4, 5, 6, 7, 7};

template <class D>
constexpr size_t blocksOf() {
    return hn::MaxLanes(D()) / 4;
}

template <class D>
HWY_INLINE hn::Vec<D> xyzOnly(D d, hn::Vec<D> v) {
    const hn::RebindToSigned<D> di;
    return hn::And(v, hn::BitCast(d, hn::Load(di, kXyzBits)));
}

// Blocks [x y z _] of B consecutive xyz triples from `p` (4 B floats readable).
template <class D>
HWY_INLINE hn::Vec<D> loadTriples(D d, const float* HWY_RESTRICT p) {
    constexpr size_t kB = blocksOf<D>();
    if constexpr (kB == 1) {
        return hn::LoadU(d, p);
    } else {
        const int32_t* idx = kB == 2 ? kUnpack2 : kUnpack4;
        return hn::TableLookupLanes(hn::LoadU(d, p), hn::SetTableIndices(d, idx));
    }
}

// Stores the xyz of B blocks as 3 B floats; `exact`: nothing past them (else up to one
// block more, which later vertices of the same call overwrite).
template <class D>
HWY_INLINE void storeTriples(D d, hn::Vec<D> v, float* HWY_RESTRICT out, bool exact) {
    constexpr size_t kB = blocksOf<D>();
    if constexpr (kB == 1) {
        if (!exact) {
            hn::StoreU(v, d, out);
            return;
        }
        alignas(16) float tmp[4];
        hn::Store(v, d, tmp);
        std::memcpy(out, tmp, 3 * sizeof(float));
    } else {
        const int32_t* idx = kB == 2 ? kPack2 : kPack4;
        const hn::Vec<D> packed = hn::TableLookupLanes(v, hn::SetTableIndices(d, idx));
        if (exact)
            hn::BlendedStore(packed, hn::FirstN(d, 3 * kB), d, out);
        else
            hn::StoreU(packed, d, out);
    }
}

// The real and dual parts of the B joints' records: block i = joint joints[i]'s.
template <class D>
HWY_INLINE void loadDualQuats(D d, const float* HWY_RESTRICT q, const uint32_t* joints,
                              hn::Vec<D>& real, hn::Vec<D>& dual) {
    constexpr size_t kB = blocksOf<D>();
    if constexpr (kB == 1) {
        real = hn::Load(d, q + kDqsJointFloats * joints[0]);
        dual = hn::Load(d, q + kDqsJointFloats * joints[0] + 4);
    } else if constexpr (kB == 2) {
        const hn::Vec<D> a = hn::Load(d, q + kDqsJointFloats * joints[0]);
        const hn::Vec<D> b = hn::Load(d, q + kDqsJointFloats * joints[1]);
        real = hn::ConcatLowerLower(d, b, a);
        dual = hn::ConcatUpperUpper(d, b, a);
    } else {
#if HWY_TARGET <= HWY_AVX3
        const __m512 a = _mm512_insertf32x8(
            _mm512_castps256_ps512(_mm256_load_ps(q + kDqsJointFloats * joints[0])),
            _mm256_load_ps(q + kDqsJointFloats * joints[1]), 1);
        const __m512 b = _mm512_insertf32x8(
            _mm512_castps256_ps512(_mm256_load_ps(q + kDqsJointFloats * joints[2])),
            _mm256_load_ps(q + kDqsJointFloats * joints[3]), 1);
        real = hn::Vec<D>{_mm512_shuffle_f32x4(a, b, _MM_SHUFFLE(2, 0, 2, 0))};
        dual = hn::Vec<D>{_mm512_shuffle_f32x4(a, b, _MM_SHUFFLE(3, 1, 3, 1))};
#endif
    }
}

// Adds w * sign * (real, dual) of the B joints to the blend, sign = -1 where the joint's
// real part is in the other hemisphere than the pivot's.
template <class D>
HWY_INLINE void blendInfluence(D d, const float* HWY_RESTRICT q, const uint32_t* joints,
                               hn::Vec<D> w, hn::Vec<D> pivot, hn::Vec<D>& real, hn::Vec<D>& dual) {
    hn::Vec<D> r, du;
    loadDualQuats(d, q, joints, r, du);
    const hn::Vec<D> signedW = hn::IfThenElse(hn::Lt(dot4(r, pivot), hn::Zero(d)), hn::Neg(w), w);
    real = hn::MulAdd(signedW, r, real);
    dual = hn::MulAdd(signedW, du, dual);
}

// The transform of the normalised blend: positions (and normals) of the B vertices. False
// when a blend is degenerate (nothing written then).
template <class D>
HWY_INLINE bool finishGroup(D d, hn::Vec<D> real, hn::Vec<D> dual, hn::Vec<D> p,
                            const float* HWY_RESTRICT normals, float* HWY_RESTRICT outP,
                            float* HWY_RESTRICT outN, bool exact) {
    const hn::Vec<D> norm2 = dot4(real, real);
    if (!hn::AllFalse(d, hn::Lt(norm2, hn::Set(d, kDqsDegenerateNorm2)))) return false;
    const hn::Vec<D> y0 = hn::ApproximateReciprocalSqrt(norm2);
    const hn::Vec<D> inv = hn::Mul(
        y0, hn::NegMulAdd(hn::Mul(hn::Set(d, 0.5f), norm2), hn::Mul(y0, y0), hn::Set(d, 1.5f)));
    const hn::Vec<D> r = hn::Mul(real, inv);
    const hn::Vec<D> du = hn::Mul(dual, inv);
    const hn::Vec<D> rw = hn::Broadcast<3>(r);
    const hn::Vec<D> two = hn::Set(d, 2.0f);
    // t = 2 (r_w d - d_w r + r x d)
    const hn::Vec<D> t = hn::Mul(
        two, hn::Add(hn::NegMulAdd(hn::Broadcast<3>(du), r, hn::Mul(rw, du)), cross(r, du)));
    // r p r* = p + r_w u + r x u, u = 2 r x p
    const hn::Vec<D> u = hn::Mul(two, cross(r, p));
    storeTriples(d, hn::Add(hn::Add(hn::MulAdd(rw, u, p), cross(r, u)), t), outP, exact);
    if (normals) {
        const hn::Vec<D> n = loadTriples(d, normals);
        const hn::Vec<D> un = hn::Mul(two, cross(r, n));
        storeTriples(d, hn::Add(hn::MulAdd(rw, un, n), cross(r, un)), outN, exact);
    }
    return true;
}

// Positions (lane 3 cleared) and weights of B consecutive packed vertices from v.
template <class D>
HWY_INLINE void loadPacked(D d, const PaletteVertex* HWY_RESTRICT in, size_t v, hn::Vec<D>& p,
                           hn::Vec<D>& w) {
    constexpr size_t kB = blocksOf<D>();
    if constexpr (kB == 1) {
        p = hn::LoadU(d, in[v].position);
        w = hn::Load(d, in[v].weights);
    } else if constexpr (kB == 2) {
        const hn::Vec<D> a = hn::LoadU(d, in[v].position);  // [position, joints | weights]
        const hn::Vec<D> b = hn::LoadU(d, in[v + 1].position);
        p = hn::ConcatLowerLower(d, b, a);
        w = hn::ConcatUpperUpper(d, b, a);
    } else {
#if HWY_TARGET <= HWY_AVX3
        const __m512 a = _mm512_loadu_ps(in[v].position);  // vertices v, v + 1
        const __m512 b = _mm512_loadu_ps(in[v + 2].position);
        p = hn::Vec<D>{_mm512_shuffle_f32x4(a, b, _MM_SHUFFLE(2, 0, 2, 0))};
        w = hn::Vec<D>{_mm512_shuffle_f32x4(a, b, _MM_SHUFFLE(3, 1, 3, 1))};
#endif
    }
    p = xyzOnly(d, p);
}

// B packed vertices from v: true when done, false when one of them is degenerate.
template <class D>
HWY_INLINE bool packedGroup(D d, const DqsKernelArgs& a, size_t v, bool exact) {
    constexpr size_t kB = blocksOf<D>();
    const float* HWY_RESTRICT q = a.dualQuaternions;
    hn::Vec<D> p, w;
    loadPacked(d, a.packed, v, p, w);
    uint32_t joints[kPackedSlots][kB];
    for (size_t i = 0; i < kB; ++i)
        for (int k = 0; k < kPackedSlots; ++k) joints[k][i] = a.packed[v + i].joints[k];
    hn::Vec<D> real, dual;
    loadDualQuats(d, q, joints[0], real, dual);
    const hn::Vec<D> pivot = real;
    const hn::Vec<D> w0 = hn::Broadcast<0>(w);
    real = hn::Mul(w0, real);
    dual = hn::Mul(w0, dual);
    blendInfluence(d, q, joints[1], hn::Broadcast<1>(w), pivot, real, dual);
    blendInfluence(d, q, joints[2], hn::Broadcast<2>(w), pivot, real, dual);
    blendInfluence(d, q, joints[3], hn::Broadcast<3>(w), pivot, real, dual);
    const bool normals = a.bindNormals != nullptr;
    return finishGroup(d, real, dual, p, normals ? a.bindNormals + 3 * v : nullptr,
                       a.outPositions + 3 * v, normals ? a.outNormals + 3 * v : nullptr, exact);
}

// One Wide-layout vertex (any slot count) in a 128-bit register.
HWY_INLINE bool wideVertex(const DqsKernelArgs& a, size_t v, bool exact) {
    const D4 d;
    const size_t s = static_cast<size_t>(a.slotCount);
    const uint32_t first = a.joints[s * v];
    hn::Vec<D4> real, dual;
    loadDualQuats(d, a.dualQuaternions, &first, real, dual);
    const hn::Vec<D4> pivot = real;
    const hn::Vec<D4> w0 = hn::Set(d, a.weights[s * v]);
    real = hn::Mul(w0, real);
    dual = hn::Mul(w0, dual);
    for (size_t k = 1; k < s; ++k) {
        const uint32_t joint = a.joints[s * v + k];
        blendInfluence(d, a.dualQuaternions, &joint, hn::Set(d, a.weights[s * v + k]), pivot, real,
                       dual);
    }
    const hn::Vec<D4> p = xyzOnly(d, hn::LoadU(d, a.positions + 3 * v));
    const bool normals = a.bindNormals != nullptr;
    return finishGroup(d, real, dual, p, normals ? a.bindNormals + 3 * v : nullptr,
                       a.outPositions + 3 * v, normals ? a.outNormals + 3 * v : nullptr, exact);
}

void SkinDqsRangeImpl(const DqsKernelArgs& a, size_t begin, size_t end) {
    if (a.layout == PaletteLayout::Wide) {
        for (size_t v = begin; v < end; ++v)
            if (!wideVertex(a, v, v + 1 == end)) skinDqsVertex(a, v);
        return;
    }
    const DF d;
    constexpr size_t kB = blocksOf<DF>();
    size_t v = begin;
    for (; v + kB <= end; v += kB)
        if (!packedGroup(d, a, v, v + 2 * kB > end))
            for (size_t i = 0; i < kB; ++i) skinDqsVertex(a, v + i);
    const D4 d4;
    for (; v < end; ++v)
        if (!packedGroup(d4, a, v, v + 1 == end)) skinDqsVertex(a, v);
}

#endif  // HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128

}  // namespace

}  // namespace HWY_NAMESPACE
}  // namespace simd
}  // namespace core
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace core::simd {

HWY_EXPORT(SkinDqsRangeImpl);

void skinDqsRange(const DqsKernelArgs& args, std::size_t begin, std::size_t end) {
    if (begin < end) HWY_DYNAMIC_DISPATCH(SkinDqsRangeImpl)(args, begin, end);
}

}  // namespace core::simd
#endif  // HWY_ONCE
