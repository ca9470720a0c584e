#pragma once
// The shipped clips, authored as local joint rotations over the clip fraction t in [0, 1)
// and turned into world poses by forward kinematics. Every clip except bind_pose loops:
// its curves are periodic in t, so key N (= key 0) follows the last key seamlessly.
//
//   bind_pose  1 key   the T-pose the mesh was bound in
//   walk       50 keys (2 s)   two gait cycles of 1 s, in place (treadmill)
//   run        54 keys (2.16 s) three strides of 0.72 s, in place, with flight phases
//   wave       75 keys (3 s)   raise the right arm, wave four times, lower it
//   jump       60 keys (2.4 s) crouch, jump 0.34 m (ballistic), land, recover
//   idle       100 keys (4 s)  breathing, weight shift, looking around, blink of the jaw
//   twist      100 keys (4 s)  arms in the T-pose, forearms twist 0 -> 180 -> 0 degrees
//                              about their own axis: the linear-blend candy wrapper

#include <string>
#include <vector>

#include "animation_rig.h"

namespace chargen {

struct ClipDef {
    std::string name;
    int frames;
};

const std::vector<ClipDef>& clipDefs();

// The world poses of clip `name` (one per key frame).
std::vector<WorldPose> makeClip(const std::string& name);

}  // namespace chargen
