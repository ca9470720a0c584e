// Dual quaternion skinning: the method module, the scalar vertex and the cpu-dqs backend.
// L. Kavan, S. Collins, J. Zara, C. O'Sullivan, "Geometric skinning with approximate dual
// quaternion blending", ACM Transactions on Graphics 27(4), 2008 (section 3: the blend and
// the antipodality rule; the transform of a point by a unit dual quaternion).
#include "core/skinning/dqs.h"

#include <cmath>
#include <cstring>
#include <vector>

#include "core/assert.h"
#include "core/simd/skinning_kernels.h"
#include "core/simd/vertex_parallel.h"
#include "core/skinning/palette_backend_base.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

bool acceptsDqs(const Character& character, Report& report) {
    return acceptsBindPositionForm(character, "dual quaternion skinning", report);
}

// A dual quaternion in double: real part r (rotation), dual part d = 1/2 (0, t) r.
struct DualQuat {
    glm::dquat real{0.0, 0.0, 0.0, 0.0};
    glm::dquat dual{0.0, 0.0, 0.0, 0.0};
};

DualQuat toDualQuat(const RigidTransform& s) {
    const glm::dquat t(0.0, s.translation.x, s.translation.y, s.translation.z);
    return {s.rotation, 0.5 * (t * s.rotation)};
}

// det(m) inverse(transpose(m)): where a normal goes under m (columns c0 x c1 etc.).
glm::dmat3 cofactor(const glm::dmat3& m) {
    return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

// The translation of a unit dual quaternion: 2 d conj(r), vector part.
glm::dvec3 translationOf(const DualQuat& q) {
    const glm::dquat t = 2.0 * (q.dual * glm::conjugate(q.real));
    return {t.x, t.y, t.z};
}

}  // namespace

const MethodModule kDqsMethod{
    "dqs",
    "dual quaternion skinning",
    SkinningMethod::DualQuaternion,
    kDqsJointFloats,
    acceptsDqs,
    computeDqsJointData,
    [](const Character& c, const Pose& p, std::vector<glm::dvec3>& positions,
       std::vector<glm::dvec3>* normals) {
        referenceDqsCountingFallbacks(c, p, positions, normals);
    }};

bool computeDqsJointData(const Pose& bindPose, const Pose& pose, std::span<float> out) {
    const size_t joints = static_cast<size_t>(pose.jointCount());
    if (bindPose.jointCount() != pose.jointCount() || out.size() != joints * kDqsJointFloats)
        return false;
    for (size_t j = 0; j < joints; ++j) {
        const DualQuat q = toDualQuat(rigidSkinningTransform(bindPose, pose, j));
        const AffineTransform a = bindSpaceStretch(bindPose, pose, j);
        float* o = out.data() + j * kDqsJointFloats;
        const double values[8] = {q.real.x, q.real.y, q.real.z, q.real.w,
                                  q.dual.x, q.dual.y, q.dual.z, q.dual.w};
        for (int i = 0; i < 8; ++i) o[i] = float(values[i]);
        for (int r = 0; r < 3; ++r) {  // row r of A: three linear entries and the translation
            for (int c = 0; c < 3; ++c) o[8 + 4 * r + c] = float(a.linear[c][r]);
            o[8 + 4 * r + 3] = float(a.translation[r]);
        }
        for (int i = 20; i < kDqsJointFloats; ++i) o[i] = 0.0f;
    }
    return true;
}

