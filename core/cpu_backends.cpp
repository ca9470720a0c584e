#include "core/cpu_backends.h"

#include <cstdint>
#include <vector>

#include "core/palette_backends.h"
#include "core/palette_skinning.h"
#include "core/simd/aligned_vector.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning_job.h"

namespace core {
namespace {

const BackendInfo kRigidInfo{"cpu-rigid", "CPU rigid (dominant joint)", SkinningMethod::Rigid,
                             SkinningDevice::Cpu,
                             "Each vertex follows only its largest-weight joint: shows why "
                             "blending is needed."};
const BackendInfo kSeedInfo{"cpu-lbs-seed", "CPU linear blend (seed formula, SIMD)",
                            SkinningMethod::LinearBlend, SkinningDevice::Cpu,
                            "y = sum w_k (p_jk + q_jk x_k) on the seed's own data, each joint "
                            "turned into a 3x4 matrix per frame and every influence transformed "
                            "by SIMD code picked for this CPU at run time; single-threaded."};
const BackendInfo kSeedScalarInfo{"cpu-lbs-seed-scalar", "CPU linear blend (seed formula, scalar)",
                                  SkinningMethod::LinearBlend, SkinningDevice::Cpu,
                                  "y = sum w_k (p_jk + q_jk x_k) per vertex with quaternion "
                                  "rotations, single-threaded scalar code: the seed formula as "
                                  "written."};

// What the seed-form backends (rigid, seed SIMD, seed scalar) keep from the character
// (copied: the backend keeps no reference to it).
class SeedFormBackend : public SkinningBackend {
public:
    bool prepare(const Character& character, Report& report) override {
        const SkinnedMesh& mesh = character.mesh;
        if (character.bindPose.jointCount() != character.skeleton.jointCount()) {
            report.error(character.name, 0, "bind pose joint count differs from the skeleton's");
            return false;
        }
        m_influencesPerVertex = mesh.influencesPerVertex();
        m_influences.assign(mesh.influences().begin(), mesh.influences().end());
        m_bindNormals.assign(mesh.normals().begin(), mesh.normals().end());
        m_bindOrientations = character.bindPose.orientations;
        m_normalRotations.assign(m_bindOrientations.size(), glm::quat(1, 0, 0, 0));
        m_dominant.resize(static_cast<size_t>(mesh.vertexCount()));
        for (int v = 0; v < mesh.vertexCount(); ++v)
            m_dominant[static_cast<size_t>(v)] = static_cast<std::uint8_t>(mesh.dominantSlot(v));
        m_ownPositions.assign(m_dominant.size(), glm::vec3(0));
        m_ownNormals.assign(m_dominant.size(), glm::vec3(0));
        m_prepared = true;
        return true;
    }

    bool deformInPlace(const Pose& pose, bool withNormals) override {
        return skin(pose, m_ownPositions,
                    withNormals ? std::span<glm::vec3>(m_ownNormals) : std::span<glm::vec3>());
    }

    // Seed form per vertex and slot: joint index + weight + local xyz read, plus (with
    // normals) the bind normal; position (and normal) written.
    std::size_t bytesPerVertex(bool withNormals) const override {
        const std::size_t in = static_cast<std::size_t>(m_influencesPerVertex) * sizeof(Influence);
        return in + sizeof(glm::vec3) + (withNormals ? 2 * sizeof(glm::vec3) : 0);
    }

protected:
    // Shared per-frame checks and the normal rotations; false when skin() must fail.
    bool beginFrame(const Pose& pose, std::span<glm::vec3> positions,
                    std::span<glm::vec3> normals) {
        if (!m_prepared || pose.jointCount() != static_cast<int>(m_bindOrientations.size()))
            return false;
        if (positions.size() != m_dominant.size()) return false;
        if (!normals.empty() && normals.size() != m_dominant.size()) return false;
        if (!normals.empty())
            computeNormalRotations(pose.orientations, m_bindOrientations, m_normalRotations);
        return true;
    }

