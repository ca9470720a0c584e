#include "core/palette_backends.h"

#include <optional>
#include <vector>

#include <glm/mat3x4.hpp>

#include "core/palette_glm_loop.h"
#include "core/palette_skinning.h"
#include "core/simd/aligned_vector.h"
#include "core/simd/skinning_kernels.h"
#include "core/simd/vertex_parallel.h"

namespace core {

const BackendInfo kPaletteBackendInfo{
    "cpu-lbs-palette", "CPU linear blend (matrix palette, SIMD, threads)",
    SkinningMethod::LinearBlend, SkinningDevice::Cpu,
    "Bind positions and one 3x4 skinning matrix per joint, blended per vertex by SIMD "
    "kernels picked for this CPU at run time (AVX-512 / AVX2 / SSE4 / scalar), over worker "
    "threads; needs local positions that agree with the bind pose."};
const BackendInfo kGlmScalarBackendInfo{
    "cpu-lbs-glm-scalar", "CPU linear blend (matrix palette, plain GLM loop)",
    SkinningMethod::LinearBlend, SkinningDevice::Cpu,
    "The same palette data skinned by a straightforward single-threaded loop blending "
    "glm::mat3x4 per vertex: the baseline the benchmarks compare against."};

namespace {

// What both palette backends share: the palette form, the output buffers of
// deformInPlace() and the per-frame argument checks.
class PaletteFormBackend : public SkinningBackend {
public:
    bool prepare(const Character& character, Report& report) override {
        m_prepared = false;
        std::optional<PaletteMesh> mesh = buildPaletteMesh(character, report);
        if (!mesh) return false;
        m_mesh = std::move(*mesh);
        const size_t n = static_cast<size_t>(m_mesh.vertexCount);
        m_ownPositions.assign(n, glm::vec3(0.0f));
        m_ownNormals.assign(n, glm::vec3(0.0f));
        prepareFrameData();
        m_prepared = true;
        return true;
    }

    bool skin(const Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        const size_t n = static_cast<size_t>(m_mesh.vertexCount);
        if (!m_prepared || pose.jointCount() != m_mesh.jointCount || positions.size() != n)
            return false;
        if (!normals.empty() && normals.size() != n) return false;
        return deform(pose, positions, normals);
    }

    bool deformInPlace(const Pose& pose, bool withNormals) override {
        if (!m_prepared || pose.jointCount() != m_mesh.jointCount) return false;
        return deform(pose, m_ownPositions,
                      withNormals ? std::span<glm::vec3>(m_ownNormals) : std::span<glm::vec3>());
    }

    std::size_t bytesPerVertex(bool withNormals) const override {
        return m_mesh.bytesPerVertex(withNormals);
    }

protected:
    // Sizes the per-frame buffers (called by prepare()).
    virtual void prepareFrameData() = 0;
    // Deforms into checked spans (normals empty: positions only).
    virtual bool deform(const Pose& pose, std::span<glm::vec3> positions,
                        std::span<glm::vec3> normals) = 0;

    bool m_prepared = false;
    PaletteMesh m_mesh;
    simd::AlignedVector<glm::vec3> m_ownPositions;
    simd::AlignedVector<glm::vec3> m_ownNormals;
};

class CpuLbsPaletteBackend final : public PaletteFormBackend {
public:
    const BackendInfo& info() const override { return kPaletteBackendInfo; }
    void setThreadCount(int threads) override { m_parallel.setThreadCount(threads); }
    int threadCount() const override { return m_parallel.threadCount(); }
    std::string simdTarget() const override { return simd::dispatchedTargetName(); }

private:
    void prepareFrameData() override {
        m_matrices.assign(static_cast<size_t>(m_mesh.jointCount) * kMatrixFloats, 0.0f);
    }

    bool deform(const Pose& pose, std::span<glm::vec3> positions,
                std::span<glm::vec3> normals) override {
        if (!computeSkinningMatrices(m_mesh, pose, m_matrices)) return false;
        simd::PaletteKernelArgs args;
        args.layout = m_mesh.layout;
        args.packed = m_mesh.packed.data();
        args.positions = m_mesh.positions.data();
        args.joints = m_mesh.joints.data();
        args.weights = m_mesh.weights.data();
        args.slotCount = m_mesh.slotCount;
        args.matrices = m_matrices.data();
        args.outPositions = &positions.data()->x;
        if (!normals.empty()) {
            args.bindNormals = m_mesh.normals.data();
            args.outNormals = &normals.data()->x;
        }
        m_parallel.run(positions.size(), &runRange, &args);
        return true;
    }

    static void runRange(const void* context, std::size_t begin, std::size_t end) {
        simd::skinPaletteRange(*static_cast<const simd::PaletteKernelArgs*>(context), begin, end);
    }

    simd::AlignedVector<float> m_matrices;  // per frame, sized at prepare()
    simd::VertexParallel m_parallel;
};

class CpuLbsGlmScalarBackend final : public PaletteFormBackend {
public:
    const BackendInfo& info() const override { return kGlmScalarBackendInfo; }
    std::string simdTarget() const override { return "scalar"; }

private:
    void prepareFrameData() override {
        m_palette.assign(static_cast<size_t>(m_mesh.jointCount), glm::mat3x4(1.0f));
    }

    bool deform(const Pose& pose, std::span<glm::vec3> positions,
                std::span<glm::vec3> normals) override {
        if (!computeGlmPalette(m_mesh, pose, m_palette)) return false;
        GlmPaletteJob job;
        job.mesh = &m_mesh;
        job.palette = m_palette;
        job.outPositions = positions;
        job.outNormals = normals;
        return job.run();
    }

    std::vector<glm::mat3x4> m_palette;  // per frame, sized at prepare()
};

}  // namespace

std::unique_ptr<SkinningBackend> makeCpuLbsPaletteBackend() {
    return std::make_unique<CpuLbsPaletteBackend>();
}

std::unique_ptr<SkinningBackend> makeCpuLbsGlmScalarBackend() {
    return std::make_unique<CpuLbsGlmScalarBackend>();
}

}  // namespace core
