#include "core/skinning/reference_skinning.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/assert.h"
#include "core/skinning/skinning_math.h"

namespace core {

void referenceSkinLbs(const SkinnedMesh& mesh, const Pose& pose, std::vector<glm::dvec3>& positions,
                      const Pose* bindPose, std::vector<glm::dvec3>* normals) {
    SKIN_ASSERT(pose.jointCount() >= mesh.jointCountUsed(),
                "core::referenceSkinLbs(): pose has fewer joints than the mesh uses");
    const bool withNormals = bindPose && normals;
    if (withNormals)
        SKIN_ASSERT(bindPose->jointCount() >= mesh.jointCountUsed(),
                    "core::referenceSkinLbs(): bind pose has fewer joints than the mesh uses");
    const size_t count = static_cast<size_t>(mesh.vertexCount());
    positions.assign(count, glm::dvec3(0.0));
    if (withNormals) normals->assign(count, glm::dvec3(0.0));
    for (size_t v = 0; v < count; ++v) {
        const glm::dvec3 bindNormal(mesh.normals()[v]);
        glm::dvec3 n(0.0);
        for (const Influence& in : mesh.influences(static_cast<int>(v))) {
            if (in.weight == 0.0f) continue;
            const glm::dquat q = glm::normalize(toDouble(pose.orientations[in.joint]));
            const double w = in.weight;
            positions[v] +=
                w * (glm::dvec3(pose.positions[in.joint]) + rotateDouble(q, glm::dvec3(in.local)));
            if (withNormals) {
                const glm::dquat b = glm::normalize(toDouble(bindPose->orientations[in.joint]));
                n += w * rotateDouble(q * glm::conjugate(b), bindNormal);
            }
        }
        if (withNormals) (*normals)[v] = normalizeOr(n, bindNormal);
    }
}

}  // namespace core
