#pragma once
// What every CPU backend on the bind-position form shares (palette_mesh.h): the method's
// precondition, the form, the per-frame joint data of the backend's method module, the
// output buffers of deformInPlace() and the per-frame argument checks. Backends add only
// their kernel (deform()).

#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "core/simd/aligned_vector.h"
#include "core/simd/vertex_parallel.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning_backend.h"

namespace core {

class PaletteFormBackend : public SkinningBackend {
public:
    using SkinningBackend::deformInPlace;
    using SkinningBackend::skin;

    bool prepare(const Character& character, Report& report) override {
        m_prepared = false;
        if (!info().module->accepts(character, report)) return false;
        std::optional<PaletteMesh> mesh = buildPaletteMesh(character, report);
        if (!mesh) return false;
        m_mesh = std::move(*mesh);
        m_bindPose = character.bindPose;
        const size_t n = static_cast<size_t>(m_mesh.vertexCount);
        m_ownPositions.assign(n, glm::vec3(0.0f));
        m_ownNormals.assign(n, glm::vec3(0.0f));
        m_jointData.assign(jointDataFloats(*info().module, m_mesh.jointCount), 0.0f);
        m_prepared = true;
        return true;
    }

    bool skin(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals,
              NormalLength length) override {
        const size_t n = static_cast<size_t>(m_mesh.vertexCount);
        if (!m_prepared || positions.size() != n || (!normals.empty() && normals.size() != n))
            return false;
        return info().module->computeJointData(m_bindPose, pose, m_jointData) &&
               deform(positions, normals, length);
    }

    bool deformInPlace(const Pose& pose, bool withNormals, NormalLength length) override {
        return skin(pose, m_ownPositions,
                    withNormals ? std::span<glm::vec3>(m_ownNormals) : std::span<glm::vec3>(),
                    length);
    }

    std::size_t bytesPerVertex(bool withNormals) const override {
        return m_mesh.bytesPerVertex(withNormals);
    }

protected:
    // Kernel arguments (simd::PaletteKernelArgs, simd::DqsKernelArgs: the same field names)
    // with this backend's form and the outputs filled in; the joint data are the caller's.
    template <class Args>
    Args formArgs(std::span<glm::vec3> positions, std::span<glm::vec3> normals) const {
        Args args;
        args.layout = m_mesh.layout;
        args.packed = m_mesh.packed.data();
        args.positions = m_mesh.positions.data();
        args.joints = m_mesh.joints.data();
        args.weights = m_mesh.weights.data();
        args.slotCount = m_mesh.slotCount;
        args.outPositions = &positions.data()->x;
        if (!normals.empty()) {
            args.bindNormals = m_mesh.normals.data();
            args.outNormals = &normals.data()->x;
        }
        return args;
    }

    // Runs kernel(args, begin, end) over `vertices` vertices split by `parallel`.
    template <class Args, void (*Kernel)(const Args&, std::size_t, std::size_t)>
    static void runSplit(simd::VertexParallel& parallel, const Args& args, std::size_t vertices) {
        parallel.run(
            vertices,
            [](const void* context, std::size_t begin, std::size_t end) {
                Kernel(*static_cast<const Args*>(context), begin, end);
            },
            &args);
    }

    // Deforms into checked spans (normals empty: positions only) from m_jointData, which
    // holds this frame's joint data; normals of `length` (see SkinningBackend::skin()).
    virtual bool deform(std::span<glm::vec3> positions, std::span<glm::vec3> normals,
                        NormalLength length) = 0;

    bool m_prepared = false;
    PaletteMesh m_mesh;
    Pose m_bindPose;
    simd::AlignedVector<float> m_jointData;  // per frame, sized at prepare() (64-byte aligned)
    simd::AlignedVector<glm::vec3> m_ownPositions;
    simd::AlignedVector<glm::vec3> m_ownNormals;
};

}  // namespace core
