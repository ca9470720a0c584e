// Load-time conversion of the seed form into the palette form, and the per-frame skinning
// matrices. Matrix-palette skinning: N. Magnenat-Thalmann, R. Laperriere, D. Thalmann,
// "Joint-dependent local deformations for hand animation and object grasping", Graphics
// Interface 1988; the raw -> runtime split follows ozz-animation's offline/runtime meshes.
#include "core/palette_skinning.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/quaternion.h"

namespace core {
namespace {

static_assert(kMaxJoints <= 65536, "Wide layout joint indices are uint16");

glm::dvec3 rotateDouble(const glm::quat& qf, const glm::dvec3& p) {
    const glm::dquat q = glm::normalize(glm::dquat(qf.w, qf.x, qf.y, qf.z));
    const glm::dvec3 v(q.x, q.y, q.z);
    const glm::dvec3 t = 2.0 * glm::cross(v, p);
    return p + q.w * t + glm::cross(v, t);
}

// The most non-zero influences any vertex has (at least 1).
int largestInfluenceCount(const SkinnedMesh& mesh) {
    int most = 1;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        int count = 0;
        for (const Influence& in : mesh.influences(v)) count += in.weight > 0.0f;
        most = std::max(most, count);
    }
    return most;
}

// Copies the non-zero influences of `vertex` into `joints` / `weights` (slots entries
// each), padding with joint 0 at weight 0.
template <class Joint>
void copySlots(const SkinnedMesh& mesh, int vertex, int slots, Joint* joints, float* weights) {
    int k = 0;
    for (const Influence& in : mesh.influences(vertex)) {
        if (in.weight <= 0.0f) continue;
        joints[k] = static_cast<Joint>(in.joint);
        weights[k] = in.weight;
        ++k;
    }
    for (; k < slots; ++k) {
        joints[k] = 0;
        weights[k] = 0.0f;
    }
}

void fillPacked(const SkinnedMesh& mesh, PaletteMesh& out) {
    out.packed.resize(static_cast<size_t>(mesh.vertexCount()));
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        PaletteVertex& pv = out.packed[static_cast<size_t>(v)];
        const glm::vec3 b = mesh.positions()[static_cast<size_t>(v)];
        pv.position[0] = b.x;
        pv.position[1] = b.y;
        pv.position[2] = b.z;
        copySlots(mesh, v, kPackedSlots, pv.joints, pv.weights);
    }
}

void fillWide(const SkinnedMesh& mesh, PaletteMesh& out) {
    const size_t n = static_cast<size_t>(mesh.vertexCount());
    const size_t slots = static_cast<size_t>(out.slotCount);
    out.positions.assign(3 * n + 1, 0.0f);
    out.joints.assign(slots * n, 0);
    out.weights.assign(slots * n, 0.0f);
    for (size_t v = 0; v < n; ++v) {
        const glm::vec3 b = mesh.positions()[v];
        std::copy(&b.x, &b.x + 3, out.positions.data() + 3 * v);
        copySlots(mesh, static_cast<int>(v), out.slotCount, out.joints.data() + slots * v,
                  out.weights.data() + slots * v);
    }
}

}  // namespace

std::size_t PaletteMesh::bytesPerVertex(bool withNormals) const {
    const std::size_t vec3 = 3 * sizeof(float);
    const std::size_t in = layout == PaletteLayout::Packed4
                               ? sizeof(PaletteVertex)
                               : vec3 + static_cast<std::size_t>(slotCount) *
                                            (sizeof(std::uint16_t) + sizeof(float));
    return in + vec3 + (withNormals ? 2 * vec3 : 0);
}

double perInfluenceBindResidual(const Character& character) {
    const SkinnedMesh& mesh = character.mesh;
    const Pose& bind = character.bindPose;
    double worst = 0.0;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec3 b(mesh.positions()[static_cast<size_t>(v)]);
        for (const Influence& in : mesh.influences(v)) {
            if (in.weight <= 0.0f) continue;
            const glm::dvec3 y = glm::dvec3(bind.positions[in.joint]) +
                                 rotateDouble(bind.orientations[in.joint], glm::dvec3(in.local));
            worst = std::max(worst, glm::length(y - b));
        }
    }
    return worst;
}

