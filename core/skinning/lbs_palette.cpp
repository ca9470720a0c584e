// Matrix-palette linear blend skinning: the method module and its CPU backends.
// N. Magnenat-Thalmann, R. Laperriere, D. Thalmann, "Joint-dependent local deformations for
// hand animation and object grasping", Graphics Interface 1988.
#include "core/skinning/lbs_palette.h"

#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "core/assert.h"
#include "core/simd/aligned_vector.h"
#include "core/simd/grouped_kernels.h"
#include "core/simd/skinning_kernels.h"
#include "core/simd/vertex_parallel.h"
#include "core/skinning/palette_backend_base.h"
#include "core/skinning/palette_glm_loop.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

bool acceptsPalette(const Character& character, Report& report) {
    return acceptsBindPositionForm(character, "linear blend (matrix palette)", report);
}

// y = (sum_k w_k S_jk) b and n = normalize(L(sum_k w_k S_jk) n_bind), in double, with L the
// 3x3 part: exact normals for rotations and uniform scale; under non-uniform scale the
// normal follows the matrix itself, not its inverse transpose (as ozz's SkinningJob does
// without an inverse-transpose palette), and the renderer's lighting shows it.
void referencePalette(const Character& character, const Pose& pose,
                      std::vector<glm::dvec3>& positions, std::vector<glm::dvec3>* normals) {
    const SkinnedMesh& mesh = character.mesh;
    const int joints = character.skeleton.jointCount();
    SKIN_ASSERT(pose.jointCount() == joints, "core::referencePalette(): pose size");
    std::vector<AffineTransform> s(static_cast<size_t>(joints));
    for (size_t j = 0; j < s.size(); ++j) s[j] = skinningMatrix(character.bindPose, pose, j);
    const size_t n = static_cast<size_t>(mesh.vertexCount());
    positions.assign(n, glm::dvec3(0.0));
    if (normals) normals->assign(n, glm::dvec3(0.0));
    for (size_t v = 0; v < n; ++v) {
        const glm::dvec3 b(mesh.positions()[v]);
        const glm::dvec3 nb(mesh.normals()[v]);
        glm::dvec3 nsum(0.0);
        for (const Influence& in : mesh.influences(static_cast<int>(v))) {
            if (in.weight == 0.0f) continue;
            positions[v] += double(in.weight) * s[in.joint].apply(b);
            nsum += double(in.weight) * (s[in.joint].linear * nb);
        }
        if (normals) (*normals)[v] = normalizeOr(nsum, nb);
    }
}

}  // namespace

const MethodModule kLbsPaletteMethod{"lbs-palette",
                                     "linear blend, matrix palette",
                                     SkinningMethod::LinearBlend,
                                     kMatrixFloats,
                                     acceptsPalette,
                                     computePaletteJointData,
                                     referencePalette};

bool computePaletteJointData(const Pose& bindPose, const Pose& pose, std::span<float> out) {
    const size_t joints = static_cast<size_t>(pose.jointCount());
    if (bindPose.jointCount() != pose.jointCount() || out.size() != joints * kMatrixFloats)
        return false;
    for (size_t j = 0; j < joints; ++j) {
        const AffineTransform s = skinningMatrix(bindPose, pose, j);
        const glm::dmat3& r = s.linear;
        float* m = out.data() + j * kMatrixFloats;
        for (int c = 0; c < 3; ++c) {
            for (int i = 0; i < 3; ++i) m[4 * c + i] = static_cast<float>(r[c][i]);
            m[4 * c + 3] = 0.0f;
        }
        for (int i = 0; i < 3; ++i) m[12 + i] = static_cast<float>(s.translation[i]);
        m[15] = 1.0f;
    }
    return true;
}

const BackendInfo kPaletteBackendInfo{"cpu-lbs-palette",
                                      "CPU linear blend (matrix palette, SIMD, threads)",
                                      &kLbsPaletteMethod, SkinningDevice::Cpu,
                                      "Bind positions and one 3x4 skinning matrix per joint, "
                                      "blended per vertex over its non-zero influences only "
                                      "(one loop per influence count) by SIMD kernels picked "
                                      "for this CPU at run time (AVX-512 / AVX2 / SSE4 / "
                                      "scalar), over worker threads; needs local positions "
                                      "that agree with the bind pose."};
