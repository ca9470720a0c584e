#include "render/matrix_palette.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "render/internal/gl.h"
#include "render/joint_block.h"

namespace render {

bool MatrixPalette::create(const core::Pose& bindPose, QString* error) {
    auto* f = internal::gl();
    if (!f) {
        if (error) *error = QStringLiteral("render::MatrixPalette: no current OpenGL 3.3 context");
        return false;
    }
    const int joints = bindPose.jointCount();
    const int capacity = JointBlock::capacityFor(joints);
    const size_t bytes = static_cast<size_t>(capacity) * 3 * sizeof(glm::vec4);
    GLint maxBlock = 0;
    f->glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &maxBlock);
    if (bytes > static_cast<size_t>(maxBlock)) {
        if (error)
            *error = QStringLiteral("%1 joints need a %2-byte matrix palette; this driver allows %3")
                         .arg(joints).arg(bytes).arg(maxBlock);
        return false;
    }
    m_capacity = capacity;
    m_bindPositions.resize(static_cast<size_t>(joints));
    m_bindInverse.resize(static_cast<size_t>(joints));
    for (size_t j = 0; j < m_bindPositions.size(); ++j) {
        m_bindPositions[j] = glm::dvec3(bindPose.positions[j]);
        m_bindInverse[j] = glm::conjugate(glm::dquat(bindPose.orientations[j]));
    }
    // Unused slots stay the identity's rows: a stray joint index moves nothing.
    m_rows.assign(static_cast<size_t>(capacity) * 3, glm::vec4(0.0f));
    for (size_t j = 0; j < static_cast<size_t>(capacity); ++j)
        for (int r = 0; r < 3; ++r) m_rows[3 * j + static_cast<size_t>(r)][r] = 1.0f;
    m_buffer.create(GL_UNIFORM_BUFFER);
    m_buffer.allocate(m_rows.data(), bytes, GL_DYNAMIC_DRAW);
    return true;
}

void MatrixPalette::release() {
    m_buffer.release();
    m_capacity = 0;
    m_bindPositions.clear();
    m_bindInverse.clear();
}

void MatrixPalette::update(const core::Pose& pose) {
    const size_t n = std::min(static_cast<size_t>(pose.jointCount()), m_bindPositions.size());
    for (size_t j = 0; j < n; ++j) {
        // Double precision: the float rows then carry one rounding each, as the seed's
        // quaternions do.
        const glm::dquat q(pose.orientations[j]);
        const glm::dmat3 rotation = glm::mat3_cast(glm::normalize(q * m_bindInverse[j]));
        const glm::dvec3 t = glm::dvec3(pose.positions[j]) - rotation * m_bindPositions[j];
        for (int r = 0; r < 3; ++r)  // glm is column-major: rotation[c][r] is row r, column c
            m_rows[3 * j + static_cast<size_t>(r)] =
                glm::vec4(glm::dvec4(rotation[0][r], rotation[1][r], rotation[2][r], t[r]));
    }
    m_buffer.orphan();
    m_buffer.write(0, m_rows.data(), m_rows.size() * sizeof(glm::vec4));
}

void MatrixPalette::bind() const {
    internal::gl()->glBindBufferBase(GL_UNIFORM_BUFFER, kPaletteBlockBinding, m_buffer.id());
}

}  // namespace render
