#pragma once
// Sparse marching tetrahedra over a regular grid.
//
// The grid is cut into blocks of 8^3 cells; a block is evaluated only when the field at its
// centre is within the block's half diagonal of zero (the field is Lipschitz-1, so no other
// block can hold surface). Every grid corner is evaluated exactly once, so neighbouring
// blocks agree on it and the result is watertight. Each cube is split into 6 tetrahedra
// around its main diagonal (the same split in every cube, so faces match), which gives a
// closed, consistently oriented 2-manifold without the ambiguous cases of marching cubes.

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "implicit_body.h"

namespace chargen {

struct TriMesh {
    std::vector<glm::dvec3> positions;
    std::vector<std::uint32_t> indices;  // 3 per triangle, counter-clockwise seen from outside
};

struct GridSpec {
    glm::dvec3 origin{0.0};
    double cell = 0.0025;                    // metres
    int cellsX = 0, cellsY = 0, cellsZ = 0;  // multiples of 8
};

// The zero set of `body` (outward normals point to positive field values).
// `threads` >= 1 evaluates blocks in parallel; the output does not depend on it.
TriMesh polygonise(const Body& body, const GridSpec& grid, int threads);

}  // namespace chargen
