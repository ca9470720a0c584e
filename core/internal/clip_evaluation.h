#pragma once
// Channel evaluation and forward kinematics of an Animation. Internal to core (sampling.cpp).

#include <vector>

#include <glm/mat3x3.hpp>

#include "core/animation.h"
#include "core/pose.h"

namespace core::internal {

// Where a channel is evaluated: either a time (each channel searches its own keys) or, for
// seed clips whose channels all share the clip's key grid, two key indices and a ratio.
struct EvaluationPoint {
    double time = 0.0;    // seconds, placed in the clip (wrapped or clamped)
    bool onGrid = false;  // use current / next / ratio instead of `time`
    int current = 0;
    int next = 0;
    double ratio = 0.0;    // 0 means exactly key `current`
    bool stepped = false;  // Interpolation::Nearest: every channel holds its key
};

// Per-thread buffers of the walk, reused between calls.
struct Scratch {
    std::vector<LocalTransform> local;
    std::vector<glm::dvec3> position;
    std::vector<glm::dquat> orientation;
    std::vector<glm::dmat3> scale;
};

// Every node's local transform at `at`.
void evaluateLocal(const Animation& clip, const EvaluationPoint& at,
                   std::vector<LocalTransform>& local);

// One node's local transform at `at` (0 <= node < clip.nodes().size()): what evaluateLocal()
// gives for that node, without evaluating the others (the analysis views).
LocalTransform evaluateNodeLocal(const Animation& clip, const EvaluationPoint& at, int node);

// World transforms of the nodes from their local transforms, and the joints' world pose
// into `out` (scales only when the clip has scale).
void forwardKinematics(const Animation& clip, Scratch& scratch, Pose& out);

}  // namespace core::internal
