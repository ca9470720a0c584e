// Matrix-palette linear blend skinning as a straightforward scalar loop (Magnenat-Thalmann
// et al., Graphics Interface 1988): the reference point for the SIMD kernels' speed-ups.
#include "core/skinning/palette_glm_loop.h"

#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include "core/skinning/skinning_math.h"

namespace core {
namespace {

glm::vec3 bindNormal(const PaletteMesh& mesh, size_t v) {
    const float* n = mesh.normals.data() + 3 * v;
    return {n[0], n[1], n[2]};
}

// The blended matrix's columns (the fourth, the translation, has w = 1 after the blend).
struct Columns {
    glm::vec4 c[4];
};

inline void addScaled(Columns& m, const glm::mat4& joint, float w) {
    for (int i = 0; i < 4; ++i) m.c[i] += joint[i] * w;
}

template <bool kNormals>
void finish(const GlmPaletteJob& job, size_t v, const Columns& m, const float* b) {
    job.outPositions[v] = glm::vec3(m.c[0] * b[0] + m.c[1] * b[1] + m.c[2] * b[2] + m.c[3]);
    if constexpr (kNormals) {
        const glm::vec3 nb = bindNormal(*job.mesh, v);
        job.outNormals[v] =
            normalizeOr(glm::vec3(m.c[0] * nb.x + m.c[1] * nb.y + m.c[2] * nb.z), nb);
    }
}

template <bool kNormals>
void skinPacked(const GlmPaletteJob& job) {
    const PaletteMesh& mesh = *job.mesh;
    for (size_t v = 0; v < job.outPositions.size(); ++v) {
        const PaletteVertex& pv = mesh.packed[v];
        Columns m{};
        for (int k = 0; k < kPackedSlots; ++k)
            addScaled(m, job.palette[pv.joints[k]], pv.weights[k]);
        finish<kNormals>(job, v, m, pv.position);
    }
}

template <bool kNormals>
void skinWide(const GlmPaletteJob& job) {
    const PaletteMesh& mesh = *job.mesh;
    const size_t slots = static_cast<size_t>(mesh.slotCount);
    for (size_t v = 0; v < job.outPositions.size(); ++v) {
        Columns m{};
        for (size_t k = 0; k < slots; ++k)
            addScaled(m, job.palette[mesh.joints[slots * v + k]], mesh.weights[slots * v + k]);
        finish<kNormals>(job, v, m, mesh.positions.data() + 3 * v);
    }
}

}  // namespace

bool GlmPaletteJob::validate() const {
    if (!mesh) return false;
    const size_t n = static_cast<size_t>(mesh->vertexCount);
    if (outPositions.size() != n || palette.size() != static_cast<size_t>(mesh->jointCount))
        return false;
    return outNormals.empty() || outNormals.size() == n;
}

bool GlmPaletteJob::run() const {
    if (!validate()) return false;
    const bool normals = !outNormals.empty();
    if (mesh->layout == PaletteLayout::Packed4)
        normals ? skinPacked<true>(*this) : skinPacked<false>(*this);
    else
        normals ? skinWide<true>(*this) : skinWide<false>(*this);
    return true;
}

}  // namespace core
