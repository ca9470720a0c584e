#include "render/skeleton_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>

#include <glm/geometric.hpp>

#include "render/internal/gl.h"
#include "render/skeleton_shapes.h"

namespace render {
namespace {

constexpr float kBone[4] = {0.20f, 0.62f, 1.0f, 1.0f};
constexpr float kRelationship[4] = {0.62f, 0.66f, 0.72f, 0.6f};  // a link, not a bone
constexpr float kJoint[4] = {0.98f, 0.88f, 0.30f, 1.0f};
constexpr float kSelected[4] = {1.0f, 0.36f, 0.12f, 1.0f};

bool buildPrograms(ShaderProgram& bones, ShaderProgram& points, QString* error) {
    ShaderSource bonesVert, bonesFrag, vert, frag;
    if (!loadShaderFile("bones.vert", bonesVert, error) ||
        !loadShaderFile("bones.frag", bonesFrag, error) ||
        !loadShaderFile("lines.vert", vert, error) || !loadShaderFile("lines.frag", frag, error))
        return false;
    ProgramDesc desc;
    desc.vertex = bonesVert;
    desc.fragment = bonesFrag;
    if (!bones.build(desc, error)) return false;
    desc.vertex = vert;
    desc.fragment = frag;
    desc.defines = {"POINTS"};
    return points.build(desc, error);
}
}  // namespace

bool SkeletonOverlay::create(std::span<const int> parents, float maxBoneHalfWidth,
                             std::span<const int> influencedVertices, QString* error) {
    if (!buildPrograms(m_bones, m_points, error)) return false;
    m_parents.assign(parents.begin(), parents.end());
    m_maxBoneHalfWidth = maxBoneHalfWidth;
    m_relationship = relationshipBones(parents, influencedVertices);
    const auto bones = static_cast<size_t>(
        std::count_if(m_parents.begin(), m_parents.end(), [](int p) { return p >= 0; }));
    m_order.reserve(bones);
    m_vertices.assign(bones * kOctahedronVertices + m_parents.size(), Vertex{});
    createOverlayVertexArray(m_buffer, m_vao, m_vertices.size());
    return true;
}

void SkeletonOverlay::release() {
    m_vao.release();
    m_buffer.release();
    m_bones.release();
    m_points.release();
    m_parents.clear();
    m_order.clear();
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

void SkeletonOverlay::fillBones(const core::Pose& pose, int selected, const glm::mat4& viewProj) {
    // Back to front by the depth of each bone's middle: nothing writes depth, so the nearer
    // bone must be drawn last to cover the farther one.
    m_order.clear();
    for (size_t j = 0; j < m_parents.size(); ++j) {
        const int parent = m_parents[j];
        if (parent < 0) continue;
        const glm::vec3 middle = 0.5f * (pose.positions[j] + pose.positions[size_t(parent)]);
        m_order.emplace_back((viewProj * glm::vec4(middle, 1.0f)).w, static_cast<int>(j));
    }
    std::sort(m_order.begin(), m_order.end(), std::greater<>());
    size_t i = 0;
    for (const auto& [depth, joint] : m_order) {
        const int parent = m_parents[size_t(joint)];
        const bool hot = joint == selected || parent == selected;
        const bool link = m_relationship[size_t(joint)] != 0;
        const float* c = hot ? kSelected : link ? kRelationship : kBone;
        const float cap = link ? m_maxBoneHalfWidth * kRelationshipWidthScale : m_maxBoneHalfWidth;
        const Octahedron o =
            boneOctahedron(pose.positions[size_t(parent)], pose.positions[size_t(joint)],
                           pose.orientations[size_t(parent)], cap);
        for (const glm::vec3& p : octahedronTriangles(o))
            m_vertices[i++] = {{p.x, p.y, p.z}, {c[0], c[1], c[2], c[3]}, 0.0f};
    }
    m_boneVertices = static_cast<int>(i);
}

void SkeletonOverlay::fillJoints(const core::Pose& pose, int selected, const OverlayView& view,
                                 float jointSizePx) {
    const std::vector<float> sizes =
        jointDotSizes(pose.positions, m_parents, view.viewProj, view.viewport, jointSizePx);
    size_t i = static_cast<size_t>(m_boneVertices);
    for (size_t j = 0; j < m_parents.size(); ++j) {
        const bool sel = static_cast<int>(j) == selected;
        const float* c = sel ? kSelected : kJoint;
        const glm::vec3 p = pose.positions[j];
        m_vertices[i++] = {
            {p.x, p.y, p.z}, {c[0], c[1], c[2], c[3]}, sel ? jointSizePx * 1.6f : sizes[j]};
    }
    m_buffer.orphan();
    m_buffer.write(0, m_vertices.data(), i * sizeof(Vertex));
}

void SkeletonOverlay::drawPass(int pass, const OverlayView& view) const {
    auto* f = internal::gl();
    // Pass 0: everything, faint, through the mesh. Pass 1: the unoccluded parts, opaque.
    f->glDepthFunc(pass == 0 ? GL_ALWAYS : GL_LEQUAL);
    const float alpha = pass == 0 ? 0.6f : 1.0f;
    if (m_boneVertices > 0) {
        m_bones.bind();
        m_bones.setUniform("u_viewProj", view.viewProj);
        m_bones.setUniform("u_eye", view.eye);
        m_bones.setUniform("u_lightDir", view.lightDir);
        // Through the mesh the faces stay fainter than their outlines: the limbs under a
        // bone still read.
        m_bones.setUniform("u_alpha", alpha);
        m_bones.setUniform("u_fillAlpha", pass == 0 ? 0.5f : 1.0f);
        m_bones.setUniform("u_outlinePx", 0.9f);
        f->glEnable(GL_CULL_FACE);  // the octahedra are closed: their front faces only
        f->glDrawArrays(GL_TRIANGLES, 0, m_boneVertices);
        f->glDisable(GL_CULL_FACE);
    }
    m_points.bind();
    m_points.setUniform("u_viewProj", view.viewProj);
    m_points.setUniform("u_alpha", alpha);
    f->glDrawArrays(GL_POINTS, m_boneVertices, static_cast<int>(m_parents.size()));
}

void SkeletonOverlay::draw(const core::Pose& pose, int selected, const OverlayView& view,
                           float jointSizePx) {
    auto* f = internal::gl();
    if (!f || !isCreated() || pose.jointCount() != static_cast<int>(m_parents.size())) return;
    fillBones(pose, selected, view.viewProj);
    fillJoints(pose, selected, view, jointSizePx);
    m_vao.bind();
    f->glEnable(GL_BLEND);
    // Colour blends, destination alpha stays opaque (see GhostWireframe::draw()).
    f->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    f->glEnable(GL_PROGRAM_POINT_SIZE);
    f->glDepthMask(GL_FALSE);
    f->glCullFace(GL_BACK);
    f->glFrontFace(GL_CCW);
    drawPass(0, view);
    drawPass(1, view);
    f->glDepthMask(GL_TRUE);
    f->glDepthFunc(GL_LESS);
    f->glDisable(GL_BLEND);
    VertexArray::unbind();
    internal::checkGlError("render::SkeletonOverlay::draw()");
}

}  // namespace render
