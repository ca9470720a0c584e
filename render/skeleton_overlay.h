#pragma once
// render::SkeletonOverlay: bones (parent joint to joint) and joints of a pose drawn over the
// mesh, the selected joint highlighted, visible through the mesh: a faint pass with the
// depth test off, then an opaque pass where the bone is not hidden. Bones are tapered
// octahedra (skeleton_shapes.h: Blender's "octahedral" display), shaded, outlined, sorted
// back to front; joints are round dots on top of them. Nothing of it writes depth. Owns its
// buffer, vertex array and the two programs (bones.vert/.frag, and lines.vert/.frag with
// POINTS). Move-only; empty state without a context.

#include <QString>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <span>
#include <utility>
#include <vector>

#include "core/pose.h"
#include "render/gl_buffer.h"
#include "render/overlay_vertex.h"
#include "render/overlay_view.h"
#include "render/shader_program.h"
#include "render/vertex_array.h"

namespace render {

// Each joint's dot diameter in pixels: 0.6 of the on-screen length of the shortest bone it
// ends (to its parent or a child), between kMinJointDotPx and maxPx, so that finger joints
// do not bury their fingers; maxPx for a joint without bones. positions: world, one per
// joint; parents: -1 for a root; viewport: pixels.
inline constexpr float kMinJointDotPx = 3.0f;
std::vector<float> jointDotSizes(std::span<const glm::vec3> positions, std::span<const int> parents,
                                 const glm::mat4& viewProj, const glm::vec2& viewport, float maxPx);

class SkeletonOverlay {
public:
    // Compiles the programs and sizes the buffer for `parents.size()` joints; no bone is
    // wider than 2 x maxBoneHalfWidth (metres; boneOctahedron()). influencedVertices: per
    // joint, the vertices it weights; bones from a joint that weights none are drawn as thin
    // grey relationship lines (relationshipBones()).
    bool create(std::span<const int> parents, float maxBoneHalfWidth,
                std::span<const int> influencedVertices, QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    // Draws `pose` (parents.size() joints). selected: joint index or -1; its bones (to its
    // parent and its children) and its dot take the highlight colour. jointSizePx: the
    // largest joint diameter in pixels (jointDotSizes(); the selected joint's is 1.6 times
    // it). Leaves blending and face culling off, the depth test GL_LESS.
    void draw(const core::Pose& pose, int selected, const OverlayView& view, float jointSizePx);

private:
    using Vertex = OverlayVertex;
    void fillBones(const core::Pose& pose, int selected, const glm::mat4& viewProj);
    void fillJoints(const core::Pose& pose, int selected, const OverlayView& view,
                    float jointSizePx);
    void drawPass(int pass, const OverlayView& view) const;

    std::vector<int> m_parents;
    float m_maxBoneHalfWidth = 0.0f;
    std::vector<unsigned char> m_relationship;   // per joint: its bone is a relationship line
    std::vector<std::pair<float, int>> m_order;  // bones by depth (reused every frame)
    std::vector<Vertex> m_vertices;              // bones first (24 per non-root joint), then joints
    int m_boneVertices = 0;
    Buffer m_buffer;
    VertexArray m_vao;
    ShaderProgram m_bones;
    ShaderProgram m_points;
};

}  // namespace render