const BackendInfo kGlmScalarBackendInfo{
    "cpu-lbs-glm-scalar", "CPU linear blend (matrix palette, plain GLM loop, compiled per ISA)",
    &kLbsPaletteMethod, SkinningDevice::Cpu,
    "The same palette data skinned by a straightforward single-threaded loop blending "
    "glm::mat4 per vertex, compiled -O3 for each instruction set and run with the best one "
    "this CPU has (no intrinsics): the baseline the benchmarks compare against."};

namespace {

// With influence paths (the default) the form is regrouped at prepare() by non-zero
// influence count (simd/influence_groups.h) where that pays (influencePathsPay()); otherwise
// every vertex runs the padded loop.
class CpuLbsPaletteBackend final : public PaletteFormBackend {
public:
    explicit CpuLbsPaletteBackend(bool influencePaths) : m_influencePaths(influencePaths) {}
    const BackendInfo& info() const override { return kPaletteBackendInfo; }
    void setThreadCount(int threads) override { m_parallel.setThreadCount(threads); }
    int threadCount() const override { return m_parallel.threadCount(); }
    std::string simdTarget() const override { return simd::dispatchedTargetName(); }

    bool prepare(const Character& character, Report& report) override {
        if (!PaletteFormBackend::prepare(character, report)) return false;
        m_grouped = false;
        if (m_influencePaths) {
            m_groups = simd::groupPaletteMesh(m_mesh);
            m_grouped = simd::influencePathsPay(m_groups.partition, m_mesh.slotCount);
            if (!m_grouped) m_groups = {};
        }
        return true;
    }

    std::size_t bytesPerVertex(bool withNormals) const override {
        return m_grouped ? m_groups.bytesPerVertex(withNormals)
                         : m_mesh.bytesPerVertex(withNormals);
    }

private:
    bool deform(std::span<glm::vec3> positions, std::span<glm::vec3> normals,
                NormalLength length) override {
        if (m_grouped) {
            simd::GroupedPaletteArgs args;
            args.form = &m_groups;
            args.matrices = m_jointData.data();
            args.normals = !normals.empty();
            args.renormalise = length == NormalLength::Unit;
            args.meshNormals = m_mesh.normals.data();
            args.outPositions = &positions.data()->x;
            args.outNormals = normals.empty() ? nullptr : &normals.data()->x;
            runSplit<simd::GroupedPaletteArgs, simd::skinGroupedPaletteRange>(m_parallel, args,
                                                                              positions.size());
            return true;
        }
        simd::PaletteKernelArgs args = formArgs<simd::PaletteKernelArgs>(positions, normals);
        args.matrices = m_jointData.data();
        args.renormalise = length == NormalLength::Unit;
        runSplit<simd::PaletteKernelArgs, simd::skinPaletteRange>(m_parallel, args,
                                                                  positions.size());
        return true;
    }

    bool m_influencePaths = true;
    bool m_grouped = false;  // influence paths asked for and paying on this character
    simd::GroupedPaletteForm m_groups;
    simd::VertexParallel m_parallel;
};

class CpuLbsGlmScalarBackend final : public PaletteFormBackend {
public:
    const BackendInfo& info() const override { return kGlmScalarBackendInfo; }
    std::string simdTarget() const override { return glmLoopTargetName(); }

private:
    bool deform(std::span<glm::vec3> positions, std::span<glm::vec3> normals,
                NormalLength length) override {
        GlmPaletteJob job;
        job.mesh = &m_mesh;
        // The joint data are column-major 4x4 matrices: read them as glm::mat4 as they are.
        job.palette = {reinterpret_cast<const glm::mat4*>(m_jointData.data()),
                       static_cast<size_t>(m_mesh.jointCount)};
        job.outPositions = positions;
        job.outNormals = normals;
        job.renormalise = length == NormalLength::Unit;
        return job.run();
    }
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuLbsPaletteBackend(bool influencePaths) {
    return std::make_unique<CpuLbsPaletteBackend>(influencePaths);
}
std::unique_ptr<SkinningBackend> makeCpuLbsGlmScalarBackend() {
    return std::make_unique<CpuLbsGlmScalarBackend>();
}

}  // namespace core
