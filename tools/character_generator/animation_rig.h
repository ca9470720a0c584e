#pragma once
// Forward kinematics and the helpers the clips are written with.
//
// A LocalPose holds, per joint, a rotation relative to the bind pose expressed on its
// parent's axes (the bind frames are aligned with the world, see skeleton_def.h), plus a
// root translation. Forward kinematics turns it into world positions and orientations,
// which is what the .animation format stores.

#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "core/animation.h"
#include "skeleton_def.h"

namespace chargen {

struct LocalPose {
    glm::dvec3 rootOffset{0.0};        // added to the root's bind position
    std::vector<glm::dquat> rotation;  // one per joint, identity = bind

    LocalPose();
    glm::dquat& operator[](const char* joint);
    // Post-multiplies: the new rotation is applied before the existing one.
    void apply(const char* joint, const glm::dquat& q);
};

struct WorldPose {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dquat> orientations;
};

WorldPose forwardKinematics(const LocalPose& pose);

// Rotation of `degrees` about `axis` (normalised here).
glm::dquat rot(const glm::dvec3& axis, double degrees);
inline const glm::dvec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// Moves the root vertically so the lower foot rests on the ground as in the bind pose
// (ankle or toe joint at its bind height, whichever is lower against it).
void plantFeet(LocalPose& pose);

// The world poses as a clip: orientations kept in one hemisphere per joint track (a key is
// negated when its dot product with the previous key's is negative), converted to float.
core::RawAnimation toRawAnimation(const std::string& name, const std::vector<WorldPose>& keys);

// Smooth periodic or one-shot curves for authoring.
struct Key {
    double t;  // clip fraction 0..1
    double v;
};
// Piecewise smoothstep through keys (zero slope at every key); keys sorted, first t = 0
// and last t = 1 (for a loop give equal values there).
double curve(double t, const std::vector<Key>& keys);

}  // namespace chargen
