#include "core/internal/validation.h"

#include <cmath>
#include <vector>

#include "core/skinned_mesh.h"

namespace core::internal {

bool checkVertexSlots(int vertex, std::span<std::int64_t> joints, std::span<float> weights,
                      int jointLimit, std::string& error, VertexFixes& fixes) {
    // Messages are only formatted on the error path: this runs once per vertex.
    auto where = [&] { return "vertex " + std::to_string(vertex); };
    auto slot = [&](size_t k) { return where() + ", influence " + std::to_string(k) + ": "; };
    double sum = 0.0;  // double: a sum of many small floats must not drift
    for (size_t k = 0; k < weights.size(); ++k) {
        if (weights[k] < 0.0f) {
            error = slot(k) + "negative weight " + std::to_string(weights[k]);
            return false;
        }
        const bool inRange = joints[k] >= 0 && joints[k] < jointLimit;
        if (weights[k] > 0.0f && !inRange) {
            error = slot(k) + "joint index " + std::to_string(joints[k]) + " outside 0.." +
                    std::to_string(jointLimit - 1);
            return false;
        }
        if (weights[k] == 0.0f && !inRange) {
            joints[k] = 0;  // padding may point anywhere; keep it harmless
            fixes.paddingReset = true;
        }
        for (size_t j = 0; j < k; ++j) {
            if (weights[k] > 0.0f && weights[j] > 0.0f && joints[j] == joints[k]) {
                error = slot(k) + "joint " + std::to_string(joints[k]) +
                        " is already used by influence " + std::to_string(j);
                return false;
            }
        }
        sum += weights[k];
    }
    if (sum == 0.0) {
        error = where() + ": all weights are zero";
        return false;
    }
    if (!std::isfinite(sum)) {  // finite floats whose sum overflows float range
        error = where() + ": the weights' sum is not finite";
        return false;
    }
    // Tolerance: exporters write 0.99999833 and 8-bit weights sum to 0.996 (bad-inputs 13).
    if (std::fabs(sum - 1.0) > kWeightSumTolerance) {
        for (float& w : weights) w = static_cast<float>(w / sum);
        fixes.renormalised = true;
    }
    return true;
}

int findCycleJoint(std::span<const int> parents) {
    // Colour walk: 0 unvisited, 1 on the current upward walk, 2 known to reach a root.
    // Each joint is walked once, so this is O(n) and needs no recursion.
    std::vector<unsigned char> state(parents.size(), 0);
    for (size_t start = 0; start < parents.size(); ++start) {
        int j = static_cast<int>(start);
        while (j >= 0 && state[static_cast<size_t>(j)] == 0) {
            state[static_cast<size_t>(j)] = 1;
            j = parents[static_cast<size_t>(j)];
        }
        if (j >= 0 && state[static_cast<size_t>(j)] == 1) return j;  // back on this walk
        for (int k = static_cast<int>(start); k >= 0 && state[static_cast<size_t>(k)] == 1;
             k = parents[static_cast<size_t>(k)])
            state[static_cast<size_t>(k)] = 2;
    }
    return -1;
}

std::string describeCycle(std::span<const int> parents, std::span<const std::string> names,
                          int joint) {
    auto nameOf = [&](int j) {
        return static_cast<size_t>(j) < names.size() ? names[static_cast<size_t>(j)]
                                                     : std::to_string(j);
    };
    std::string chain = nameOf(joint);
    int j = parents[static_cast<size_t>(joint)];
    for (int steps = 0; j != joint && steps < 8; ++steps) {
        chain += " -> " + nameOf(j);
        j = parents[static_cast<size_t>(j)];
    }
    chain += j == joint ? " -> " + nameOf(joint) : " -> ...";
    return "joint '" + nameOf(joint) + "' (" + std::to_string(joint) +
           ") is in a parent cycle: " + chain;
}

}  // namespace core::internal
