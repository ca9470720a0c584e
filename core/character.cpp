#include "core/character.h"

#include <system_error>

#include "core/animation.h"
#include "core/assert.h"
#include "core/bind_pose_fit.h"
#include "core/internal/utf8.h"
#include "core/io/basemesh_io.h"
#include "core/io/skeleton_io.h"
#include "core/skinning/reference_skinning.h"

namespace core {

std::optional<Character> buildCharacter(std::string name, Skeleton skeleton, SkinnedMesh mesh,
                                        std::optional<Pose> bindPose, Report& report,
                                        std::string file) {
    const std::string cleanName = internal::replaceInvalidUtf8(name);
    internal::sanitizeName(name, "character '" + cleanName + "'", report,
                           file.empty() ? cleanName : file);
    const std::string label = file.empty() ? name : file;
    if (mesh.jointCountUsed() > skeleton.jointCount()) {
        report.error(label, 0,
                     "the mesh uses joint " + std::to_string(mesh.jointCountUsed() - 1) +
                         " but the skeleton has " + std::to_string(skeleton.jointCount()) +
                         " joints (0.." + std::to_string(skeleton.jointCount() - 1) + ")");
        return std::nullopt;
    }
    if (bindPose && bindPose->jointCount() != skeleton.jointCount()) {
        report.error(label, 0,
                     "bind pose has " + std::to_string(bindPose->jointCount()) +
                         " joints, the skeleton " + std::to_string(skeleton.jointCount()));
        return std::nullopt;
    }
    Character c;
    c.name = std::move(name);
    c.file = std::move(file);
    if (bindPose) {
        c.bindPose = std::move(*bindPose);
        c.bindPoseSource = BindPoseSource::SkeletonFile;
    } else {
        c.bindPose = fitBindPose(mesh, skeleton, report, c.messageLabel()).pose;
        c.bindPoseSource = BindPoseSource::FittedFromMesh;
    }
    c.skeleton = std::move(skeleton);
    c.mesh = std::move(mesh);
    return c;
}

std::filesystem::path skeletonPathFor(const std::filesystem::path& meshPath) {
    std::filesystem::path p = meshPath;
    return p.replace_extension(".skeleton");
}

std::optional<Character> loadCharacter(const std::filesystem::path& meshPath, Report& report) {
    const std::filesystem::path skeletonPath = skeletonPathFor(meshPath);
    std::error_code ec;
    std::optional<io::SkeletonFile> skeletonFile;
    if (std::filesystem::exists(skeletonPath, ec)) {
        skeletonFile = io::readSkeletonFile(skeletonPath, report);
        if (!skeletonFile) return std::nullopt;
    }
    const int jointCount = skeletonFile ? skeletonFile->skeleton.jointCount() : 0;
    std::optional<SkinnedMesh> mesh = io::readBasemeshFile(meshPath, jointCount, report);
    if (!mesh) return std::nullopt;
    const std::string name = meshPath.stem().string();
    const std::string file = meshPath.filename().string();
    if (!skeletonFile) {
        Skeleton flat = flatSkeleton(std::max(1, mesh->jointCountUsed()));
        return buildCharacter(name, std::move(flat), std::move(*mesh), std::nullopt, report, file);
    }
    return buildCharacter(name, std::move(skeletonFile->skeleton), std::move(*mesh),
                          std::move(skeletonFile->bindPose), report, file);
}

float bindResidual(const Character& character) {
    std::vector<glm::dvec3> skinned;
    referenceSkinLbs(character.mesh, character.bindPose, skinned);
    double worst = 0.0;
    for (size_t v = 0; v < skinned.size(); ++v)
        worst =
            std::max(worst, glm::length(skinned[v] - glm::dvec3(character.mesh.positions()[v])));
    return static_cast<float>(worst);
}

bool checkAnimationFits(const Character& character, const Animation& animation,
                        const std::string& file, Report& report) {
    if (animation.jointCount() == character.skeleton.jointCount()) return true;
    std::string message = "animation '" + animation.name() + "' has " +
                          std::to_string(animation.jointCount()) +
                          " joints per frame, the character '" + character.name + "' has " +
                          std::to_string(character.skeleton.jointCount());
    if (character.skeleton.isFlat())
        message +=
            " (no .skeleton beside the mesh: its joint count comes from the largest joint index)";
    report.error(file, 0, message);
    return false;
}

Character withRebuiltMesh(const Character& character, RawMesh mesh, const char* what) {
    Report report;
    std::optional<Skeleton> skeleton;
    if (character.skeleton.isFlat())
        skeleton = flatSkeleton(character.skeleton.jointCount());
    else
        skeleton = buildSkeleton(character.skeleton.toRaw(), report);
    SKIN_ASSERT(skeleton, what);
    const int joints = skeleton->jointCount();
    std::optional<SkinnedMesh> built =
        buildMesh(std::move(mesh), joints, report, character.messageLabel());
    SKIN_ASSERT(built, what);
    std::optional<Character> result =
        buildCharacter(character.name, std::move(*skeleton), std::move(*built), character.bindPose,
                       report, character.file);
    SKIN_ASSERT(result, what);
    result->bindPoseSource = character.bindPoseSource;
    return std::move(*result);
}

}  // namespace core
