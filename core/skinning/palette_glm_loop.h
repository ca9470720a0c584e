#pragma once
// The plain scalar GLM loop on the palette form: the baseline every fast CPU skinning path
// is measured against (cpu-lbs-glm-scalar, core::kBaselineBackend). Written the way an
// engine programmer writes it: per vertex, blend the influences' glm::mat4 skinning matrices
// (lbs_palette.h's per-joint data, read as they are) by weight, then M * vec4(p, 1);
// single-threaded, no hand vectorisation, compiled with the project's normal flags.

#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "core/skinning/palette_mesh.h"

namespace core {

struct GlmPaletteJob {
    const PaletteMesh* mesh = nullptr;
    std::span<const glm::mat4> palette;  // jointCount, computePaletteJointData()'s matrices
    std::span<glm::vec3> outPositions;   // vertexCount
    std::span<glm::vec3> outNormals;     // vertexCount, or empty to skip normals

    // True when mesh is set and the sizes agree.
    bool validate() const;
    // validate(), then deforms. False (writing nothing) when validate() fails.
    bool run() const;
};

}  // namespace core
