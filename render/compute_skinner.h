#pragma once
// render::ComputeSkinner: the pass of the compute backends (render/gpu_methods.h).
// shaders/skinner.comp reads the bind positions, normals, joints and weights from a shader
// storage buffer this class owns, the method's per-joint data from a JointBlock bound at
// kJointBlockBinding, runs the method of shaders/skinning.glsl and writes the deformed
// positions and normals into a caller's buffer laid out like MeshBuffers::deformedBuffer()
// (vertexCount positions, then vertexCount normals, 3 floats each), which the draw then
// reads as vertex attributes: no CPU round trip.
//
// Needs a current OpenGL 4.3 context (compute shaders, shader storage buffers). Move-only
// through its members; the default-constructed one is empty and needs no context.

#include <QtGui/qopengl.h>
#include <QString>

#include "core/skinned_mesh.h"
#include "render/gl_buffer.h"
#include "render/shader_program.h"

namespace render {

class ComputeSkinner {
public:
    // Invocations per work group (LOCAL_SIZE in the shader).
    static constexpr int kLocalSize = 64;

    // Uploads `mesh` (its kGpuInfluences largest slots, like MeshBuffers) and builds the
    // compute program with `methodDefines` (the method's #define plus JointBlock::defines()).
    // False with *error ("needs OpenGL 4.3 compute shaders; this context is 3.3", a compile
    // log, ...).
    bool create(const core::SkinnedMesh& mesh, const QStringList& methodDefines, QString* error);
    void release();
    bool isCreated() const { return m_input.isCreated() && m_program.isLinked(); }
    int vertexCount() const { return m_vertexCount; }

    // Deforms every vertex into `output` (at least 6 * vertexCount() floats; positions only
    // when withNormals is false) with the joint data bound at kJointBlockBinding, then
    // issues glMemoryBarrier(barriers): GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT before a draw
    // reads it, GL_BUFFER_UPDATE_BARRIER_BIT before reading it back. Returns immediately
    // (the GPU runs asynchronously). False when not created or no 4.3 context is current.
    bool dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const;

private:
    Buffer m_input;
    ShaderProgram m_program;
    int m_vertexCountLocation = -1;
    int m_withNormalsLocation = -1;
    int m_vertexCount = 0;
};

}  // namespace render
