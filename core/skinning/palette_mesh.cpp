// Load-time conversion of the seed form into the bind-position form, and the residual check
// of the methods that use it. The raw -> runtime split follows ozz-animation's
// offline/runtime meshes.
#include "core/skinning/palette_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/skinning/method_module.h"

#include <glm/geometric.hpp>

#include "core/skinning/skinning_math.h"

namespace core {
namespace {

static_assert(kMaxJoints <= 65536, "Wide layout joint indices are uint16");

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
// each), largest weight first (stable: ties keep the mesh's order), padding with joint 0 at
// weight 0.
template <class Joint>
void copySlots(const SkinnedMesh& mesh, int vertex, int slots, Joint* joints, float* weights) {
    Influence sorted[kMaxInfluences];
    int k = 0;
    for (const Influence& in : mesh.influences(vertex))
        if (in.weight > 0.0f) sorted[k++] = in;
    std::stable_sort(sorted, sorted + k,
                     [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    for (int i = 0; i < k; ++i) {
        joints[i] = static_cast<Joint>(sorted[i].joint);
        weights[i] = sorted[i].weight;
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
    const std::size_t in =
        layout == PaletteLayout::Packed4
            ? sizeof(PaletteVertex)
            : vec3 + static_cast<std::size_t>(slotCount) * (sizeof(std::uint16_t) + sizeof(float));
    return in + vec3 + (withNormals ? 2 * vec3 : 0);
}

double perInfluenceBindResidual(const SkinnedMesh& mesh, const Pose& bind) {
    double worst = 0.0;
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const glm::dvec3 b(mesh.positions()[static_cast<size_t>(v)]);
        for (const Influence& in : mesh.influences(v)) {
            if (in.weight <= 0.0f) continue;
            const glm::dvec3 y = glm::dvec3(bind.positions[in.joint]) +
                                 rotateDouble(glm::normalize(toDouble(bind.orientations[in.joint])),
                                              glm::dvec3(in.local));
            worst = std::max(worst, glm::length(y - b));
        }
    }
    return worst;
}

double paletteBindTolerance(const SkinnedMesh& mesh) {
    double extent = mesh.size();
    for (const glm::vec3& c : {mesh.boundsMin(), mesh.boundsMax()})
        for (int i = 0; i < 3; ++i) extent = std::max(extent, std::fabs(double(c[i])));
    return kPaletteBindTolerance * extent;
}

bool acceptsBindPositionForm(const Character& character, const char* method, Report& report) {
    if (!bindPoseFitsSkeleton(character, method, report)) return false;
    const double residual = perInfluenceBindResidual(character.mesh, character.bindPose);
    const double tolerance = paletteBindTolerance(character.mesh);
    if (residual <= tolerance) return true;
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, "per-influence bind residual %.3g m exceeds %.3g m",
                  residual, tolerance);
    report.error(
        character.messageLabel(), 0,
        std::string(method) + ": " + numbers +
            " (the influences' local positions do not agree with one bind position per "
            "vertex, so skinning transforms pose * inverse(bind) cannot reproduce the seed "
            "formula; use a seed-formula backend such as cpu-lbs-seed)");
    return false;
}

std::optional<PaletteMesh> buildPaletteMesh(const Character& character, Report& report) {
    const SkinnedMesh& mesh = character.mesh;
    const int joints = character.skeleton.jointCount();
    if (!bindPoseFitsSkeleton(character, "bind-position form", report)) return std::nullopt;
    PaletteMesh out;
    out.bindResidual = perInfluenceBindResidual(mesh, character.bindPose);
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

}  // namespace core
