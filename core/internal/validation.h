#pragma once
// Checks shared by the builders (buildMesh, buildSkeleton) and the readers, so a file and
// a programmatic RawMesh/RawSkeleton are judged by the same rules; readers add the line.

#include <cstdint>
#include <span>
#include <string>

namespace core::internal {

// What checkVertexSlots() changed in place.
struct VertexFixes {
    bool renormalised = false;  // weights rescaled to sum to 1
    bool paddingReset = false;  // a zero-weight slot's joint index set to 0
};

// Checks the slots of one vertex: `joints` and `weights` have one entry per slot, weights
// already known to be finite. `jointLimit` is the number of valid joint indices.
// Errors (false, `error` = "vertex V, influence K: ..." or "vertex V: ..."): a negative
// weight, all weights zero, an out-of-range joint in a slot of weight > 0, one joint in
// two slots of weight > 0. Otherwise fixes in place and says what it fixed: a weight sum
// off 1 by more than kWeightSumTolerance is renormalised; zero-weight slots whose joint
// is out of range are reset to joint 0 (padding may hold any index).
bool checkVertexSlots(int vertex, std::span<std::int64_t> joints, std::span<float> weights,
                      int jointLimit, std::string& error, VertexFixes& fixes);

// A joint that lies on a parent cycle, or -1 when the hierarchy is a forest.
// Every parent must be -1 or in 0..parents.size()-1.
int findCycleJoint(std::span<const int> parents);

// "joint 'a' (3) is in a parent cycle: a -> b -> a", for a joint findCycleJoint() returned.
std::string describeCycle(std::span<const int> parents, std::span<const std::string> names,
                          int joint);

}  // namespace core::internal
