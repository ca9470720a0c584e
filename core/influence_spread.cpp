// Synthetic influence counts (influence_spread.h): keep the strongest influences, pad with
// the nearest joints, rederive every local position from the bind pose.
#include "core/influence_spread.h"

#include <algorithm>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/assert.h"

namespace core {
namespace {

// Share of the weight the added joints get when a vertex has fewer than k influences:
// small enough that the mesh still deforms much like the original, large enough that no
// kernel can skip the added slots as (near) zero.
constexpr float kAddedShare = 0.2f;

// The k (joint, weight) pairs of one vertex, joints distinct, weights summing to 1.
std::vector<Influence> spreadVertex(std::span<const Influence> slots, const glm::vec3& bind,
                                    const Pose& bindPose, int k) {
    std::vector<Influence> kept;
    for (const Influence& in : slots)
        if (in.weight > 0.0f) kept.push_back(in);
    std::stable_sort(kept.begin(), kept.end(),
                     [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    if (kept.size() > static_cast<std::size_t>(k)) kept.resize(static_cast<std::size_t>(k));
    const std::size_t added = static_cast<std::size_t>(k) - kept.size();
    double sum = 0;
    for (const Influence& in : kept) sum += in.weight;
    const double keptShare = added == 0 ? 1.0 : 1.0 - kAddedShare;
    for (Influence& in : kept) in.weight = static_cast<float>(in.weight / sum * keptShare);
    if (added == 0) return kept;

    // The nearest unused joints by bind world position.
    std::vector<std::uint32_t> candidates;
    for (int j = 0; j < bindPose.jointCount(); ++j)
        if (std::none_of(kept.begin(), kept.end(),
                         [j](const Influence& in) { return in.joint == std::uint32_t(j); }))
            candidates.push_back(static_cast<std::uint32_t>(j));
    const auto distance = [&](std::uint32_t j) {
        return glm::distance(bindPose.positions[j], bind);
    };
    std::stable_sort(candidates.begin(), candidates.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return distance(a) < distance(b); });
    const float share = kAddedShare / static_cast<float>(added);
    for (std::size_t i = 0; i < added; ++i) kept.push_back({candidates[i], share, glm::vec3(0.0f)});
    return kept;
}

// x = conj(q_bind,j) (b - p_bind,j), in double.
glm::vec3 bindLocal(const Pose& bindPose, std::uint32_t joint, const glm::vec3& bind) {
    const glm::dquat q = glm::normalize(glm::dquat(bindPose.orientations[joint]));
    return glm::vec3(glm::conjugate(q) *
                     (glm::dvec3(bind) - glm::dvec3(bindPose.positions[joint])));
}

}  // namespace

Character withInfluenceCount(const Character& character, int k) {
    SKIN_ASSERT(k >= 1 && k <= kMaxSyntheticInfluences,
                "core::withInfluenceCount(): k must be in 1..8");
    SKIN_ASSERT(k <= character.skeleton.jointCount(),
                "core::withInfluenceCount(): fewer joints than k");
    const SkinnedMesh& mesh = character.mesh;
    RawMesh raw = mesh.toRaw();
    raw.influencesPerVertex = k;
    raw.influences.clear();
    raw.influences.reserve(static_cast<std::size_t>(mesh.vertexCount()) *
                           static_cast<std::size_t>(k));
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const glm::vec3 bind = mesh.positions()[static_cast<std::size_t>(v)];
        for (Influence in : spreadVertex(mesh.influences(v), bind, character.bindPose, k)) {
            in.local = bindLocal(character.bindPose, in.joint, bind);
            raw.influences.push_back(in);
        }
    }
    return withRebuiltMesh(character, std::move(raw),
                           "core::withInfluenceCount(): the spread mesh does not build");
}

}  // namespace core
