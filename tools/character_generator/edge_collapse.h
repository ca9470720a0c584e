#pragma once
// Quadric edge-collapse simplification that keeps a closed mesh manifold.
//
// Used when meshopt_simplify's result fails the manifold check (meshoptimizer 0.18 does not
// test the link condition, so on dense marching-tetrahedra output some collapses pinch thin
// parts into back-to-back triangles). Every collapse here checks the link condition
// (Dey et al. 1999: the edge's endpoints share exactly two neighbours) and rejects normal
// flips, so a closed 2-manifold stays one.

#include "polygonise.h"

namespace chargen {

// Collapses edges, cheapest first, until at most `targetVertices` remain. Cost = quadric
// error (Garland & Heckbert 1997, area-weighted planes, normalised by area) plus
// lengthWeight * edge length^2, which favours even triangle sizes on flat parts.
// Then edges shorter than 0.5 mm are collapsed with lighter checks (link condition and
// orientation only). Deterministic (ties broken by vertex index). Unused vertices are dropped.
void collapseEdges(TriMesh& mesh, int targetVertices, double lengthWeight);

}  // namespace chargen
