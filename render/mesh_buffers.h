#pragma once
// render::MeshBuffers: a skinned mesh on the GPU. One static interleaved vertex buffer with
// the seed's per-vertex skinning data (4 x (joint, weight, local xyz), uv, bind normal,
// bind position),
// index buffers for the triangles and for the polygon edges (wireframe shows the file's
// quads, not the triangulation), and one streaming buffer for CPU-deformed positions and
// normals (or positions and normals a compute shader writes: gpu-lbs-compute), and one
// buffer of per-vertex scalars (DisplayMode::Scalar), all in one vertex array. Move-only;
// empty state without a context.
//
// Attribute locations are fixed here and in shaders/skinner.vert (keep both in sync).

#include <QString>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>

#include "core/skinned_mesh.h"
#include "render/gl_buffer.h"
#include "render/internal/upload_stamp.h"
#include "render/vertex_array.h"

namespace render {

// Slots per vertex the GPU path carries (the seed format's count).
inline constexpr int kGpuInfluences = 4;

namespace attrib {
inline constexpr unsigned kJoints = 0;         // uvec4
inline constexpr unsigned kWeights = 1;        // vec4
inline constexpr unsigned kLocal0 = 2;         // vec3 x 4: locations 2..5
inline constexpr unsigned kUv = 6;             // vec2
inline constexpr unsigned kBindNormal = 7;     // vec3
inline constexpr unsigned kPosition = 8;       // vec3, streamed (CPU backends) or computed
inline constexpr unsigned kNormal = 9;         // vec3, streamed (CPU backends) or computed
inline constexpr unsigned kBindPosition = 10;  // vec3 (gpu-lbs-palette)
inline constexpr unsigned kScalar = 11;        // float, setScalars() (every skinning path)
}  // namespace attrib

class MeshBuffers {
public:
    // Uploads `mesh` (context current). Meshes with more than kGpuInfluences slots keep
    // their kGpuInfluences largest weights for the overlays (not renormalised). False with
    // *error when no context is current or the mesh is empty.
    bool create(const core::SkinnedMesh& mesh, QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    int vertexCount() const { return m_vertexCount; }
    // Streams CPU-deformed data (vertexCount() entries each) into the stream buffer:
    // orphan + write, same buffer every frame.
    void uploadDeformed(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals);

    // The deformed-vertex buffer behind attributes kPosition / kNormal: vertexCount()
    // positions (3 floats each, tightly packed) then vertexCount() normals. A compute
    // shader may write it as a shader storage buffer instead of uploadDeformed().
    const Buffer& deformedBuffer() const { return m_stream; }

    // The per-vertex scalars behind attribute kScalar (zeros after create()). Uploads
    // `values` unless `version` is non-zero and it, values.data() and the size equal the
    // last upload's (internal::UploadStamp). True when the buffer holds `values`; false, uploading
    // nothing, when values.size() != vertexCount() (empty included).
    bool setScalars(std::span<const float> values, std::uint64_t version);

    // The polygon edges' index buffer (GL_ELEMENT_ARRAY_BUFFER, edgeIndexCount() uint32
    // indices, 2 per edge), for another vertex array drawing the same edges over positions
    // of its own (render::GhostWireframe). Valid while the mesh is created.
    const Buffer& edgeBuffer() const { return m_edges; }
    int edgeIndexCount() const { return m_edgeIndices; }

    void bind() const { m_vao.bind(); }
    // Draw calls; the vertex array must be bound.
    void drawTriangles() const;
    void drawEdges() const;
    void drawPoints() const;  // every vertex once (transform feedback capture)

private:
    bool uploadStatic(const core::SkinnedMesh& mesh);
    void setupAttributes();

    VertexArray m_vao;
    Buffer m_static;
    Buffer m_stream;
    Buffer m_scalars;
    internal::UploadStamp m_scalarStamp;
    Buffer m_triangles;
    Buffer m_edges;
    int m_vertexCount = 0;
    int m_triangleIndices = 0;
    int m_edgeIndices = 0;
};

}  // namespace render