    // A job of type Job (SeedLbsJob or RigidJob) over this backend's data for one frame.
    template <class Job>
    Job makeJob(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals) const {
        Job job;
        job.influencesPerVertex = m_influencesPerVertex;
        job.influences = m_influences;
        job.jointPositions = pose.positions;
        job.jointOrientations = pose.orientations;
        job.normalRotations = m_normalRotations;
        job.bindNormals = m_bindNormals;
        job.outPositions = positions;
        job.outNormals = normals;
        return job;
    }

    bool m_prepared = false;
    int m_influencesPerVertex = kSeedInfluences;
    std::vector<Influence> m_influences;
    std::vector<glm::vec3> m_bindNormals;
    std::vector<glm::quat> m_bindOrientations;
    std::vector<glm::quat> m_normalRotations;  // per frame, sized at prepare()
    std::vector<std::uint8_t> m_dominant;
    std::vector<glm::vec3> m_ownPositions;  // deformInPlace() output, sized at prepare()
    std::vector<glm::vec3> m_ownNormals;
};

class CpuRigidBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kRigidInfo; }
    bool skin(const Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        if (!beginFrame(pose, positions, normals)) return false;
        RigidJob job = makeJob<RigidJob>(pose, positions, normals);
        job.dominantSlots = m_dominant;
        return job.run();
    }
};

class CpuLbsSeedScalarBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kSeedScalarInfo; }
    bool skin(const Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        if (!beginFrame(pose, positions, normals)) return false;
        return makeJob<SeedLbsJob>(pose, positions, normals).run();
    }
};

// The seed formula through the SIMD kernel: per frame each joint's (p, q) becomes the
// matrix [R(q) | p] (and, for normals, R(q conj(q_bind))), so every influence is one
// matrix-vector transform of its local position; the data stay the seed's.
class CpuLbsSeedSimdBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kSeedInfo; }
    std::string simdTarget() const override { return simd::dispatchedTargetName(); }

    bool prepare(const Character& character, Report& report) override {
        if (!SeedFormBackend::prepare(character, report)) return false;
        const size_t joints = m_bindOrientations.size();
        m_jointMatrices.assign(joints * kMatrixFloats, 0.0f);
        m_normalMatrices.assign(joints * kMatrixFloats, 0.0f);
        m_paddedNormals.assign(3 * m_bindNormals.size() + kNormalPadding, 0.0f);
        for (size_t v = 0; v < m_bindNormals.size(); ++v)
            for (int i = 0; i < 3; ++i) m_paddedNormals[3 * v + static_cast<size_t>(i)] = m_bindNormals[v][i];
        return true;
    }

    bool skin(const Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        if (!beginFrame(pose, positions, normals)) return false;
        const size_t joints = m_bindOrientations.size();
        for (size_t j = 0; j < joints; ++j) {
            writeRigidMatrix(pose.orientations[j], pose.positions[j], &m_jointMatrices[j * kMatrixFloats]);
            if (!normals.empty())
                writeRigidMatrix(m_normalRotations[j], glm::vec3(0.0f), &m_normalMatrices[j * kMatrixFloats]);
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
        }
        simd::skinSeedRange(args, 0, positions.size());
        return true;
    }

private:
    simd::AlignedVector<float> m_jointMatrices;   // per frame, sized at prepare()
    simd::AlignedVector<float> m_normalMatrices;  // per frame, sized at prepare()
    simd::AlignedVector<float> m_paddedNormals;   // bind normals, 3 per vertex + kNormalPadding
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuRigidBackend() {
    return std::make_unique<CpuRigidBackend>();
}

std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend() {
    return std::make_unique<CpuLbsSeedSimdBackend>();
}

std::unique_ptr<SkinningBackend> makeCpuLbsSeedScalarBackend() {
    return std::make_unique<CpuLbsSeedScalarBackend>();
}

void registerCpuBackends(BackendRegistry& registry) {
    registry.add(kRigidInfo, makeCpuRigidBackend);
    registry.add(kSeedInfo, makeCpuLbsSeedBackend);
    registry.add(kSeedScalarInfo, makeCpuLbsSeedScalarBackend);
    registry.add(kPaletteBackendInfo, makeCpuLbsPaletteBackend);
    registry.add(kGlmScalarBackendInfo, makeCpuLbsGlmScalarBackend);
}

}  // namespace core
