#pragma once
// render::GpuDeformer: the GPU side of one GPU skinning backend, shared by the backends'
// core::SkinningBackend face (gpu_backends.cpp) and by render::Renderer, so that what is
// drawn and what is read back come from the same code:
//
//   Seed     gpu-lbs-seed     JointBlock, skinner.vert GPU_SKINNING (the seed formula)
//   Palette  gpu-lbs-palette  MatrixPalette, skinner.vert PALETTE_SKINNING
//   Compute  gpu-lbs-compute  MatrixPalette + ComputeSkinner (skinner.comp) writing the
//                             mesh's deformed-vertex buffer; drawn by the Streamed variant
//                             after a GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT barrier
//
// Per frame: update(pose) (CPU part: joint data + one buffer upload), then either draw
// with skinnerSkinning() after bindBlocks(), or (Compute) dispatch() first. Needs a
// current context for everything but the checks; empty state without one.

#include <QString>
#include <QtGui/qopengl.h>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "core/character.h"
#include "core/pose.h"
#include "render/compute_skinner.h"
#include "render/joint_block.h"
#include "render/matrix_palette.h"
#include "render/skinner_program.h"

namespace render {

enum class GpuMethod { Seed, Palette, Compute };

// The method of GPU backend `backendName` ("gpu-lbs-palette" -> Palette); nullopt for
// CPU or unknown backends.
std::optional<GpuMethod> gpuMethodOf(std::string_view backendName);
// "gpu-lbs-seed", "gpu-lbs-palette", "gpu-lbs-compute".
const char* backendNameOf(GpuMethod method);

// Largest core::bindResidual() the matrix methods accept for `character`: 1e-6 x its size
// (1 µm on a 1 m model). Above it, local positions and bind pose disagree and
// pose * inverse(bind) would deform another mesh than the seed formula does.
float maxPaletteResidual(const core::Character& character);

// Whether `method` can deform `character` in the current context, without creating
// anything: at most kGpuInfluences influences per vertex; Palette / Compute: bind
// residual within maxPaletteResidual(); Compute: an OpenGL 4.3 context. False with
// *error saying which and the numbers. `residual`, when given, is core::bindResidual()
// already computed (it skins the whole mesh once).
bool checkGpuMethod(GpuMethod method, const core::Character& character, QString* error,
                    std::optional<float> residual = std::nullopt);

class GpuDeformer {
public:
    // checkGpuMethod() then the GL objects of `method` for `character` (context current).
    // False with *error; the deformer is then empty.
    bool create(GpuMethod method, const core::Character& character, QString* error);
    void release();
    bool isCreated() const { return m_jointCount > 0; }
    GpuMethod method() const { return m_method; }
    int jointCount() const { return m_jointCount; }

    // The skinner variant's skinning and MAX_JOINTS that draw this method's output.
    ShaderSkinning skinnerSkinning() const;
    int maxJoints() const;

    // The CPU part of a frame: normal rotations + joint block (Seed) or the matrices
    // (Palette, Compute), uploaded. False when the pose has the wrong joint count.
    // Allocates nothing.
    bool update(const core::Pose& pose);
    // Binds the uniform block the skinner variant (or the compute shader) reads.
    void bindBlocks() const;
    // Compute only: deforms into `output` (MeshBuffers::deformedBuffer() or one laid out
    // like it) and issues glMemoryBarrier(barriers) (ComputeSkinner::dispatch()). True
    // without doing anything for Seed / Palette.
    bool dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const;

private:
    GpuMethod m_method = GpuMethod::Seed;
    int m_jointCount = 0;
    JointBlock m_joints;
    MatrixPalette m_palette;
    ComputeSkinner m_compute;
    std::vector<glm::quat> m_bindOrientations;
    std::vector<glm::quat> m_normalRotations;  // per frame, sized at create()
};

}  // namespace render
