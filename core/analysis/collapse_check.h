#pragma once
// Collapse (candy-wrapper) detection over a clip, for one skinning method's output.
//
// Two findings per joint, each kept at the time it is worst:
//  - Twist: the joint twists more than kCollapseTwistDegrees about its bone axis relative
//    to the bind pose (twist.h). Reported only for linear blend methods (family
//    LinearBlend), whose blend of rotations shrinks the zone towards the axis as the twist
//    approaches 180 degrees; dual quaternion blending turns it instead, so a twist alone is
//    no collapse there, and rigid skinning has no blend.
//  - Volume: a band (BlendZone::band) the joint belongs to (volume_change.h) loses more than
//    kCollapseVolumeLoss of its bind volume in the method's deformed positions. The zone is
//    attributed to the one of its two joints whose local rotation moved further from the
//    bind pose (the angle of conj(bindLocal) * poseLocal, twist.h; on a tie the zone's
//    jointB), the one that twists or bends while the other only follows its parent, so the
//    forearm is named for a collapsing elbow, not the upper-arm twist joint beside it.
// "Worst" is the largest |twist| and the largest loss; the earliest sample on a tie.
//
// CollapseTracker is fed one pose and its deformed positions at a time (a clip scan, or
// `check --anim`), and keeps per joint the worst finding of each kind.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/analysis/twist.h"
#include "core/analysis/volume_change.h"
#include "core/character.h"
#include "core/pose.h"
#include "core/skinning/method_module.h"

namespace core {

inline constexpr double kCollapseTwistDegrees = 90.0;
inline constexpr double kCollapseVolumeLoss = 0.30;

enum class CollapseKind { Twist, Volume };

struct CollapseFinding {
    int joint = -1;
    CollapseKind kind = CollapseKind::Twist;
    double time = 0.0;        // seconds: where it is worst
    double twistDegrees = 0;  // the joint's twist at that time
    double volumeLoss = 0;    // Volume: the zone's loss (0..1) at that time; Twist: 0
    int otherJoint = -1;      // Volume: the zone's other joint
};

class CollapseTracker {
public:
    // `method` decides whether twists are findings (family LinearBlend). Builds a
    // VolumeMeter and the bone axes of `character` (kept by value; the character need not
    // outlive the tracker). Copies share their state.
    CollapseTracker(const Character& character, const MethodModule& method);

    // Adds one sample: the pose at `time` and the method's deformed positions for it
    // (vertexCount entries). Allocates nothing after the first call.
    void add(double time, const Pose& pose, std::span<const glm::vec3> deformed);

    // The findings so far: per joint at most one of each kind, ordered by joint, twist
    // before volume.
    std::vector<CollapseFinding> findings() const;

    // The twist (degrees) and the largest zone loss attributed to each joint in the last
    // add() (jointCount entries each; 0 before the first add(); the loss is at least 0: 0 for
    // a joint no zone is attributed to, or whose zones only grew): what the Joint Inspector
    // shows for the current time.
    std::span<const double> lastTwist() const;
    std::span<const double> lastVolumeLoss() const;

private:
    struct State;
    std::shared_ptr<State> m_state;
};

// One line per finding, e.g.
//   "forearm_l: twist 180.0 deg at 2.000 s exceeds 90 deg (linear blend collapses)"
//   "forearm_l: blend zone with upperarm_twist_l loses 62.1 % volume at 1.600 s (> 30 %)"
//   "forearm_l: blend zone with upperarm_twist_l collapses through itself at 2.000 s
//    (volume -4.1 % of its bind volume)"   (a loss above 100 %)
std::string formatFinding(const Character& character, const CollapseFinding& finding);

}  // namespace core
