#pragma once
// render::MatrixPalette: the per-frame skinning matrices of gpu-lbs-palette and
// gpu-lbs-compute as one std140 uniform block ("Palette" in shaders/skinner.vert and
// shaders/skinner.comp):
//     vec4 u_palette[3 * MAX_JOINTS];  joint j: the rows 3j..3j+2 of its 3x4 matrix
// M_j = pose_j * inverse(bind_j) maps a bind-pose position straight to the posed one:
// rotation R_j = R(q_j conj(q_bind_j)), translation t_j = p_j - R_j p_bind_j. Rigid
// joints need no inverse transpose, so the same rows rotate the normals. 3x4 rows take 48
// bytes a joint: the 16 KiB GL 3.3 guarantees hold 341 joints. MAX_JOINTS is the capacity
// (JointBlock::capacityFor()).
//
// Matrix-palette skinning is the form engines use (e.g. Kavan et al., "Skinning with dual
// quaternions", I3D 2007, section 2): it equals the seed formula y = sum w_k (p_jk + q_jk
// x_k) only when every local position x_k is the bind position in joint jk's bind frame,
// i.e. when the character's bind residual is ~0 (core::bindResidual()).

#include <QString>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "core/pose.h"
#include "render/gl_buffer.h"

namespace render {

inline constexpr unsigned kPaletteBlockBinding = 1;

class MatrixPalette {
public:
    // Creates the buffer for `bindPose`'s joints and keeps the bind pose (context
    // current). False with *error when the block would exceed GL_MAX_UNIFORM_BLOCK_SIZE or
    // no context is current.
    bool create(const core::Pose& bindPose, QString* error);
    void release();
    bool isCreated() const { return m_buffer.isCreated(); }
    int capacity() const { return m_capacity; }
    int jointCount() const { return static_cast<int>(m_bindPositions.size()); }

    // Computes M_j for `pose` (jointCount() joints, in double, stored as float) and
    // uploads the rows (orphan + write). Allocates nothing.
    void update(const core::Pose& pose);
    // The rows update() computed last, 3 * capacity() entries (for tests).
    std::span<const glm::vec4> rows() const { return m_rows; }
    // Binds the buffer to kPaletteBlockBinding.
    void bind() const;

private:
    Buffer m_buffer;
    std::vector<glm::vec4> m_rows;  // 3 * capacity, reused every frame
    std::vector<glm::dvec3> m_bindPositions;
    std::vector<glm::dquat> m_bindInverse;  // conj(q_bind_j)
    int m_capacity = 0;
};

}  // namespace render
