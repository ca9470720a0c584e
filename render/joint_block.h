#pragma once
// render::JointBlock: the per-frame joint data of the GPU skinner as one std140 uniform
// block (shaders/skinner.vert, block "Joints"):
//     vec4 u_jointPos[MAX_JOINTS];   xyz = posed world position p_j
//     vec4 u_jointRot[MAX_JOINTS];   posed world orientation q_j (x, y, z, w)
//     vec4 u_normalRot[MAX_JOINTS];  q_j * conj(q_bind_j), rotates bind normals
// A uniform block is one glBufferSubData per frame instead of three glUniform4fv calls, and
// it is what GL 3.3 guarantees (16 KiB: 341 joints). MAX_JOINTS is the capacity rounded up
// to a multiple of 64, passed to the shader as a #define.

#include <QString>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "core/pose.h"
#include "render/gl_buffer.h"

namespace render {

inline constexpr unsigned kJointBlockBinding = 0;

class JointBlock {
public:
    // Capacity used for `jointCount` joints (a multiple of 64, >= 64).
    static int capacityFor(int jointCount);

    // Creates the buffer for `jointCount` joints (context current). False with *error when
    // the block would exceed GL_MAX_UNIFORM_BLOCK_SIZE.
    bool create(int jointCount, QString* error);
    void release();
    bool isCreated() const { return m_buffer.isCreated(); }
    int capacity() const { return m_capacity; }
    // "MAX_JOINTS <capacity>", the define the skinner must be compiled with.
    QString define() const;

    // Writes the pose and the normal rotations (both jointCount entries) and uploads them.
    // Allocates nothing.
    void update(const core::Pose& pose, std::span<const glm::quat> normalRotations);
    // Binds the buffer to kJointBlockBinding.
    void bind() const;

private:
    Buffer m_buffer;
    std::vector<glm::vec4> m_data;  // 3 * capacity, reused every frame
    int m_capacity = 0;
    int m_jointCount = 0;
};

}  // namespace render
