#include "import/internal/axis_conversion.h"

#include <cmath>

namespace import::internal {
namespace {

// World positions and orientations turn; Pose::scales live in the joints' frames and stay.
void rotatePose(core::Pose& pose, const glm::dquat& r) {
    for (glm::vec3& p : pose.positions) p = glm::vec3(r * glm::dvec3(p));
    for (glm::quat& q : pose.orientations) q = glm::quat(glm::normalize(r * glm::dquat(q)));
}

// A root node's local transform is its world transform: world' = R * world turns its rest
// and its translation and rotation keys. Both maps are linear in the value, so cubic-spline
// tangents turn the same way; scale is in the node's own frame and stays.
void rotateRoot(core::ClipNode& node, const glm::dquat& r) {
    node.rest.translation = r * node.rest.translation;
    node.rest.rotation = r * node.rest.rotation;
    for (glm::dvec3& v : node.translation.values) v = r * v;
    for (glm::dquat& q : node.rotation.values) q = r * q;
}

}  // namespace

std::optional<glm::dquat> yUpRotation(const ImportReport& report, std::string& why) {
    // Collada states Z up too, but Assimp has rotated its root node already.
    if (!report.upAxis || *report.upAxis != 2 || report.format.find("Collada") != std::string::npos)
        return std::nullopt;
    const bool negative = report.upAxisSign.value_or(1) < 0;
    why = std::string("the file says Z") + (negative ? "-" : "+") + " up";
    return glm::angleAxis(negative ? M_PI / 2.0 : -M_PI / 2.0, glm::dvec3(1.0, 0.0, 0.0));
}

bool rotateScene(ImportedScene& scene, const glm::dquat& r, core::Report& report,
                 const std::string& file) {
    if (scene.character) {
        core::Character& c = *scene.character;
        core::RawMesh raw = c.mesh.toRaw();
        for (glm::vec3& p : raw.positions) p = glm::vec3(r * glm::dvec3(p));
        std::optional<core::SkinnedMesh> mesh =
            core::buildMesh(std::move(raw), c.skeleton.jointCount(), report, file);
        if (!mesh) return false;
        core::Pose bind = c.bindPose;
        rotatePose(bind, r);
        std::optional<core::Character> rotated = core::buildCharacter(
            c.name, std::move(c.skeleton), std::move(*mesh), std::move(bind), report, c.file);
        if (!rotated) return false;
        rotated->bindPoseSource = c.bindPoseSource;
        scene.character = std::move(rotated);
    }
    rotatePose(scene.animationRestPose, r);
    for (core::Animation& clip : scene.clips) {
        core::RawClip raw = clip.toRawClip();
        for (core::ClipNode& node : raw.nodes)
            if (node.parent < 0) rotateRoot(node, r);
        std::optional<core::Animation> built = core::buildClip(std::move(raw), report, file);
        if (!built) return false;
        clip = std::move(*built);
    }
    return true;
}

}  // namespace import::internal
