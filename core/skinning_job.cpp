#include "core/skinning_job.h"

#include "core/quaternion.h"

namespace core {
namespace {

template <class Job>
bool sizesAgree(const Job& job, size_t vertexCount) {
    if (job.influencesPerVertex < 1 || job.influencesPerVertex > kMaxInfluences) return false;
    if (job.influences.size() != vertexCount * static_cast<size_t>(job.influencesPerVertex))
        return false;
    if (job.jointPositions.size() != job.jointOrientations.size()) return false;
    if (job.outNormals.empty()) return true;
    return job.outNormals.size() == vertexCount && job.bindNormals.size() == vertexCount &&
           job.normalRotations.size() == job.jointOrientations.size();
}

glm::vec3 normalizeOr(const glm::vec3& n, const glm::vec3& fallback) {
    const float len2 = glm::dot(n, n);
    return len2 > 1e-30f ? n / std::sqrt(len2) : fallback;
}

}  // namespace

bool SeedLbsJob::validate() const { return sizesAgree(*this, outPositions.size()); }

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
            y += in.weight * (jointPositions[in.joint] +
                              applyRotation(jointOrientations[in.joint], in.local));
            if (withNormals) n += in.weight * applyRotation(normalRotations[in.joint], bindNormals[v]);
        }
        outPositions[v] = y;
        if (withNormals) outNormals[v] = normalizeOr(n, bindNormals[v]);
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
        outPositions[v] = jointPositions[in.joint] + applyRotation(jointOrientations[in.joint], in.local);
        if (!outNormals.empty())
            outNormals[v] = normalizeOr(applyRotation(normalRotations[in.joint], bindNormals[v]),
                                        bindNormals[v]);
    }
    return true;
}

bool computeNormalRotations(std::span<const glm::quat> pose, std::span<const glm::quat> bind,
                            std::span<glm::quat> out) {
    if (pose.size() != bind.size() || out.size() != pose.size()) return false;
    for (size_t j = 0; j < pose.size(); ++j) out[j] = pose[j] * glm::conjugate(bind[j]);
    return true;
}

}  // namespace core
