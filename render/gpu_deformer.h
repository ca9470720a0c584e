#pragma once
// render::GpuDeformer: the GPU side of one GPU skinning backend (a row of
// render/gpu_methods.h), shared by the backend's core::SkinningBackend face
// (gpu_backends.cpp) and by render::Renderer, so that what is drawn and what is read back
// come from the same code. It holds the row's method module, the bind pose, the per-joint
// data of the current frame and the JointBlock they are uploaded to; for a Compute row also
// the ComputeSkinner that writes the mesh's deformed-vertex buffer (drawn by the streamed
// variant after a GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT barrier).
//
// Per frame: update(pose) (the module's computeJointData + one buffer upload), then either
// draw with shaderDefines() after bindBlocks(), or (Compute) dispatch() first. Needs a
// current context for everything but checkGpuMethod(); empty state without one.

#include <QtGui/qopengl.h>
#include <QString>
#include <QStringList>
#include <vector>

#include "core/character.h"
#include "core/pose.h"
#include "render/compute_skinner.h"
#include "render/gpu_methods.h"
#include "render/joint_block.h"

namespace render {

// Whether `row` can deform `character` in the current context, without creating anything:
// a current context of the row's OpenGL version, at most kGpuInfluences influences per
// vertex, and the method module's own precondition (its accepts(): the bind residual for
// the palette and dual quaternion methods). False with *error saying which and the numbers.
bool checkGpuMethod(const GpuMethodRow& row, const core::Character& character, QString* error);

class GpuDeformer {
public:
    // checkGpuMethod() then the GL objects of `row` for `character` (context current).
    // False with *error; the deformer is then empty. `row` must outlive the deformer (the
    // rows of gpuMethodRows() do).
    bool create(const GpuMethodRow& row, const core::Character& character, QString* error);
    void release();
    bool isCreated() const { return m_row != nullptr; }
    const GpuMethodRow* row() const { return m_row; }
    int jointCount() const { return m_bindPose.jointCount(); }

    // The skinner variant's skinning defines that draw this method's output: the method's
    // define and the block's size for a vertex-shader row, empty (streamed attributes) for a
    // compute row.
    QStringList shaderDefines() const;

    // The CPU part of a frame: the module's per-joint data for `pose`, uploaded. False when
    // the pose has the wrong joint count. Allocates nothing.
    bool update(const core::Pose& pose);
    // Binds the uniform block the skinner variant (or the compute shader) reads.
    void bindBlocks() const;
    // Compute rows only: deforms into `output` (MeshBuffers::deformedBuffer() or one laid
    // out like it) and issues glMemoryBarrier(barriers) (ComputeSkinner::dispatch()). True
    // without doing anything for vertex-shader rows.
    bool dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const;

private:
    const GpuMethodRow* m_row = nullptr;
    core::Pose m_bindPose;
    std::vector<float> m_jointData;  // per frame, sized at create()
    JointBlock m_block;
    ComputeSkinner m_compute;
};

}  // namespace render
