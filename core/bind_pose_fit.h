#pragma once
// Recovers the bind pose of a seed-format mesh from its own data.
//
// Each non-padding influence (joint j, local x) of a vertex with bind position b says
// b = p_j + q_j * x for joint j's bind position p_j and orientation q_j. Collecting every
// (x, b) pair of a joint gives an absolute-orientation problem, solved in closed form.

#include <string>
#include <vector>

#include "core/pose.h"
#include "core/report.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"

namespace core {

struct BindPoseFit {
    Pose pose;                          // skeleton.jointCount() joints
    std::vector<float> jointResiduals;  // per joint: max |p + q x - b| over its pairs (m)
    int unusedJoints = 0;               // joints with no influence: no data to fit
    int underdeterminedJoints = 0;      // joints whose pairs are (nearly) collinear
};

// Fits every joint's bind transform. A joint with no influence gets its parent's fitted
// position (the origin for a root) and the identity orientation; a joint whose points lie
// on a line gets one of the (equally good) rotations. Warnings in `report` give counts.
// mesh.jointCountUsed() must not exceed skeleton.jointCount() (asserted).
BindPoseFit fitBindPose(const SkinnedMesh& mesh, const Skeleton& skeleton, Report& report,
                        const std::string& file = {});

}  // namespace core
