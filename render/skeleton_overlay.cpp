#include "render/skeleton_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>

#include "render/internal/gl.h"

namespace render {
namespace {

constexpr float kBone[4] = {0.20f, 0.62f, 1.0f, 1.0f};
constexpr float kJoint[4] = {0.98f, 0.88f, 0.30f, 1.0f};
constexpr float kSelected[4] = {1.0f, 0.36f, 0.12f, 1.0f};

bool buildPrograms(ShaderProgram& lines, ShaderProgram& points, QString* error) {
    ShaderSource vert, geom, frag;
    if (!loadShaderFile("lines.vert", vert, error) || !loadShaderFile("lines.geom", geom, error) ||
        !loadShaderFile("lines.frag", frag, error))
        return false;
    ProgramDesc desc;
    desc.vertex = vert;
    desc.fragment = frag;
    desc.geometry = geom;
    if (!lines.build(desc, error)) return false;
    desc.geometry.reset();
    desc.defines = {"POINTS"};
    return points.build(desc, error);
}

}  // namespace

bool SkeletonOverlay::create(std::span<const int> parents, QString* error) {
    if (!buildPrograms(m_lines, m_points, error)) return false;
    m_parents.assign(parents.begin(), parents.end());
    m_vertices.assign(m_parents.size() * 3, Vertex{});
    m_buffer.create(GL_ARRAY_BUFFER);
    m_buffer.allocate(nullptr, m_vertices.size() * sizeof(Vertex), GL_STREAM_DRAW);
    m_vao.create();
    m_vao.bind();
    m_buffer.bind();
    VertexArray::floatAttribute(0, 3, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, position));
    VertexArray::floatAttribute(1, 4, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, color));
    VertexArray::floatAttribute(2, 1, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, size));
    VertexArray::unbind();
    return true;
}

void SkeletonOverlay::release() {
    m_vao.release();
    m_buffer.release();
    m_lines.release();
    m_points.release();
    m_parents.clear();
    m_vertices.clear();
}

std::vector<float> jointDotSizes(std::span<const glm::vec3> positions, std::span<const int> parents,
                                 const glm::mat4& viewProj, const glm::vec2& viewport,
                                 float maxPx) {
    const size_t n = std::min(positions.size(), parents.size());
    std::vector<glm::vec2> screen(n);
    std::vector<bool> visible(n);
    for (size_t j = 0; j < n; ++j) {
        const glm::vec4 c = viewProj * glm::vec4(positions[j], 1.0f);
        visible[j] = c.w > 0.0f;
        screen[j] = visible[j] ? glm::vec2(c) / c.w * 0.5f * viewport : glm::vec2(0.0f);
    }
    std::vector<float> shortest(n, std::numeric_limits<float>::infinity());
    for (size_t j = 0; j < n; ++j) {
        const int parent = parents[j];
        if (parent < 0 || static_cast<size_t>(parent) >= n || !visible[j] ||
            !visible[size_t(parent)])
            continue;
        const float length = glm::length(screen[j] - screen[size_t(parent)]);
        shortest[j] = std::min(shortest[j], length);
        shortest[size_t(parent)] = std::min(shortest[size_t(parent)], length);
    }
    std::vector<float> sizes(n, maxPx);
    for (size_t j = 0; j < n; ++j)
        if (std::isfinite(shortest[j]))
            sizes[j] = std::clamp(0.6f * shortest[j], std::min(kMinJointDotPx, maxPx), maxPx);
    return sizes;
}

void SkeletonOverlay::fill(const core::Pose& pose, int selected, const glm::mat4& viewProj,
                           const glm::vec2& viewport, float jointSizePx) {
    const std::vector<float> sizes =
        jointDotSizes(pose.positions, m_parents, viewProj, viewport, jointSizePx);
    auto put = [&](size_t i, int joint, const float* color, float size) {
        Vertex& v = m_vertices[i];
        const glm::vec3 p = pose.positions[static_cast<size_t>(joint)];
        v = {{p.x, p.y, p.z}, {color[0], color[1], color[2], color[3]}, size};
    };
    size_t i = 0;
    for (size_t j = 0; j < m_parents.size(); ++j) {
        const int parent = m_parents[j];
        if (parent < 0) continue;
        // The selected joint's bones (to its parent and its children) take its colour.
        const bool hot = static_cast<int>(j) == selected || parent == selected;
        put(i++, parent, hot ? kSelected : kBone, 0.0f);
        put(i++, static_cast<int>(j), hot ? kSelected : kBone, 0.0f);
    }
    m_boneVertices = static_cast<int>(i);
    for (size_t j = 0; j < m_parents.size(); ++j) {
        const bool sel = static_cast<int>(j) == selected;
        put(i++, static_cast<int>(j), sel ? kSelected : kJoint,
            sel ? jointSizePx * 1.6f : sizes[j]);
    }
    m_buffer.orphan();
    m_buffer.write(0, m_vertices.data(), i * sizeof(Vertex));
}

void SkeletonOverlay::draw(const core::Pose& pose, int selected, const glm::mat4& viewProj,
                           const glm::vec2& viewport, float jointSizePx) {
    auto* f = internal::gl();
    if (!f || !isCreated() || pose.jointCount() != static_cast<int>(m_parents.size())) return;
    fill(pose, selected, viewProj, viewport, jointSizePx);
    m_vao.bind();
    f->glEnable(GL_BLEND);
    f->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    f->glEnable(GL_PROGRAM_POINT_SIZE);
    const int jointCount = static_cast<int>(m_parents.size());
    // Pass 1: everything, faint, through the mesh. Pass 2: the unoccluded parts, opaque.
    for (int pass = 0; pass < 2; ++pass) {
        f->glDepthFunc(pass == 0 ? GL_ALWAYS : GL_LEQUAL);
        const float alpha = pass == 0 ? 0.6f : 1.0f;
        m_lines.bind();
        m_lines.setUniform("u_viewProj", viewProj);
        m_lines.setUniform("u_viewport", viewport);
        m_lines.setUniform("u_width", jointSizePx / 3.0f);
        m_lines.setUniform("u_alpha", alpha);
        if (m_boneVertices > 0) f->glDrawArrays(GL_LINES, 0, m_boneVertices);
        m_points.bind();
        m_points.setUniform("u_viewProj", viewProj);
        m_points.setUniform("u_alpha", alpha);
        f->glDrawArrays(GL_POINTS, m_boneVertices, jointCount);
    }
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_BLEND);
    VertexArray::unbind();
    internal::checkGlError("render::SkeletonOverlay::draw()");
}

}  // namespace render
