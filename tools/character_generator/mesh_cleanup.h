#pragma once
// Clean-up of the polygonised surface: keeping the largest piece, simplification with
// meshoptimizer, projection back onto the implicit surface, and the manifold checks that
// decide whether a simplified result is kept.

#include <string>

#include "implicit_body.h"
#include "polygonise.h"

namespace chargen {

struct MeshCheck {
    int boundaryEdges = 0;        // directed edges without their opposite
    int nonManifoldEdges = 0;     // directed edges used twice (also: flipped neighbours)
    int nonManifoldVertices = 0;  // vertices whose triangle fan is not a single disk
    int degenerateTriangles = 0;  // repeated index or area < 1e-12 m^2
    int components = 0;
    int eulerCharacteristic = 0;  // V - E + F
    bool ok() const {
        return boundaryEdges == 0 && nonManifoldEdges == 0 && nonManifoldVertices == 0 &&
               degenerateTriangles == 0 && components == 1;
    }
    std::string text() const;
};

MeshCheck checkMesh(const TriMesh& mesh);

// Keeps the connected piece with the most triangles and drops unused vertices.
void keepLargestComponent(TriMesh& mesh);

// Simplifies to about `targetVertices` vertices with the link-condition edge collapse of
// edge_collapse.h; the result must pass checkMesh(). Vertices end up in first-use order of a
// vertex-cache-optimised index buffer. Appends what happened to `log`; false when no result passed
// (mesh unchanged).
bool simplify(TriMesh& mesh, int targetVertices, std::string& log);

// Moves each vertex onto the zero set of `body` (a few Newton steps along the gradient),
// keeping a move only when no incident triangle flips.
void projectToSurface(TriMesh& mesh, const Body& body);

// Triangles whose normal is more than ~72 degrees off the field's gradient (folds).
int countFolds(const TriMesh& mesh, const Body& body);

// Tangential relaxation (Laplacian smoothing with the normal component removed) followed by
// projection; evens out triangle shapes after simplification.
void relax(TriMesh& mesh, const Body& body, int iterations);

}  // namespace chargen
