#pragma once
// Skinning weights of the polygonised mannequin.
//
// 1. Every vertex gets the joint of the primitive closest to it (implicit_body.h): a rigid
//    segmentation into body parts.
// 2. For each joint, the geodesic distance (Dijkstra over mesh edges) from its part is
//    computed within a blend radius set per joint (wide on the torso and thighs, narrow on
//    the phalanges). A vertex takes weight (1 - (g/R)^2)^2 from each part within R of it,
//    and 1 from its own part, so weights cross every part boundary at 50/50 with zero slope
//    (elbows and knees bend smoothly, fingers follow their own phalanges).
//    Geodesic rather than straight-line distance keeps fingers from pulling on their
//    neighbours, and parts on opposite sides or of different fingers never mix.
// 3. The weights are averaged twice with the vertex's neighbours, cut to the 4 largest and
//    normalised to sum 1.

#include <array>
#include <vector>

#include "implicit_body.h"
#include "polygonise.h"

namespace chargen {

struct VertexWeights {
    std::array<int, 4> joints{0, 0, 0, 0};
    std::array<double, 4> weights{0.0, 0.0, 0.0, 0.0};  // descending, sum 1, unused = 0
};

std::vector<VertexWeights> computeWeights(const TriMesh& mesh, const Body& body);

}  // namespace chargen