std::size_t referenceDqsCountingFallbacks(const Character& character, const Pose& pose,
                                          std::vector<glm::dvec3>& positions,
                                          std::vector<glm::dvec3>* normals) {
    const SkinnedMesh& mesh = character.mesh;
    SKIN_ASSERT(pose.jointCount() == character.skeleton.jointCount(),
                "core::referenceDqs(): pose size");
    std::vector<DualQuat> joints(static_cast<size_t>(pose.jointCount()));
    std::vector<AffineTransform> stretch(joints.size());
    for (size_t j = 0; j < joints.size(); ++j) {
        joints[j] = toDualQuat(rigidSkinningTransform(character.bindPose, pose, j));
        stretch[j] = bindSpaceStretch(character.bindPose, pose, j);
    }
    const size_t n = static_cast<size_t>(mesh.vertexCount());
    positions.assign(n, glm::dvec3(0.0));
    if (normals) normals->assign(n, glm::dvec3(0.0));
    std::size_t fallbacks = 0;
    for (size_t v = 0; v < n; ++v) {
        const auto slots = mesh.influences(static_cast<int>(v));
        // Scale first, in the bind frame (the paper's section 4.1): the blended stretch.
        // Normalised by the weight sum, so rigid joints leave the bind position as it is.
        AffineTransform a{glm::dmat3(0.0), glm::dvec3(0.0)};
        double weightSum = 0.0;
        for (const Influence& in : slots) {
            a.linear += double(in.weight) * stretch[in.joint].linear;
            a.translation += double(in.weight) * stretch[in.joint].translation;
            weightSum += double(in.weight);
        }
        if (weightSum > 0.0) {
            a.linear /= weightSum;
            a.translation /= weightSum;
        } else {
            a = AffineTransform{};
        }
        const glm::dvec3 nbind(mesh.normals()[v]);
        const glm::dvec3 b = a.apply(glm::dvec3(mesh.positions()[v]));
        const glm::dvec3 nb = normalizeOr(cofactor(a.linear) * nbind, nbind);
        const glm::dquat& pivot =
            joints[slots[static_cast<size_t>(mesh.dominantSlot(static_cast<int>(v)))].joint].real;
        DualQuat blend;
        for (const Influence& in : slots) {
            if (in.weight == 0.0f) continue;
            const DualQuat& q = joints[in.joint];
            const double w = glm::dot(q.real, pivot) < 0.0 ? -double(in.weight) : double(in.weight);
            blend.real += w * q.real;
            blend.dual += w * q.dual;
        }
        const double norm2 = glm::dot(blend.real, blend.real);
        if (norm2 < double(kDqsDegenerateNorm2)) {  // linear blend of the joints' transforms
            ++fallbacks;
            glm::dvec3 nsum(0.0);
            for (const Influence& in : slots) {
                if (in.weight == 0.0f) continue;
                const DualQuat& q = joints[in.joint];
                positions[v] += double(in.weight) * (rotateDouble(q.real, b) + translationOf(q));
                nsum += double(in.weight) * rotateDouble(q.real, nb);
            }
            if (normals) (*normals)[v] = normalizeOr(nsum, nb);
            continue;
        }
        const double inv = 1.0 / std::sqrt(norm2);
        const DualQuat unit{blend.real * inv, blend.dual * inv};
        positions[v] = rotateDouble(unit.real, b) + translationOf(unit);
        if (normals) (*normals)[v] = rotateDouble(unit.real, nb);
    }
    return fallbacks;
}

namespace simd {
namespace {

// The vertex's slots as (joint, weight) in slot order.
struct Slots {
    std::uint32_t joint[kMaxInfluences];
    float weight[kMaxInfluences];
    int count = 0;
    const float* position = nullptr;
};

Slots slotsOf(const DqsKernelArgs& a, std::size_t v) {
    Slots s;
    if (a.layout == PaletteLayout::Packed4) {
        const PaletteVertex& pv = a.packed[v];
        s.count = kPackedSlots;
        for (int k = 0; k < kPackedSlots; ++k) {
            s.joint[k] = pv.joints[k];
            s.weight[k] = pv.weights[k];
        }
        s.position = pv.position;
    } else {
        const std::size_t n = static_cast<std::size_t>(a.slotCount);
        s.count = a.slotCount;
        for (std::size_t k = 0; k < n; ++k) {
            s.joint[k] = a.joints[n * v + k];
            s.weight[k] = a.weights[n * v + k];
        }
        s.position = a.positions + 3 * v;
    }
    return s;
}

glm::vec3 rotate(const float* q, const glm::vec3& p) {
    const glm::vec3 u(q[0], q[1], q[2]);
    const glm::vec3 t = 2.0f * glm::cross(u, p);
    return p + q[3] * t + glm::cross(u, t);
}

// 2 (r_w d - d_w r + r x d), vector parts: the translation of the unit dual quaternion (r, d).
glm::vec3 translation(const float* r, const float* d) {
    const glm::vec3 rv(r[0], r[1], r[2]), dv(d[0], d[1], d[2]);
    return 2.0f * (r[3] * dv - d[3] * rv + glm::cross(rv, dv));
}

void store(float* out, const glm::vec3& v) {
    std::memcpy(out, &v.x, 3 * sizeof(float));
}

// The weight-normalised blend of the slots' bind-space stretches (rows of A, dqs.h) applied
// to the bind position and, by its cofactor, to the bind normal.
void stretchBind(const DqsKernelArgs& a, const Slots& s, glm::vec3& b, glm::vec3& nb) {
    glm::mat3 linear(0.0f);
    glm::vec3 translation(0.0f);
    float weightSum = 0.0f;
    for (int k = 0; k < s.count; ++k) {
        const float* m = a.dualQuaternions + kDqsJointFloats * s.joint[k] + 8;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) linear[c][r] += s.weight[k] * m[4 * r + c];
            translation[r] += s.weight[k] * m[4 * r + 3];
        }
        weightSum += s.weight[k];
    }
    if (!(weightSum > 0.0f)) return;
    linear /= weightSum;
    translation /= weightSum;
    b = linear * b + translation;
    const glm::mat3 cof(glm::cross(linear[1], linear[2]), glm::cross(linear[2], linear[0]),
                        glm::cross(linear[0], linear[1]));
    nb = normalizeOr(cof * nb, nb);
}

}  // namespace

