// The seed-form methods (rigid, linear blend with the lab's formula) and their CPU backends.
// Linear blend skinning: N. Magnenat-Thalmann, R. Laperriere, D. Thalmann, "Joint-dependent
// local deformations for hand animation and object grasping", Graphics Interface 1988.
#include "core/skinning/seed_form.h"

#include <cstdint>
#include <vector>

#include "core/assert.h"
#include "core/quaternion.h"
#include "core/simd/aligned_vector.h"
#include "core/simd/grouped_kernels.h"
#include "core/simd/skinning_kernels.h"
#include "core/simd/vertex_parallel.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/skinning_job.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

bool acceptsSeedForm(const Character& character, Report& report) {
    return bindPoseFitsSkeleton(character, "seed form", report);
}

void referenceRigid(const Character& character, const Pose& pose,
                    std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>* normals) {
    const SkinnedMesh& mesh = character.mesh;
    SKIN_ASSERT(pose.jointCount() == character.skeleton.jointCount(),
                "core::referenceRigid(): pose size");
    const size_t n = static_cast<size_t>(mesh.vertexCount());
    positions.assign(n, glm::dvec3(0.0));
    if (normals) normals->assign(n, glm::dvec3(0.0));
    for (size_t v = 0; v < n; ++v) {
        const int vertex = static_cast<int>(v);
        const Influence& in =
            mesh.influences(vertex)[static_cast<size_t>(mesh.dominantSlot(vertex))];
        const glm::dquat q = glm::normalize(toDouble(pose.orientations[in.joint]));
        positions[v] = glm::dvec3(pose.positions[in.joint]) + rotateDouble(q, glm::dvec3(in.local));
        if (normals) {
            const glm::dquat d =
                q *
                glm::conjugate(glm::normalize(toDouble(character.bindPose.orientations[in.joint])));
            const glm::dvec3 nb(mesh.normals()[v]);
            (*normals)[v] = normalizeOr(rotateDouble(d, nb), nb);
        }
    }
}

void storeQuat(const glm::quat& q, float* out) {
    out[0] = q.x;
    out[1] = q.y;
    out[2] = q.z;
    out[3] = q.w;
}

}  // namespace

const MethodModule kLbsSeedMethod{"lbs-seed",
                                  "linear blend, seed formula",
                                  SkinningMethod::LinearBlend,
                                  kSeedJointFloats,
                                  acceptsSeedForm,
                                  computeSeedJointData,
                                  referenceSeedLbs,
                                  true};
const MethodModule kRigidMethod{
    "rigid",         "rigid, dominant joint", SkinningMethod::Rigid, kSeedJointFloats,
    acceptsSeedForm, computeSeedJointData,    referenceRigid,        true};

bool computeSeedJointData(const Pose& bindPose, const Pose& pose, std::span<float> out) {
    const size_t joints = static_cast<size_t>(pose.jointCount());
    if (bindPose.jointCount() != pose.jointCount() || out.size() != joints * kSeedJointFloats)
        return false;
    for (size_t j = 0; j < joints; ++j) {
        float* r = out.data() + j * kSeedJointFloats;
        const glm::quat q = normalizeSafe(pose.orientations[j]);
        const glm::vec3& p = pose.positions[j];
        r[0] = p.x;
        r[1] = p.y;
        r[2] = p.z;
        r[3] = 1.0f;
        storeQuat(q, r + kSeedOrientationOffset);
        storeQuat(normalizeSafe(q * glm::conjugate(normalizeSafe(bindPose.orientations[j]))),
                  r + kSeedNormalRotationOffset);
    }
    return true;
}

void referenceSeedLbs(const Character& character, const Pose& pose,
                      std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>* normals) {
    referenceSkinLbs(character.mesh, pose, positions, normals ? &character.bindPose : nullptr,
                     normals);
}

void writeRigidMatrix(const glm::quat& qIn, const glm::vec3& p, float* out) {
    const glm::quat q = normalizeSafe(qIn);  // file quaternions are unit only to 1e-5
    const glm::vec3 axes[3] = {applyRotation(q, glm::vec3(1, 0, 0)),
                               applyRotation(q, glm::vec3(0, 1, 0)),
                               applyRotation(q, glm::vec3(0, 0, 1))};
    for (int c = 0; c < 3; ++c) {
        out[4 * c + 0] = axes[c].x;
        out[4 * c + 1] = axes[c].y;
        out[4 * c + 2] = axes[c].z;
        out[4 * c + 3] = 0.0f;
    }
    out[12] = p.x;
    out[13] = p.y;
    out[14] = p.z;
    out[15] = 1.0f;
}

const BackendInfo kRigidBackendInfo{
    "cpu-rigid", "CPU rigid (dominant joint)", &kRigidMethod, SkinningDevice::Cpu,
    "Each vertex follows only its largest-weight joint: shows why blending is "
    "needed."};
const BackendInfo kSeedBackendInfo{
    "cpu-lbs-seed", "CPU linear blend (seed formula, SIMD)", &kLbsSeedMethod, SkinningDevice::Cpu,
    "y = sum w_k (p_jk + q_jk x_k) on the seed's own data, each joint turned into "
    "a 3x4 matrix per frame and every non-zero influence transformed by SIMD code "
    "picked for this CPU at run time (one loop per influence count), over worker "
    "threads."};
