#include "core/skinning/skinning_job.h"

#include "core/quaternion.h"
#include "core/skinning/seed_form.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

template <class Job>
bool sizesAgree(const Job& job, size_t vertexCount) {
    if (job.influencesPerVertex < 1 || job.influencesPerVertex > kMaxInfluences) return false;
    if (job.influences.size() != vertexCount * static_cast<size_t>(job.influencesPerVertex))
        return false;
    if (job.joints.size() % kSeedJointFloats != 0) return false;
    if (job.outNormals.empty()) return true;
    return job.outNormals.size() == vertexCount && job.bindNormals.size() == vertexCount;
}

// Views of one joint's seed record.
glm::vec3 jointPosition(std::span<const float> joints, std::uint32_t j) {
    const float* r =
        joints.data() + static_cast<size_t>(j) * kSeedJointFloats + kSeedPositionOffset;
    return {r[0], r[1], r[2]};
}

glm::quat jointQuat(std::span<const float> joints, std::uint32_t j, int offset) {
    const float* r = joints.data() + static_cast<size_t>(j) * kSeedJointFloats + offset;
    return glm::quat(r[3], r[0], r[1], r[2]);
}

}  // namespace

bool SeedLbsJob::validate() const {
    return sizesAgree(*this, outPositions.size());
}

bool SeedLbsJob::run() const {
    if (!validate()) return false;
    const size_t stride = static_cast<size_t>(influencesPerVertex);
    const bool withNormals = !outNormals.empty();
    for (size_t v = 0; v < outPositions.size(); ++v) {
        const Influence* slots = influences.data() + v * stride;
        glm::vec3 y(0.0f);
        glm::vec3 n(0.0f);
        for (size_t k = 0; k < stride; ++k) {
            const Influence& in = slots[k];
            if (in.weight == 0.0f) continue;  // padding slot
            y += in.weight *
                 (jointPosition(joints, in.joint) +
                  applyRotation(jointQuat(joints, in.joint, kSeedOrientationOffset), in.local));
            if (withNormals)
                n += in.weight *
                     applyRotation(jointQuat(joints, in.joint, kSeedNormalRotationOffset),
                                   bindNormals[v]);
        }
        outPositions[v] = y;
        if (withNormals) outNormals[v] = renormalise ? normalizeOr(n, bindNormals[v]) : n;
    }
    return true;
}

bool RigidJob::validate() const {
    return sizesAgree(*this, outPositions.size()) && dominantSlots.size() == outPositions.size();
}

bool RigidJob::run() const {
    if (!validate()) return false;
    const size_t stride = static_cast<size_t>(influencesPerVertex);
    for (size_t v = 0; v < outPositions.size(); ++v) {
        const Influence& in = influences[v * stride + dominantSlots[v]];
        outPositions[v] =
            jointPosition(joints, in.joint) +
            applyRotation(jointQuat(joints, in.joint, kSeedOrientationOffset), in.local);
        if (!outNormals.empty())
            outNormals[v] =
                normalizeOr(applyRotation(jointQuat(joints, in.joint, kSeedNormalRotationOffset),
                                          bindNormals[v]),
                            bindNormals[v]);
    }
    return true;
}

}  // namespace core
