#include "render/joint_block.h"

#include <algorithm>
#include <vector>

#include "render/internal/gl.h"

namespace render {

int JointBlock::capacityFor(int jointCount) {
    return std::max(64, (jointCount + 63) / 64 * 64);
}

bool JointBlock::create(int jointCount, int floatsPerJoint, QString* error) {
    release();
    auto* f = internal::gl();
    if (!f) {
        if (error) *error = QStringLiteral("render::JointBlock: no current OpenGL 3.3 context");
        return false;
    }
    const int capacity = capacityFor(jointCount);
    const size_t floats = static_cast<size_t>(capacity) * static_cast<size_t>(floatsPerJoint);
    GLint maxBlock = 0;
    f->glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &maxBlock);
    if (floats * sizeof(float) > static_cast<size_t>(maxBlock)) {
        if (error)
            *error = QStringLiteral("%1 joints need a %2-byte uniform block; this driver allows %3")
                         .arg(jointCount)
                         .arg(floats * sizeof(float))
                         .arg(maxBlock);
        return false;
    }
    m_capacity = capacity;
    m_jointCount = jointCount;
    m_floatsPerJoint = floatsPerJoint;
    const std::vector<float> zeros(floats, 0.0f);
    m_buffer.create(GL_UNIFORM_BUFFER);
    m_buffer.allocate(zeros.data(), floats * sizeof(float), GL_DYNAMIC_DRAW);
    return true;
}

void JointBlock::release() {
    m_buffer.release();
    m_capacity = m_jointCount = m_floatsPerJoint = 0;
}

QStringList JointBlock::defines() const {
    return {QStringLiteral("MAX_JOINTS %1").arg(m_capacity),
            QStringLiteral("JOINT_VEC4S %1").arg(m_floatsPerJoint / 4)};
}

bool JointBlock::update(std::span<const float> jointData) {
    if (!isCreated() || jointData.size() != static_cast<size_t>(m_jointCount) *
                                                static_cast<size_t>(m_floatsPerJoint))
        return false;
    m_buffer.write(0, jointData.data(), jointData.size_bytes());
    return true;
}

void JointBlock::bind() const {
    internal::gl()->glBindBufferBase(GL_UNIFORM_BUFFER, kJointBlockBinding, m_buffer.id());
}

}  // namespace render
