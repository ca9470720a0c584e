// applyAnimation(): a source's clips rebuilt on a character's joints through a name mapping,
// keeping the source's channels (nothing resampled).
#include "import/apply_animation.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>

namespace import {
namespace {

std::string firstNames(const std::vector<std::string>& names) {
    std::string s;
    for (size_t i = 0; i < names.size() && i < 8; ++i) s += (i ? ", " : "") + names[i];
    return names.size() > 8 ? s + ", ..." : s;
}

glm::dquat toDouble(const glm::quat& q) {
    return glm::dquat(q.w, q.x, q.y, q.z);
}

// Joint j's bind transform relative to its parent p (-1: the bind pose itself), as the
// rest of a clip node: forward kinematics (core/internal/clip_evaluation.cpp) maps the
// local translation through the parent's world linear part R_p S_p, so it is
// S_p^-1 R_p^-1 (x_j - x_p); the rotation is R_p^-1 R_j; the scale, what is left of S_j
// after the parent's, R^T S_p R L = S_j, kept as L's diagonal (exact for the axis scales
// bind poses have; a sheared bind keeps its nearest axis scale).
core::LocalTransform bindOffset(const core::Pose& bind, int j, int p) {
    const glm::dvec3 x(bind.positions[size_t(j)]);
    const glm::dquat q = glm::normalize(toDouble(bind.orientations[size_t(j)]));
    const glm::dmat3 sj(bind.scale(j));
    if (p < 0) return {x, q, glm::dvec3(sj[0][0], sj[1][1], sj[2][2])};
    const glm::dquat qp = glm::normalize(toDouble(bind.orientations[size_t(p)]));
    const glm::dmat3 sp(bind.scale(p));
    const glm::dquat r = glm::normalize(glm::conjugate(qp) * q);
    const glm::dvec3 offset = glm::conjugate(qp) * (x - glm::dvec3(bind.positions[size_t(p)]));
    if (!bind.hasScale()) return {offset, r, glm::dvec3(1.0)};  // rigid: exactly unit scale
    const glm::dmat3 rm = glm::mat3_cast(r);
    const glm::dmat3 local = glm::inverse(glm::transpose(rm) * sp * rm) * sj;
    return {glm::inverse(sp) * offset, r, glm::dvec3(local[0][0], local[1][1], local[2][2])};
}

// The source clip with the character's joints: matched joints point at their source
// joint's node, each unmatched one gets a node after the source's (parents first, so its
// parent's node already exists).
core::RawClip retarget(const core::Animation& clip, const core::Character& character,
                       const core::JointMapping& mapping) {
    core::RawClip raw = clip.toRawClip();
    const std::vector<int> sourceNodes = std::move(raw.jointNodes);
    const core::Skeleton& skeleton = character.skeleton;
    raw.jointNodes.assign(size_t(skeleton.jointCount()), -1);
    for (int j : skeleton.topologicalOrder()) {
        if (const int s = mapping.sourceOf[size_t(j)]; s >= 0) {
            raw.jointNodes[size_t(j)] = sourceNodes[size_t(s)];
            continue;
        }
        const int p = skeleton.parent(j);
        core::ClipNode node;
        node.name = skeleton.name(j);
        node.parent = p < 0 ? -1 : raw.jointNodes[size_t(p)];
        node.rest = bindOffset(character.bindPose, j, p);
        raw.jointNodes[size_t(j)] = int(raw.nodes.size());
        raw.nodes.push_back(std::move(node));
    }
    return raw;
}

void warnAboutMapping(const core::JointMapping& m, core::Report& report, const std::string& file) {
    std::vector<std::string> unmatched, suggested;
    for (const core::JointPair& p : m.pairs) {
        if (p.sourceJoint < 0) unmatched.push_back(p.characterName);
        if (p.match == core::JointMatch::Suggested)
            suggested.push_back(p.sourceName + " -> " + p.characterName);
    }
    if (!suggested.empty())
        report.warning(
            file, 0,
            std::to_string(suggested.size()) +
                " joints matched by name ignoring case and prefixes: " + firstNames(suggested));
    if (!unmatched.empty())
        report.warning(file, 0,
                       std::to_string(unmatched.size()) +
                           " character joints have no animated joint of that name (they keep their "
                           "bind offset): " +
                           firstNames(unmatched));
    if (!m.unmatchedSource.empty())
        report.warning(
            file, 0,
            std::to_string(m.unmatchedSource.size()) +
                " animated joints are not in the character: " + firstNames(m.unmatchedSource));
}

}  // namespace

core::JointMapping mapAnimationJoints(const ImportedScene& source,
                                      const core::Character& character) {
    return core::mapJoints(character, source.skeleton());
}

std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               const core::JointMapping& mapping,
                                               core::Report& report,
                                               const std::string& sourceFile) {
    if (mapping.sourceOf.size() != size_t(character.skeleton.jointCount())) {
        report.error(sourceFile, 0, "the joint mapping was made for another character");
        return std::nullopt;
    }
    for (int s : mapping.sourceOf)
        if (s >= sourceSkeleton.jointCount()) {
            report.error(sourceFile, 0, "the joint mapping was made for another source skeleton");
            return std::nullopt;
        }
    if (mapping.matchedCount == 0) {
        report.error(sourceFile, 0, "no joint name of the animation matches the character's");
        return std::nullopt;
    }
    warnAboutMapping(mapping, report, sourceFile);
    AppliedAnimation out;
    out.mapping = mapping;
    for (const core::Animation& clip : sourceClips) {
        if (clip.jointCount() != sourceSkeleton.jointCount()) {
            report.error(sourceFile, 0,
                         "clip '" + clip.name() + "' has " + std::to_string(clip.jointCount()) +
                             " joints, its skeleton " +
                             std::to_string(sourceSkeleton.jointCount()));
            return std::nullopt;
        }
        std::optional<core::Animation> built =
            core::buildClip(retarget(clip, character, mapping), report, sourceFile);
        if (!built) return std::nullopt;
        out.clips.push_back(std::move(*built));
    }
    return out;
}

std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile) {
    return applyAnimation(sourceSkeleton, sourceClips, character,
                          core::mapJoints(character, sourceSkeleton), report, sourceFile);
}

std::optional<AppliedAnimation> applyAnimation(const ImportedScene& source,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile) {
    return applyAnimation(source.skeleton(), source.clips, character, report, sourceFile);
}

}  // namespace import