double paletteBindTolerance(const Character& character) {
    const SkinnedMesh& mesh = character.mesh;
    double extent = mesh.size();
    for (const glm::vec3& c : {mesh.boundsMin(), mesh.boundsMax()})
        for (int i = 0; i < 3; ++i) extent = std::max(extent, std::fabs(double(c[i])));
    return kPaletteBindTolerance * extent;
}

std::optional<PaletteMesh> buildPaletteMesh(const Character& character, Report& report) {
    const SkinnedMesh& mesh = character.mesh;
    const int joints = character.skeleton.jointCount();
    if (character.bindPose.jointCount() != joints) {
        report.error(character.name, 0,
                     "palette form: the bind pose has " +
                         std::to_string(character.bindPose.jointCount()) +
                         " joints, the skeleton " + std::to_string(joints));
        return std::nullopt;
    }
    PaletteMesh out;
    out.bindResidual = perInfluenceBindResidual(character);
    const double tolerance = paletteBindTolerance(character);
    if (!(out.bindResidual <= tolerance)) {
        report.error(character.name, 0,
                     "palette form: per-influence bind residual " +
                         std::to_string(out.bindResidual) + " m exceeds " +
                         std::to_string(tolerance) +
                         " m (the influences' local positions do not agree with one bind "
                         "position per vertex, so bind matrices cannot reproduce the seed "
                         "formula; use cpu-lbs-seed)");
        return std::nullopt;
    }
    out.vertexCount = mesh.vertexCount();
    out.jointCount = joints;
    out.slotCount = largestInfluenceCount(mesh);
    const bool packed = out.slotCount <= kPackedSlots && joints <= kMaxPackedJoints;
    out.layout = packed ? PaletteLayout::Packed4 : PaletteLayout::Wide;
    if (packed) {
        out.slotCount = kPackedSlots;
        fillPacked(mesh, out);
    } else {
        fillWide(mesh, out);
    }
    const size_t n = static_cast<size_t>(mesh.vertexCount());
    out.normals.assign(3 * n + kNormalPadding, 0.0f);
    for (size_t v = 0; v < n; ++v) {
        const glm::vec3 nb = mesh.normals()[v];
        std::copy(&nb.x, &nb.x + 3, out.normals.data() + 3 * v);
    }
    out.bindJointPositions = character.bindPose.positions;
    out.bindJointOrientations = character.bindPose.orientations;
    return out;
}

void writeRigidMatrix(const glm::quat& qIn, const glm::vec3& p, float* out) {
    const glm::quat q = normalizeSafe(qIn);  // file quaternions are unit only to 1e-5
    const glm::vec3 axes[3] = {applyRotation(q, glm::vec3(1, 0, 0)),
                               applyRotation(q, glm::vec3(0, 1, 0)),
                               applyRotation(q, glm::vec3(0, 0, 1))};
    for (int c = 0; c < 3; ++c) {
        out[4 * c + 0] = axes[c].x;
        out[4 * c + 1] = axes[c].y;
        out[4 * c + 2] = axes[c].z;
        out[4 * c + 3] = 0.0f;
    }
    out[12] = p.x;
    out[13] = p.y;
    out[14] = p.z;
    out[15] = 1.0f;
}

bool computeSkinningMatrices(const PaletteMesh& mesh, const Pose& pose, std::span<float> out) {
    const size_t joints = static_cast<size_t>(mesh.jointCount);
    if (pose.jointCount() != mesh.jointCount || out.size() != joints * kMatrixFloats)
        return false;
    for (size_t j = 0; j < joints; ++j) {
        // S_j x = p_j + q_j conj(qb_j) (x - pb_j) = d_j x + (p_j - d_j pb_j).
        const glm::quat d = normalizeSafe(pose.orientations[j]) *
                            glm::conjugate(normalizeSafe(mesh.bindJointOrientations[j]));
        const glm::vec3 t = pose.positions[j] - applyRotation(d, mesh.bindJointPositions[j]);
        writeRigidMatrix(d, t, out.data() + j * kMatrixFloats);
    }
    return true;
}

}  // namespace core