const BackendInfo kSeedScalarBackendInfo{
    "cpu-lbs-seed-scalar", "CPU linear blend (seed formula, scalar)", &kLbsSeedMethod,
    SkinningDevice::Cpu,
    "y = sum w_k (p_jk + q_jk x_k) per vertex with quaternion rotations, "
    "single-threaded scalar code: the seed formula as written."};

namespace {

// What the seed-form backends (rigid, seed SIMD, seed scalar) keep from the character
// (copied: the backend keeps no reference to it), and the per-frame joint records.
class SeedFormBackend : public SkinningBackend {
public:
    using SkinningBackend::deformInPlace;
    using SkinningBackend::skin;

    bool prepare(const Character& character, Report& report) override {
        m_prepared = false;
        if (!info().module->accepts(character, report)) return false;
        const SkinnedMesh& mesh = character.mesh;
        m_influencesPerVertex = mesh.influencesPerVertex();
        m_influences.assign(mesh.influences().begin(), mesh.influences().end());
        m_bindNormals.assign(mesh.normals().begin(), mesh.normals().end());
        m_bindPose = character.bindPose;
        m_joints.assign(jointDataFloats(*info().module, m_bindPose.jointCount()), 0.0f);
        m_dominant.resize(static_cast<size_t>(mesh.vertexCount()));
        for (int v = 0; v < mesh.vertexCount(); ++v)
            m_dominant[static_cast<size_t>(v)] = static_cast<std::uint8_t>(mesh.dominantSlot(v));
        m_ownPositions.assign(m_dominant.size(), glm::vec3(0));
        m_ownNormals.assign(m_dominant.size(), glm::vec3(0));
        m_prepared = true;
        return true;
    }

    bool deformInPlace(const Pose& pose, bool withNormals, NormalLength length) override {
        return skin(pose, m_ownPositions,
                    withNormals ? std::span<glm::vec3>(m_ownNormals) : std::span<glm::vec3>(),
                    length);
    }

    // Seed form per vertex and slot: joint index + weight + local xyz read, plus (with
    // normals) the bind normal; position (and normal) written.
    std::size_t bytesPerVertex(bool withNormals) const override {
        const std::size_t in = static_cast<std::size_t>(m_influencesPerVertex) * sizeof(Influence);
        return in + sizeof(glm::vec3) + (withNormals ? 2 * sizeof(glm::vec3) : 0);
    }

protected:
    // Shared per-frame checks and the joint records; false when skin() must fail.
    bool beginFrame(const Pose& pose, std::span<glm::vec3> positions,
                    std::span<glm::vec3> normals) {
        if (!m_prepared || positions.size() != m_dominant.size()) return false;
        if (!normals.empty() && normals.size() != m_dominant.size()) return false;
        return info().module->computeJointData(m_bindPose, pose, m_joints);
    }

    // A job of type Job (SeedLbsJob or RigidJob) over this backend's data for one frame.
    template <class Job>
    Job makeJob(std::span<glm::vec3> positions, std::span<glm::vec3> normals) const {
        Job job;
        job.influencesPerVertex = m_influencesPerVertex;
        job.influences = m_influences;
        job.joints = m_joints;
        job.bindNormals = m_bindNormals;
        job.outPositions = positions;
        job.outNormals = normals;
        return job;
    }

    bool m_prepared = false;
    int m_influencesPerVertex = kSeedInfluences;
    std::vector<Influence> m_influences;
    std::vector<glm::vec3> m_bindNormals;
    Pose m_bindPose;
    std::vector<float> m_joints;  // per frame: the method's joint records, sized at prepare()
    std::vector<std::uint8_t> m_dominant;
    std::vector<glm::vec3> m_ownPositions;  // deformInPlace() output, sized at prepare()
    std::vector<glm::vec3> m_ownNormals;
};

class CpuRigidBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kRigidBackendInfo; }
    bool skin(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals,
              NormalLength) override {  // rotated normals: unit whatever the length
        if (!beginFrame(pose, positions, normals)) return false;
        RigidJob job = makeJob<RigidJob>(positions, normals);
        job.dominantSlots = m_dominant;
        return job.run();
    }
};

class CpuLbsSeedScalarBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kSeedScalarBackendInfo; }
    bool skin(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals,
              NormalLength length) override {
        if (!beginFrame(pose, positions, normals)) return false;
        SeedLbsJob job = makeJob<SeedLbsJob>(positions, normals);
        job.renormalise = length == NormalLength::Unit;
        return job.run();
    }
};

