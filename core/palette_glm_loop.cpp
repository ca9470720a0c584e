// Matrix-palette linear blend skinning as a straightforward scalar loop (Magnenat-Thalmann
// et al., Graphics Interface 1988): the reference point for the SIMD kernels' speed-ups.
#include "core/palette_glm_loop.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace core {
namespace {

glm::vec3 unitOr(const glm::vec3& n, const glm::vec3& fallback) {
    const float len2 = glm::dot(n, n);
    return len2 > 1e-30f ? n / std::sqrt(len2) : fallback;
}

glm::vec3 bindNormal(const PaletteMesh& mesh, size_t v) {
    const float* n = mesh.normals.data() + 3 * v;
    return {n[0], n[1], n[2]};
}

void skinPacked(const GlmPaletteJob& job) {
    const PaletteMesh& mesh = *job.mesh;
    const bool withNormals = !job.outNormals.empty();
    for (size_t v = 0; v < job.outPositions.size(); ++v) {
        const PaletteVertex& pv = mesh.packed[v];
        const glm::mat3x4 m = job.palette[pv.joints[0]] * pv.weights[0] +
                              job.palette[pv.joints[1]] * pv.weights[1] +
                              job.palette[pv.joints[2]] * pv.weights[2] +
                              job.palette[pv.joints[3]] * pv.weights[3];
        const glm::vec4 p(pv.position[0], pv.position[1], pv.position[2], 1.0f);
        job.outPositions[v] = p * m;
        if (withNormals) {
            const glm::vec3 nb = bindNormal(mesh, v);
            job.outNormals[v] = unitOr(glm::vec4(nb, 0.0f) * m, nb);
        }
    }
}

void skinWide(const GlmPaletteJob& job) {
    const PaletteMesh& mesh = *job.mesh;
    const size_t slots = static_cast<size_t>(mesh.slotCount);
    const bool withNormals = !job.outNormals.empty();
    for (size_t v = 0; v < job.outPositions.size(); ++v) {
        glm::mat3x4 m(0.0f);
        for (size_t k = 0; k < slots; ++k)
            m += job.palette[mesh.joints[slots * v + k]] * mesh.weights[slots * v + k];
        const float* b = mesh.positions.data() + 3 * v;
        job.outPositions[v] = glm::vec4(b[0], b[1], b[2], 1.0f) * m;
        if (withNormals) {
            const glm::vec3 nb = bindNormal(mesh, v);
            job.outNormals[v] = unitOr(glm::vec4(nb, 0.0f) * m, nb);
        }
    }
}

}  // namespace

bool computeGlmPalette(const PaletteMesh& mesh, const Pose& pose, std::span<glm::mat3x4> rows) {
    const size_t joints = static_cast<size_t>(mesh.jointCount);
    if (static_cast<size_t>(pose.jointCount()) != joints || rows.size() != joints) return false;
    for (size_t j = 0; j < joints; ++j) {
        // pose * bind^-1 = translate(p - d pb) * rotate(d), d = q conj(qb): composing the
        // rotations as quaternions keeps the 3x3 part orthonormal to float precision, which
        // normals of vertices whose joints' rotations nearly cancel need.
        const glm::quat d = glm::normalize(pose.orientations[j]) *
                            glm::conjugate(glm::normalize(mesh.bindJointOrientations[j]));
        const glm::vec3 t = pose.positions[j] - d * mesh.bindJointPositions[j];
        const glm::mat4 skin = glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(d);
        rows[j] = glm::mat3x4(glm::transpose(skin));
    }
    return true;
}

bool GlmPaletteJob::validate() const {
    if (!mesh) return false;
    const size_t n = static_cast<size_t>(mesh->vertexCount);
    if (outPositions.size() != n || palette.size() != static_cast<size_t>(mesh->jointCount))
        return false;
    return outNormals.empty() || outNormals.size() == n;
}

bool GlmPaletteJob::run() const {
    if (!validate()) return false;
    if (mesh->layout == PaletteLayout::Packed4)
        skinPacked(*this);
    else
        skinWide(*this);
    return true;
}

}  // namespace core
