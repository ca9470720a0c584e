#pragma once
// render::JointBlock: a skinning method's per-joint data on the GPU, as one std140 uniform
// block ("Joints" in shaders/skinning.glsl):
//     vec4 u_joints[JOINT_VEC4S * MAX_JOINTS];
// JOINT_VEC4S = the module's floatsPerJoint / 4. update() copies the module's array
// (core::MethodModule::computeJointData) into it as it is: the core layouts are vec4-aligned,
// so std140 packing is a plain copy, never a rebuild. One glBufferSubData per frame, and
// what GL 3.3 guarantees (16 KiB: 256 joints of 64-byte matrices). MAX_JOINTS is the joint
// count rounded up to a multiple of 64; the slots past the joint count stay zero, so a stray
// index on a zero-weight slot adds nothing.

#include <QString>
#include <QStringList>
#include <span>

#include "render/gl_buffer.h"

namespace render {

inline constexpr unsigned kJointBlockBinding = 0;

class JointBlock {
public:
    // Capacity used for `jointCount` joints (a multiple of 64, >= 64).
    static int capacityFor(int jointCount);

    // Creates the zeroed buffer for `jointCount` joints of `floatsPerJoint` floats (a
    // multiple of 4) with the context current. False with *error when the block would exceed
    // GL_MAX_UNIFORM_BLOCK_SIZE or no context is current.
    bool create(int jointCount, int floatsPerJoint, QString* error);
    void release();
    bool isCreated() const { return m_buffer.isCreated(); }
    int capacity() const { return m_capacity; }
    // {"MAX_JOINTS <capacity>", "JOINT_VEC4S <floatsPerJoint / 4>"}: what the shaders need.
    QStringList defines() const;

    // Uploads `jointData` (jointCount * floatsPerJoint floats) at the start of the block.
    // False, uploading nothing, for another size. Allocates nothing.
    bool update(std::span<const float> jointData);
    // Binds the buffer to kJointBlockBinding.
    void bind() const;

private:
    Buffer m_buffer;
    int m_capacity = 0;
    int m_jointCount = 0;
    int m_floatsPerJoint = 0;
};

}  // namespace render
