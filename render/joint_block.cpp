#include "render/joint_block.h"

#include <algorithm>

#include "render/internal/gl.h"

namespace render {

int JointBlock::capacityFor(int jointCount) { return std::max(64, (jointCount + 63) / 64 * 64); }

bool JointBlock::create(int jointCount, QString* error) {
    auto* f = internal::gl();
    if (!f) {
        if (error) *error = QStringLiteral("render::JointBlock: no current OpenGL 3.3 context");
        return false;
    }
    const int capacity = capacityFor(jointCount);
    const size_t bytes = static_cast<size_t>(capacity) * 3 * sizeof(glm::vec4);
    GLint maxBlock = 0;
    f->glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &maxBlock);
    if (bytes > static_cast<size_t>(maxBlock)) {
        if (error)
            *error = QStringLiteral("%1 joints need a %2-byte uniform block; this driver allows %3")
                         .arg(jointCount).arg(bytes).arg(maxBlock);
        return false;
    }
    m_capacity = capacity;
    m_jointCount = jointCount;
    m_data.assign(static_cast<size_t>(capacity) * 3, glm::vec4(0.0f));
    m_buffer.create(GL_UNIFORM_BUFFER);
    m_buffer.allocate(m_data.data(), bytes, GL_DYNAMIC_DRAW);
    return true;
}

void JointBlock::release() {
    m_buffer.release();
    m_capacity = m_jointCount = 0;
}

QString JointBlock::define() const { return QStringLiteral("MAX_JOINTS %1").arg(m_capacity); }

void JointBlock::update(const core::Pose& pose, std::span<const glm::quat> normalRotations) {
    const size_t cap = static_cast<size_t>(m_capacity);
    const size_t n = std::min(static_cast<size_t>(pose.jointCount()), cap);
    for (size_t j = 0; j < n; ++j) {
        const glm::quat& q = pose.orientations[j];
        m_data[j] = glm::vec4(pose.positions[j], 1.0f);
        m_data[cap + j] = glm::vec4(q.x, q.y, q.z, q.w);
        const glm::quat d = j < normalRotations.size() ? normalRotations[j] : glm::quat(1, 0, 0, 0);
        m_data[2 * cap + j] = glm::vec4(d.x, d.y, d.z, d.w);
    }
    m_buffer.orphan();
    m_buffer.write(0, m_data.data(), m_data.size() * sizeof(glm::vec4));
}

void JointBlock::bind() const {
    internal::gl()->glBindBufferBase(GL_UNIFORM_BUFFER, kJointBlockBinding, m_buffer.id());
}

}  // namespace render