// The seed formula through the SIMD kernel: per frame each joint's record (p, q, d) is
// expanded into the matrices [R(q) | p] and [R(d) | 0], so every influence is one
// matrix-vector transform of its local position; the vertex data stay the seed's.
// With influence paths (the default) the influences are regrouped at prepare() by non-zero
// count (simd/influence_groups.h) where that pays (influencePathsPay()); otherwise every
// vertex runs the padded loop.
class CpuLbsSeedSimdBackend final : public SeedFormBackend {
public:
    explicit CpuLbsSeedSimdBackend(bool influencePaths) : m_influencePaths(influencePaths) {}
    const BackendInfo& info() const override { return kSeedBackendInfo; }
    std::string simdTarget() const override { return simd::dispatchedTargetName(); }
    void setThreadCount(int threads) override { m_parallel.setThreadCount(threads); }
    int threadCount() const override { return m_parallel.threadCount(); }

    std::size_t bytesPerVertex(bool withNormals) const override {
        return m_grouped ? m_groups.bytesPerVertex(withNormals)
                         : SeedFormBackend::bytesPerVertex(withNormals);
    }

    bool prepare(const Character& character, Report& report) override {
        if (!SeedFormBackend::prepare(character, report)) return false;
        m_grouped = false;
        if (m_influencePaths) {
            m_groups =
                simd::groupSeedInfluences(m_influences, m_influencesPerVertex, m_bindNormals);
            m_grouped = simd::influencePathsPay(m_groups.partition, m_influencesPerVertex);
            if (!m_grouped) m_groups = {};
        }
        const size_t joints = static_cast<size_t>(m_bindPose.jointCount());
        m_jointMatrices.assign(joints * kMatrixFloats, 0.0f);
        m_normalMatrices.assign(joints * kMatrixFloats, 0.0f);
        m_paddedNormals.assign(3 * m_bindNormals.size() + kNormalPadding, 0.0f);
        for (size_t v = 0; v < m_bindNormals.size(); ++v)
            for (int i = 0; i < 3; ++i)
                m_paddedNormals[3 * v + static_cast<size_t>(i)] = m_bindNormals[v][i];
        return true;
    }

    bool skin(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals,
              NormalLength length) override {
        if (!beginFrame(pose, positions, normals)) return false;
        expandJointRecords(!normals.empty());
        if (m_grouped) {
            simd::GroupedSeedArgs args;
            args.form = &m_groups;
            args.jointMatrices = m_jointMatrices.data();
            args.normalMatrices = m_normalMatrices.data();
            args.normals = !normals.empty();
            args.renormalise = length == NormalLength::Unit;
            args.meshNormals = m_paddedNormals.data();
            args.outPositions = &positions.data()->x;
            args.outNormals = normals.empty() ? nullptr : &normals.data()->x;
            runOver<simd::GroupedSeedArgs, simd::skinGroupedSeedRange>(args, positions.size());
            return true;
        }
        simd::SeedKernelArgs args;
        args.influences = m_influences.data();
        args.slotCount = m_influencesPerVertex;
        args.jointMatrices = m_jointMatrices.data();
        args.outPositions = &positions.data()->x;
        if (!normals.empty()) {
            args.normalMatrices = m_normalMatrices.data();
            args.bindNormals = m_paddedNormals.data();
            args.outNormals = &normals.data()->x;
            args.renormalise = length == NormalLength::Unit;
        }
        runOver<simd::SeedKernelArgs, simd::skinSeedRange>(args, positions.size());
        return true;
    }

private:
    template <class Args, void (*Kernel)(const Args&, std::size_t, std::size_t)>
    void runOver(const Args& args, std::size_t vertices) {
        m_parallel.run(
            vertices,
            [](const void* context, std::size_t begin, std::size_t end) {
                Kernel(*static_cast<const Args*>(context), begin, end);
            },
            &args);
    }

    void expandJointRecords(bool withNormals) {
        const size_t joints = static_cast<size_t>(m_bindPose.jointCount());
        for (size_t j = 0; j < joints; ++j) {
            const float* r = m_joints.data() + j * kSeedJointFloats;
            const float* q = r + kSeedOrientationOffset;
            writeRigidMatrix(glm::quat(q[3], q[0], q[1], q[2]), glm::vec3(r[0], r[1], r[2]),
                             &m_jointMatrices[j * kMatrixFloats]);
            if (!withNormals) continue;
            const float* d = r + kSeedNormalRotationOffset;
            writeRigidMatrix(glm::quat(d[3], d[0], d[1], d[2]), glm::vec3(0.0f),
                             &m_normalMatrices[j * kMatrixFloats]);
        }
    }

    simd::AlignedVector<float> m_jointMatrices;   // per frame, sized at prepare()
    simd::AlignedVector<float> m_normalMatrices;  // per frame, sized at prepare()
    simd::AlignedVector<float> m_paddedNormals;   // bind normals, 3 per vertex + kNormalPadding
    bool m_influencePaths = true;
    bool m_grouped = false;  // influence paths asked for and paying on this character
    simd::GroupedSeedForm m_groups;
    simd::VertexParallel m_parallel;
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuRigidBackend() {
    return std::make_unique<CpuRigidBackend>();
}
std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend(bool influencePaths) {
    return std::make_unique<CpuLbsSeedSimdBackend>(influencePaths);
}
std::unique_ptr<SkinningBackend> makeCpuLbsSeedScalarBackend() {
    return std::make_unique<CpuLbsSeedScalarBackend>();
}

}  // namespace core
