#pragma once
// The plain scalar GLM loop on the palette form: the baseline every fast CPU skinning path
// is measured against (cpu-lbs-glm-scalar, core::kBaselineBackend). Written the way an
// engine programmer writes it: per vertex, blend the influences' glm::mat3x4 (the first
// three rows of pose * inverse bind) by weight, then vec4(p, 1) * M; single-threaded, no
// hand vectorisation, compiled with the project's normal flags.

#include <span>

#include <glm/mat3x4.hpp>
#include <glm/vec3.hpp>

#include "core/palette_skinning.h"
#include "core/pose.h"

namespace core {

// rows[j] = the first three rows of pose_j * bind_j^-1 (as 4x4 matrices), so that
// vec4(b, 1) * rows[j] is the skinned position of bind position b. rows: jointCount
// entries. False (nothing written) when the pose or rows have the wrong size.
bool computeGlmPalette(const PaletteMesh& mesh, const Pose& pose, std::span<glm::mat3x4> rows);

struct GlmPaletteJob {
    const PaletteMesh* mesh = nullptr;
    std::span<const glm::mat3x4> palette;  // jointCount, from computeGlmPalette()
    std::span<glm::vec3> outPositions;     // vertexCount
    std::span<glm::vec3> outNormals;       // vertexCount, or empty to skip normals

    // True when mesh is set and the sizes agree.
    bool validate() const;
    // validate(), then deforms. False (writing nothing) when validate() fails.
    bool run() const;
};

}  // namespace core
