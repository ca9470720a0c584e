#include "render/mesh_buffers.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "render/internal/gl.h"

namespace render {
namespace {

// One vertex of the static buffer (104 bytes; layout mirrored by setupAttributes()).
struct GpuVertex {
    std::uint16_t joints[kGpuInfluences];
    float weights[kGpuInfluences];
    float local[kGpuInfluences][3];
    float uv[2];
    float bindNormal[3];
    float bindPosition[3];
};

// The vertex's slotList, the largest weights first when there are more than the GPU carries.
std::array<core::Influence, kGpuInfluences> gpuSlots(std::span<const core::Influence> slotList) {
    std::array<core::Influence, kGpuInfluences> out{};
    if (static_cast<int>(slotList.size()) <= kGpuInfluences) {
        std::copy(slotList.begin(), slotList.end(), out.begin());
        return out;
    }
    std::vector<core::Influence> sorted(slotList.begin(), slotList.end());
    std::stable_sort(
        sorted.begin(), sorted.end(),
        [](const core::Influence& a, const core::Influence& b) { return a.weight > b.weight; });
    std::copy_n(sorted.begin(), kGpuInfluences, out.begin());
    return out;
}

GpuVertex packVertex(const core::SkinnedMesh& mesh, int v) {
    GpuVertex g{};
    const auto slotList = gpuSlots(mesh.influences(v));
    for (int k = 0; k < kGpuInfluences; ++k) {
        const core::Influence& inf = slotList[static_cast<size_t>(k)];
        g.joints[k] = static_cast<std::uint16_t>(inf.joint);
        g.weights[k] = inf.weight;
        for (int c = 0; c < 3; ++c) g.local[k][c] = inf.local[c];
    }
    const glm::vec2 uv = mesh.uvs()[static_cast<size_t>(v)];
    const glm::vec3 n = mesh.normals()[static_cast<size_t>(v)];
    const glm::vec3 p = mesh.positions()[static_cast<size_t>(v)];
    g.uv[0] = uv.x;
    g.uv[1] = uv.y;
    for (int c = 0; c < 3; ++c) g.bindNormal[c] = n[c];
    for (int c = 0; c < 3; ++c) g.bindPosition[c] = p[c];
    return g;
}

// Unique polygon edges (sorted vertex pairs), 2 indices each.
std::vector<std::uint32_t> polygonEdges(const core::SkinnedMesh& mesh) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    const auto idx = mesh.faceIndices();
    const auto offsets = mesh.faceOffsets();
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const std::uint32_t begin = offsets[static_cast<size_t>(f)],
                            end = offsets[static_cast<size_t>(f) + 1];
        for (std::uint32_t i = begin; i < end; ++i) {
            const std::uint32_t a = idx[i], b = idx[i + 1 < end ? i + 1 : begin];
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<std::uint32_t> out;
    out.reserve(edges.size() * 2);
    for (const auto& [a, b] : edges) {
        out.push_back(a);
        out.push_back(b);
    }
    return out;
}

}  // namespace

bool MeshBuffers::create(const core::SkinnedMesh& mesh, QString* error) {
    if (!internal::hasCurrentContext()) {
        if (error) *error = QStringLiteral("render::MeshBuffers: no current OpenGL 3.3 context");
        return false;
    }
    if (mesh.vertexCount() == 0) {
        if (error) *error = QStringLiteral("render::MeshBuffers: the mesh has no vertices");
        return false;
    }
    release();
    m_vao.create();
    m_vao.bind();
    const bool ok = uploadStatic(mesh);
    setupAttributes();
    VertexArray::unbind();
    internal::checkGlError("render::MeshBuffers::create()");
    return ok;
}

bool MeshBuffers::uploadStatic(const core::SkinnedMesh& mesh) {
    m_vertexCount = mesh.vertexCount();
    std::vector<GpuVertex> vertices(static_cast<size_t>(m_vertexCount));
    for (int v = 0; v < m_vertexCount; ++v) vertices[static_cast<size_t>(v)] = packVertex(mesh, v);
    m_static.create(GL_ARRAY_BUFFER);
    m_static.allocate(vertices.data(), vertices.size() * sizeof(GpuVertex), GL_STATIC_DRAW);
    // Positions then normals; sized once, refilled every frame by uploadDeformed().
    m_stream.create(GL_ARRAY_BUFFER);
    m_stream.allocate(nullptr, static_cast<size_t>(m_vertexCount) * 2 * sizeof(glm::vec3),
                      GL_STREAM_DRAW);
    // Zeros until setScalars(): attribute kScalar always reads defined, in-range data.
    const std::vector<float> zeros(static_cast<size_t>(m_vertexCount), 0.0f);
    m_scalars.create(GL_ARRAY_BUFFER);
    m_scalars.allocate(zeros.data(), zeros.size() * sizeof(float), GL_DYNAMIC_DRAW);
    m_scalarStamp.reset();
    // Element buffers bind to the VAO, which is bound by create().
    const auto tris = mesh.triangles();
    m_triangleIndices = static_cast<int>(tris.size());
    m_triangles.create(GL_ELEMENT_ARRAY_BUFFER);
    m_triangles.allocate(tris.data(), tris.size_bytes(), GL_STATIC_DRAW);
    const std::vector<std::uint32_t> edges = polygonEdges(mesh);
    m_edgeIndices = static_cast<int>(edges.size());
    m_edges.create(GL_ELEMENT_ARRAY_BUFFER);
    m_edges.allocate(edges.data(), edges.size() * sizeof(std::uint32_t), GL_STATIC_DRAW);
    m_triangles.bind();  // the VAO's element buffer for drawTriangles()
    return true;
}

void MeshBuffers::setupAttributes() {
    constexpr int stride = sizeof(GpuVertex);
    m_static.bind();
    VertexArray::intAttribute(attrib::kJoints, 4, GL_UNSIGNED_SHORT, stride,
                              offsetof(GpuVertex, joints));
    VertexArray::floatAttribute(attrib::kWeights, 4, GL_FLOAT, stride,
                                offsetof(GpuVertex, weights));
    for (unsigned k = 0; k < kGpuInfluences; ++k)
        VertexArray::floatAttribute(attrib::kLocal0 + k, 3, GL_FLOAT, stride,
                                    offsetof(GpuVertex, local) + k * 3 * sizeof(float));
    VertexArray::floatAttribute(attrib::kUv, 2, GL_FLOAT, stride, offsetof(GpuVertex, uv));
    VertexArray::floatAttribute(attrib::kBindNormal, 3, GL_FLOAT, stride,
                                offsetof(GpuVertex, bindNormal));
    VertexArray::floatAttribute(attrib::kBindPosition, 3, GL_FLOAT, stride,
                                offsetof(GpuVertex, bindPosition));
    m_stream.bind();
    VertexArray::floatAttribute(attrib::kPosition, 3, GL_FLOAT, 0, 0);
    VertexArray::floatAttribute(attrib::kNormal, 3, GL_FLOAT, 0,
                                static_cast<size_t>(m_vertexCount) * sizeof(glm::vec3));
    m_scalars.bind();
    VertexArray::floatAttribute(attrib::kScalar, 1, GL_FLOAT, 0, 0);
}

void MeshBuffers::release() {
    m_vao.release();
    m_static.release();
    m_stream.release();
    m_scalars.release();
    m_scalarStamp.reset();
    m_triangles.release();
    m_edges.release();
    m_vertexCount = m_triangleIndices = m_edgeIndices = 0;
}

void MeshBuffers::uploadDeformed(std::span<const glm::vec3> positions,
                                 std::span<const glm::vec3> normals) {
    const size_t block = static_cast<size_t>(m_vertexCount) * sizeof(glm::vec3);
    m_stream.orphan();
    if (positions.size_bytes() == block) m_stream.write(0, positions.data(), block);
    if (normals.size_bytes() == block) m_stream.write(block, normals.data(), block);
}

bool MeshBuffers::setScalars(std::span<const float> values, std::uint64_t version) {
    if (!isCreated() || values.size() != static_cast<size_t>(m_vertexCount)) return false;
    if (!m_scalarStamp.changed(version, values.data(), values.size())) return true;
    // Orphan + write: a field that changes every frame does not wait for the last draw.
    m_scalars.orphan();
    m_scalars.write(0, values.data(), values.size_bytes());
    return true;
}

void MeshBuffers::drawTriangles() const {
    m_triangles.bind();
    internal::gl()->glDrawElements(GL_TRIANGLES, m_triangleIndices, GL_UNSIGNED_INT, nullptr);
}

void MeshBuffers::drawEdges() const {
    m_edges.bind();
    internal::gl()->glDrawElements(GL_LINES, m_edgeIndices, GL_UNSIGNED_INT, nullptr);
    m_triangles.bind();  // leave the VAO as drawTriangles() expects it
}

void MeshBuffers::drawPoints() const {
    internal::gl()->glDrawArrays(GL_POINTS, 0, m_vertexCount);
}

}  // namespace render
