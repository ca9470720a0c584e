#pragma once
// What the conformance tests measure: one backend's deformation of a character for a pose
// against its method module's double-precision reference (core/skinning/method_module.h).

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "core/character.h"
#include "core/skinning_backend.h"

namespace conformance {

struct Deviation {
    double position = 0.0;    // max |backend - reference|, metres
    double normal = 0.0;      // max |backend - reference| of the unit normals
    double unitLength = 0.0;  // max ||normal| - 1|
    bool skinned = false;     // skin() returned true
};

inline Deviation& worstOf(Deviation& a, const Deviation& b) {
    a.position = std::max(a.position, b.position);
    a.normal = std::max(a.normal, b.normal);
    a.unitLength = std::max(a.unitLength, b.unitLength);
    a.skinned = b.skinned;
    return a;
}

// Skins `pose` with the prepared `backend` and compares with backend.info().module's
// reference, which knows nothing of the backend's code.
inline Deviation deviation(core::SkinningBackend& backend, const core::Character& character,
                           const core::Pose& pose) {
    const size_t n = static_cast<size_t>(character.mesh.vertexCount());
    std::vector<glm::vec3> positions(n), normals(n);
    Deviation d;
    d.skinned = backend.skin(pose, positions, normals);
    if (!d.skinned) return d;
    std::vector<glm::dvec3> refPositions, refNormals;
    backend.info().module->reference(character, pose, refPositions, &refNormals);
    for (size_t v = 0; v < n; ++v) {
        d.position = std::max(d.position, glm::length(glm::dvec3(positions[v]) - refPositions[v]));
        d.normal = std::max(d.normal, glm::length(glm::dvec3(normals[v]) - refNormals[v]));
        d.unitLength = std::max(d.unitLength, std::abs(double(glm::length(normals[v])) - 1.0));
    }
    return d;
}

}  // namespace conformance
