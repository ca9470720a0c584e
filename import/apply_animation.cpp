// applyAnimation(): name matching of joints between an animation source and a character.
#include "import/apply_animation.h"

#include "core/quaternion.h"

namespace import {
namespace {

std::string firstNames(const std::vector<std::string>& names) {
    std::string s;
    for (size_t i = 0; i < names.size() && i < 8; ++i) s += (i ? ", " : "") + names[i];
    return names.size() > 8 ? s + ", ..." : s;
}

}  // namespace

std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile) {
    const core::Skeleton& target = character.skeleton;
    AppliedAnimation out;
    std::vector<int> sourceOf(static_cast<size_t>(target.jointCount()), -1);
    std::vector<bool> used(static_cast<size_t>(sourceSkeleton.jointCount()), false);
    for (int j = 0; j < target.jointCount(); ++j) {
        const int s = sourceSkeleton.findJoint(target.name(j));
        sourceOf[size_t(j)] = s;
        if (s >= 0) {
            used[size_t(s)] = true;
            out.matchedJoints.push_back(target.name(j));
        } else {
            out.unmatchedCharacterJoints.push_back(target.name(j));
        }
    }
    for (int s = 0; s < sourceSkeleton.jointCount(); ++s)
        if (!used[size_t(s)]) out.unmatchedSourceJoints.push_back(sourceSkeleton.name(s));
    if (out.matchedJoints.empty()) {
        report.error(sourceFile, 0, "no joint name of the animation matches the character's");
        return std::nullopt;
    }
    if (!out.unmatchedCharacterJoints.empty())
        report.warning(sourceFile, 0,
                       std::to_string(out.unmatchedCharacterJoints.size()) +
                           " character joints have no animated joint of that name (they keep their "
                           "bind offset): " +
                           firstNames(out.unmatchedCharacterJoints));
    if (!out.unmatchedSourceJoints.empty())
        report.warning(sourceFile, 0,
                       std::to_string(out.unmatchedSourceJoints.size()) +
                           " animated joints are not in the character: " +
                           firstNames(out.unmatchedSourceJoints));
    const core::Pose& bind = character.bindPose;
    for (const core::Animation& clip : sourceClips) {
        if (clip.jointCount() != sourceSkeleton.jointCount()) {
            report.error(sourceFile, 0,
                         "clip '" + clip.name() + "' has " + std::to_string(clip.jointCount()) +
                             " joints, its skeleton " +
                             std::to_string(sourceSkeleton.jointCount()));
            return std::nullopt;
        }
        core::RawAnimation raw;
        raw.name = clip.name();
        raw.keyRate = clip.keyRate();
        for (int f = 0; f < clip.frameCount(); ++f) {
            const core::Pose& src = clip.key(f);
            core::Pose pose(target.jointCount());
            for (int j : target.topologicalOrder()) {  // parents are posed before children
                const size_t uj = size_t(j);
                if (const int s = sourceOf[uj]; s >= 0) {
                    pose.positions[uj] = src.positions[size_t(s)];
                    pose.orientations[uj] = src.orientations[size_t(s)];
                } else if (const int p = target.parent(j); p >= 0) {
                    // Keep the bind transform relative to the parent: parent' * inv(parent) *
                    // joint.
                    const glm::quat rel =
                        pose.orientations[size_t(p)] * glm::conjugate(bind.orientations[size_t(p)]);
                    pose.orientations[uj] = core::normalizeSafe(rel * bind.orientations[uj]);
                    pose.positions[uj] =
                        pose.positions[size_t(p)] +
                        core::applyRotation(rel, bind.positions[uj] - bind.positions[size_t(p)]);
                } else {
                    pose.positions[uj] = bind.positions[uj];
                    pose.orientations[uj] = bind.orientations[uj];
                }
            }
            raw.keys.push_back(std::move(pose));
        }
        std::optional<core::Animation> built =
            core::buildAnimation(std::move(raw), report, sourceFile);
        if (!built) return std::nullopt;
        out.clips.push_back(std::move(*built));
    }
    return out;
}

std::optional<AppliedAnimation> applyAnimation(const ImportedScene& source,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile) {
    return applyAnimation(source.skeleton(), source.clips, character, report, sourceFile);
}

}  // namespace import
