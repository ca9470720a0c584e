#include "render/axis_gizmo.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <span>

#include "render/internal/gl.h"

namespace render {
namespace {

constexpr float kAxisColors[3][4] = {
    {0.96f, 0.30f, 0.33f, 1.0f}, {0.47f, 0.84f, 0.25f, 1.0f}, {0.26f, 0.55f, 1.0f, 1.0f}};
constexpr float kLetterColor[4] = {0.08f, 0.08f, 0.09f, 1.0f};
constexpr float kReach = 0.6f;             // tip centre, fraction of the half side
constexpr float kTipFraction = 0.2f;       // tip disc diameter, fraction of the side
constexpr float kLetterFraction = 0.045f;  // letter half height, fraction of the side
constexpr int kVertexCount = 3 * 3 + 4 + 6 + 6;

// The letters as strokes in [-1, 1]^2 (pairs of points, GL_LINES).
constexpr float kX[] = {-1, -1, 1, 1, -1, 1, 1, -1};
constexpr float kY[] = {-1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 0, -1};
constexpr float kZ[] = {-1, 1, 1, 1, 1, 1, -1, -1, -1, -1, 1, -1};
const std::span<const float> kLetters[3] = {kX, kY, kZ};

}  // namespace

std::array<glm::vec3, 3> gizmoAxisDirections(const glm::mat4& view) {
    // The view matrix takes world directions into eye space: x right, y up, +z at the viewer.
    const glm::mat3 rotation(view);
    return {glm::normalize(rotation[0]), glm::normalize(rotation[1]), glm::normalize(rotation[2])};
}

GizmoRect axisGizmoRect(int width, int height) {
    GizmoRect r;
    const int wanted = std::clamp(static_cast<int>(std::lround(0.12 * height)), 64, 120);
    r.side = std::max(1, std::min({wanted, width, height}));
    r.x = r.y = r.side / 12;
    return r;
}

bool AxisGizmo::create(QString* error) {
    ShaderSource vert, geom, frag;
    if (!loadShaderFile("lines.vert", vert, error) || !loadShaderFile("lines.geom", geom, error) ||
        !loadShaderFile("lines.frag", frag, error))
        return false;
    ProgramDesc desc;
    desc.vertex = vert;
    desc.fragment = frag;
    desc.geometry = geom;
    if (!m_lines.build(desc, error)) return false;
    desc.geometry.reset();
    desc.defines = {"POINTS"};
    if (!m_points.build(desc, error)) return false;
    m_vertices.assign(kVertexCount, Vertex{});
    createOverlayVertexArray(m_buffer, m_vao, m_vertices.size());
    return true;
}

void AxisGizmo::release() {
    m_vao.release();
    m_buffer.release();
    m_lines.release();
    m_points.release();
    m_vertices.clear();
}

void AxisGizmo::fill(const glm::mat4& view, float side) {
    const std::array<glm::vec3, 3> dirs = gizmoAxisDirections(view);
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return dirs[a].z < dirs[b].z; });
    // Letters keep their pixel proportions: half height in the square's [-1, 1] units.
    const float h = 2.0f * kLetterFraction, w = 0.72f * h;
    size_t i = 0;
    for (size_t k = 0; k < 3; ++k) {
        const int axis = order[k];
        const float* c = kAxisColors[axis];
        const glm::vec2 tip = glm::vec2(dirs[size_t(axis)]) * kReach;
        AxisRange& range = m_ranges[k];
        range.line = static_cast<int>(i);
        m_vertices[i++] = {{0, 0, 0}, {c[0], c[1], c[2], c[3]}, 0};
        m_vertices[i++] = {{tip.x, tip.y, 0}, {c[0], c[1], c[2], c[3]}, 0};
        range.tip = static_cast<int>(i);
        m_vertices[i++] = {{tip.x, tip.y, 0}, {c[0], c[1], c[2], c[3]}, kTipFraction * side};
        range.letter = static_cast<int>(i);
        const std::span<const float> strokes = kLetters[axis];
        range.letterCount = static_cast<int>(strokes.size() / 2);
        const float* d = kLetterColor;
        for (size_t s = 0; s + 1 < strokes.size(); s += 2)
            m_vertices[i++] = {{tip.x + strokes[s] * w, tip.y + strokes[s + 1] * h, 0},
                               {d[0], d[1], d[2], d[3]},
                               0};
    }
    m_buffer.orphan();
    m_buffer.write(0, m_vertices.data(), i * sizeof(Vertex));
}

void AxisGizmo::draw(const glm::mat4& view, int width, int height) {
    auto* f = internal::gl();
    if (!f || !isCreated()) return;
    const GizmoRect rect = axisGizmoRect(width, height);
    const auto side = static_cast<float>(rect.side);
    fill(view, side);
    f->glViewport(rect.x, rect.y, rect.side, rect.side);
    f->glDisable(GL_DEPTH_TEST);
    f->glEnable(GL_BLEND);
    // Colour blends, destination alpha stays opaque (see GhostWireframe::draw()).
    f->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    f->glEnable(GL_PROGRAM_POINT_SIZE);
    m_vao.bind();
    const glm::mat4 identity(1.0f);
    for (const AxisRange& range : m_ranges) {
        m_lines.bind();
        m_lines.setUniform("u_viewProj", identity);
        m_lines.setUniform("u_viewport", glm::vec2(side));
        m_lines.setUniform("u_alpha", 1.0f);
        m_lines.setUniform("u_width", std::max(2.0f, side / 45.0f));
        f->glDrawArrays(GL_LINES, range.line, 2);
        m_points.bind();
        m_points.setUniform("u_viewProj", identity);
        m_points.setUniform("u_alpha", 1.0f);
        f->glDrawArrays(GL_POINTS, range.tip, 1);
        m_lines.bind();
        m_lines.setUniform("u_width", std::max(1.6f, side / 60.0f));
        f->glDrawArrays(GL_LINES, range.letter, range.letterCount);
    }
    VertexArray::unbind();
    f->glDisable(GL_BLEND);
    f->glViewport(0, 0, width, height);
    internal::checkGlError("render::AxisGizmo::draw()");
}

}  // namespace render