void skinDqsScalarRange(const DqsKernelArgs& args, std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) skinDqsVertex(args, v);
}

bool hasStretch(std::span<const float> jointData) {
    for (std::size_t j = 0; j + kDqsJointFloats <= jointData.size(); j += kDqsJointFloats)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                const float identity = c == r ? 1.0f : 0.0f;
                if (std::abs(jointData[j + 8 + std::size_t(4 * r + c)] - identity) > 1e-6f)
                    return true;
            }
    return false;
}

void skinDqsVertex(const DqsKernelArgs& a, std::size_t v) {
    const Slots s = slotsOf(a, v);
    glm::vec3 b(s.position[0], s.position[1], s.position[2]);
    glm::vec3 nb = a.bindNormals ? glm::vec3(a.bindNormals[3 * v], a.bindNormals[3 * v + 1],
                                             a.bindNormals[3 * v + 2])
                                 : glm::vec3(0.0f);
    if (a.scaled) stretchBind(a, s, b, nb);
    const float* pivot = a.dualQuaternions + kDqsJointFloats * s.joint[0];
    float r[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
    for (int k = 0; k < s.count; ++k) {
        const float* q = a.dualQuaternions + kDqsJointFloats * s.joint[k];
        const float dot = q[0] * pivot[0] + q[1] * pivot[1] + q[2] * pivot[2] + q[3] * pivot[3];
        const float w = dot < 0.0f ? -s.weight[k] : s.weight[k];
        for (int i = 0; i < 4; ++i) {
            r[i] += w * q[i];
            d[i] += w * q[4 + i];
        }
    }
    const float norm2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    if (norm2 < kDqsDegenerateNorm2) {
        if (a.fallbacks) a.fallbacks->fetch_add(1, std::memory_order_relaxed);
        glm::vec3 y(0.0f), n(0.0f);
        for (int k = 0; k < s.count; ++k) {
            const float* q = a.dualQuaternions + kDqsJointFloats * s.joint[k];
            y += s.weight[k] * (rotate(q, b) + translation(q, q + 4));
            n += s.weight[k] * rotate(q, nb);
        }
        store(a.outPositions + 3 * v, y);
        if (a.bindNormals) store(a.outNormals + 3 * v, normalizeOr(n, nb));
        return;
    }
    const float inv = 1.0f / std::sqrt(norm2);
    for (int i = 0; i < 4; ++i) {
        r[i] *= inv;
        d[i] *= inv;
    }
    store(a.outPositions + 3 * v, rotate(r, b) + translation(r, d));
    if (a.bindNormals) store(a.outNormals + 3 * v, rotate(r, nb));
}

}  // namespace simd

const BackendInfo kDqsBackendInfo{
    "cpu-dqs", "CPU dual quaternion (SIMD, threads)", &kDqsMethod, SkinningDevice::Cpu,
    "Dual quaternion skinning (Kavan et al. 2008): one unit dual quaternion per joint, blended per "
    "vertex with "
    "antipodality resolved against the largest weight, by SIMD kernels picked for this CPU at run "
    "time over "
    "worker threads; keeps the volume where linear blend collapses (twists)."};

namespace {

class CpuDqsBackend final : public PaletteFormBackend {
public:
    const BackendInfo& info() const override { return kDqsBackendInfo; }
    void setThreadCount(int threads) override { m_parallel.setThreadCount(threads); }
    int threadCount() const override { return m_parallel.threadCount(); }
    std::string simdTarget() const override { return simd::dispatchedTargetName(); }
    std::size_t lastFallbackCount() const override {
        return m_fallbacks.load(std::memory_order_relaxed);
    }

private:
    // Dual quaternion normals are rotated, not blended: they come out unit whatever `length`.
    bool deform(std::span<glm::vec3> positions, std::span<glm::vec3> normals,
                NormalLength) override {
        m_fallbacks.store(0, std::memory_order_relaxed);
        simd::DqsKernelArgs args = formArgs<simd::DqsKernelArgs>(positions, normals);
        args.dualQuaternions = m_jointData.data();
        args.fallbacks = &m_fallbacks;
        // Joints scaled relative to their bind pose take the scalar code (the SIMD kernels
        // blend the rigid part only); a rigid pose keeps the kernels.
        args.scaled = simd::hasStretch(m_jointData);
        if (args.scaled)
            runSplit<simd::DqsKernelArgs, simd::skinDqsScalarRange>(m_parallel, args,
                                                                    positions.size());
        else
            runSplit<simd::DqsKernelArgs, simd::skinDqsRange>(m_parallel, args, positions.size());
        return true;
    }

    simd::VertexParallel m_parallel;
    std::atomic<std::size_t> m_fallbacks{0};
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuDqsBackend() {
    return std::make_unique<CpuDqsBackend>();
}

}  // namespace core
