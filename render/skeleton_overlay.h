#pragma once
// render::SkeletonOverlay: bones (joint to parent) and joints of a pose drawn over the
// mesh, the selected joint highlighted, visible through the mesh: a faint pass with the
// depth test off, then an opaque pass where the bone is not hidden. Owns its buffer, vertex
// array and the two programs (lines.vert/.geom/.frag and the POINTS variant). Move-only;
// empty state without a context.

#include <QString>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <span>
#include <vector>

#include "core/pose.h"
#include "render/gl_buffer.h"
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
    // Compiles the programs and sizes the buffer for `parents.size()` joints.
    bool create(std::span<const int> parents, QString* error);
    void release();
    bool isCreated() const { return m_vao.isCreated(); }

    // Draws `pose` (parents.size() joints). selected: joint index or -1. jointSizePx: the
    // largest joint diameter in pixels (jointDotSizes(); the selected joint's is 1.6 times
    // it); bones are a third of it wide.
    void draw(const core::Pose& pose, int selected, const glm::mat4& viewProj,
              const glm::vec2& viewport, float jointSizePx);

private:
    struct Vertex {
        float position[3];
        float color[4];
        float size;
    };
    void fill(const core::Pose& pose, int selected, const glm::mat4& viewProj,
              const glm::vec2& viewport, float jointSizePx);

    std::vector<int> m_parents;
    std::vector<Vertex> m_vertices;  // bones first (2 per non-root joint), then joints
    int m_boneVertices = 0;
    Buffer m_buffer;
    VertexArray m_vao;
    ShaderProgram m_lines;
    ShaderProgram m_points;
};

}  // namespace render
