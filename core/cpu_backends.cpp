#include "core/cpu_backends.h"

#include <cstdint>
#include <vector>

#include "core/skinning_job.h"

namespace core {
namespace {

const BackendInfo kRigidInfo{"cpu-rigid", "CPU rigid (dominant joint)", SkinningMethod::Rigid,
                             SkinningDevice::Cpu,
                             "Each vertex follows only its largest-weight joint: shows why "
                             "blending is needed."};
const BackendInfo kSeedInfo{"cpu-lbs-seed", "CPU linear blend (seed formula)",
                            SkinningMethod::LinearBlend, SkinningDevice::Cpu,
                            "y = sum w_k (p_jk + q_jk x_k) per vertex, single-threaded "
                            "scalar code: the reference CPU path."};

// What both CPU backends keep from the character (copied: the backend outlives nothing).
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

class CpuLbsSeedBackend final : public SeedFormBackend {
public:
    const BackendInfo& info() const override { return kSeedInfo; }
    bool skin(const Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        if (!beginFrame(pose, positions, normals)) return false;
        return makeJob<SeedLbsJob>(pose, positions, normals).run();
    }
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuRigidBackend() {
    return std::make_unique<CpuRigidBackend>();
}

std::unique_ptr<SkinningBackend> makeCpuLbsSeedBackend() {
    return std::make_unique<CpuLbsSeedBackend>();
}

void registerCpuBackends(BackendRegistry& registry) {
    registry.add(kRigidInfo, makeCpuRigidBackend);
    registry.add(kSeedInfo, makeCpuLbsSeedBackend);
}

}  // namespace core
