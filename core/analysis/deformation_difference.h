#pragma once
// How far apart two deformations of the same mesh are, per vertex and in summary: what the
// Compare panel colours the mesh by and what `skinspect-cli compare` prints. Distances are
// computed in double from the float positions the two backends wrote (for a GPU backend,
// what it read back from the GPU), so the figures are those of the devices themselves.

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/animation.h"

namespace core {

struct DifferenceStats {
    double maxDistance = 0.0;  // metres: the largest |a - b|
    double rmsDistance = 0.0;  // metres: sqrt(mean |a - b|^2) over every vertex
    int worstVertex = -1;      // the vertex of maxDistance (lowest index on ties); -1: no vertex
    int aboveThreshold = 0;    // vertices with |a - b| > threshold (strictly)
    int vertexCount = 0;
};

// |a[i] - b[i]| for every vertex into `distances` (a.size() entries). a, b and distances
// must have the same size (asserted). Allocates nothing.
void vertexDistances(std::span<const glm::vec3> a, std::span<const glm::vec3> b,
                     std::span<float> distances);

// The summary of per-vertex distances (as vertexDistances() writes them). threshold in
// metres. An empty span gives the default DifferenceStats.
DifferenceStats differenceStats(std::span<const float> distances, double threshold);

// The same straight from two position arrays of equal size (asserted).
DifferenceStats differenceStats(std::span<const glm::vec3> a, std::span<const glm::vec3> b,
                                double threshold);

// The times a clip scan visits: every key time of `clip` (Animation::keyTimes()) and the
// midpoint between each two consecutive keys, ascending; when `looping` and the clip loops
// past its last key (a seed clip blends the last key into the first over one key interval),
// also the midpoint of that last interval, (last key + duration(true)) / 2. A clip with one
// key (or none) gives {0}.
std::vector<double> scanTimes(const Animation& clip, bool looping);

}  // namespace core
