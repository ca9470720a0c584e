#pragma once
// A skinned cylinder for the analysis tests (volume change, twist, collapse, clip scan):
// rings of vertices along +x, two joints blending linearly in the middle, and clips that
// twist one joint about the cylinder's axis. Everything about it can be worked out by hand.
//
// Ring r (of kRings) sits at x = (r + 0.5) * kRingSpacing, so x runs 0.025 .. 1.975 and no
// ring lands on a weight threshold exactly. The blended joint's weight ramps linearly from
// 0 at x = 0.5 to 1 at x = 1.5.
//   Chain (default): j0 at the origin, j1 at (1, 0, 0) (child of j0); weights j0 / j1.
//   Siblings: j0 at the origin, j1 at (0.5, 0, 0) and j2 at (1, 0, 0), both children of j0;
//             weights j1 / j2 (the shipped arm's upperarm_twist / forearm under upperarm).
// Bind orientations are the identity; every influence holds the vertex in its joint's bind
// frame (p - joint), which is what the palette and dual quaternion forms need.

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/animation.h"
#include "core/character.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"

namespace cylinder {

inline constexpr int kRings = 40;
inline constexpr int kSegments = 24;
inline constexpr float kRadius = 0.1f;
inline constexpr float kRingSpacing = 0.05f;

struct Spec {
    bool siblings = false;
    int segments = kSegments;
    float rampBegin = 0.5f;       // x where the second joint's weight leaves 0
    float rampEnd = 1.5f;         // x where it reaches 1
    bool isolatedVertex = false;  // one more vertex, in no face
};

inline float ringX(int ring) {
    return (float(ring) + 0.5f) * kRingSpacing;
}

// The two joints that share the blend: (j0, j1) for the chain, (j1, j2) for siblings.
inline int firstJoint(const Spec& spec) {
    return spec.siblings ? 1 : 0;
}
inline int secondJoint(const Spec& spec) {
    return spec.siblings ? 2 : 1;
}
inline int jointCount(const Spec& spec) {
    return spec.siblings ? 3 : 2;
}

inline core::Pose bindPose(const Spec& spec) {
    core::Pose bind(jointCount(spec));
    if (spec.siblings) bind.positions[1] = glm::vec3(0.5f, 0, 0);
    bind.positions[size_t(secondJoint(spec))] = glm::vec3(1, 0, 0);
    return bind;
}

inline core::Skeleton skeleton(const Spec& spec) {
    core::RawSkeleton raw;
    for (int j = 0; j < jointCount(spec); ++j) raw.names.push_back("j" + std::to_string(j));
    raw.parents = spec.siblings ? std::vector<int>{-1, 0, 0} : std::vector<int>{-1, 0};
    core::Report report;
    return std::move(*core::buildSkeleton(raw, report));
}

inline core::RawMesh rawMesh(const Spec& spec, const core::Pose& bind) {
    core::RawMesh raw;
    raw.influencesPerVertex = 2;
    const auto a = std::uint32_t(firstJoint(spec)), b = std::uint32_t(secondJoint(spec));
    const auto addVertex = [&](const glm::vec3& p, float w) {
        raw.positions.push_back(p);
        raw.uvs.push_back({0, 0});
        raw.influences.push_back({a, 1.0f - w, p - bind.positions[a]});
        raw.influences.push_back({b, w, p - bind.positions[b]});
    };
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < spec.segments; ++s) {
            const float x = ringX(r);
            const float angle = 2.0f * std::numbers::pi_v<float> * float(s) / float(spec.segments);
            const float w =
                std::clamp((x - spec.rampBegin) / (spec.rampEnd - spec.rampBegin), 0.0f, 1.0f);
            addVertex(glm::vec3(x, kRadius * std::cos(angle), kRadius * std::sin(angle)), w);
        }
    for (int r = 0; r + 1 < kRings; ++r)
        for (int s = 0; s < spec.segments; ++s) {
            const auto at = [&](int ring, int seg) {
                return std::uint32_t(ring * spec.segments + seg % spec.segments);
            };
            raw.faceSizes.push_back(4);
            raw.faceIndices.insert(raw.faceIndices.end(),
                                   {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
        }
    if (spec.isolatedVertex) addVertex(glm::vec3(1, 1, 1), 0.5f);
    return raw;
}

inline core::Character make(const Spec& spec = {}) {
    const core::Pose bind = bindPose(spec);
    core::Report report;
    std::optional<core::SkinnedMesh> mesh =
        core::buildMesh(rawMesh(spec, bind), jointCount(spec), report);
    if (!mesh) qFatal("cylinder mesh: %s", report.text().c_str());
    std::optional<core::Character> c =
        core::buildCharacter("cylinder", skeleton(spec), std::move(*mesh), bind, report);
    if (!c) qFatal("cylinder character: %s", report.text().c_str());
    return std::move(*c);
}

// The bind pose with joint `joint` turned by `degrees` about +x (the cylinder's axis) in
// place; for the chain's leaf and the siblings, nothing else moves.
inline core::Pose twisted(const Spec& spec, int joint, float degrees) {
    core::Pose pose = bindPose(spec);
    pose.orientations[size_t(joint)] = glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0));
    return pose;
}

// A seed clip (25 keys per second) whose key k twists `joint` by degrees[k].
inline core::Animation twistClip(const Spec& spec, int joint, const std::vector<float>& degrees) {
    core::RawAnimation raw;
    raw.name = "cylinder_twist";
    for (float d : degrees) raw.keys.push_back(twisted(spec, joint, d));
    const core::Skeleton s = skeleton(spec);
    core::Report report;
    std::optional<core::Animation> clip = core::buildAnimation(std::move(raw), s.parents(), report);
    if (!clip) qFatal("cylinder clip: %s", report.text().c_str());
    return std::move(*clip);
}

}  // namespace cylinder
