#pragma once
// The shipped character's 62-joint skeleton: names, hierarchy and bind (T-)pose.
//
// Y up, metres, the character faces +Z and its left side is +X. Every bind orientation is
// the identity (joint frames aligned with the world axes, as in BVH motion-capture rigs),
// so a joint's local rotation is expressed on the world axes of the T-pose.

#include <glm/vec3.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace chargen {

inline constexpr int kJointCount = 62;

struct Rig {
    std::vector<std::string> names;         // kJointCount, in index order
    std::vector<int> parents;               // -1 for the root
    std::vector<glm::dvec3> bindPositions;  // world position in the T-pose
    // Joints whose vertices move with them (root and the end joint carry no weight).
    std::vector<bool> deforms;

    int jointCount() const { return static_cast<int>(names.size()); }
    // Index of `name`; aborts when it does not exist (a programmer error in the tables).
    int find(std::string_view name) const;
};

// The rig, built from the left-side tables mirrored to the right (x -> -x, _l -> _r).
const Rig& rig();

}  // namespace chargen
