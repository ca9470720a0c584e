#pragma once
// The keys of one joint in a clip, for the timeline's one-row dope sheet: the key times of
// the channels (translation, rotation, scale) of the node that drives the joint, and for
// each whether it changes the joint's local transform from that channel's previous key
// (seed clips key every joint on every frame: the ones that hold show where a joint rests).

#include <vector>

#include "core/animation.h"

namespace core {

struct JointKey {
    double time = 0.0;     // seconds, as in the clip
    bool changes = false;  // a channel keyed here differs from its previous key (the first: true)
};

// Differences below these are "holds" (float noise in files, not motion).
inline constexpr double kKeyHoldDistance = 1e-6;   // translation and scale
inline constexpr double kKeyHoldRotation = 1e-10;  // 1 - |dot| of unit rotations (~0.0015°)

// Sorted by time, one entry per distinct time. Empty for a joint out of range or one whose
// node has no animated channel (it sits at its rest transform).
std::vector<JointKey> jointKeys(const Animation& animation, int joint);

}  // namespace core
