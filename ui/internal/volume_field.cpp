#include "ui/internal/volume_field.h"

#include <utility>

namespace ui::internal {

void VolumeField::setCharacter(std::shared_ptr<const core::Character> character) {
    if (character == m_character) return;
    m_character = std::move(character);
    m_meter.reset();  // built on first use: one-rings and blend zones take a moment
    m_logRatio.clear();
    m_dirty = true;
}

std::span<const float> VolumeField::values(std::span<const glm::vec3> deformed,
                                           std::uint64_t version) {
    if (!m_dirty) return m_logRatio;
    m_dirty = false;
    m_version = version;
    const auto count = m_character ? static_cast<std::size_t>(m_character->mesh.vertexCount()) : 0;
    if (!m_character || deformed.size() != count) {
        m_logRatio.clear();
        return m_logRatio;
    }
    if (!m_meter) m_meter = std::make_unique<core::VolumeMeter>(*m_character);
    m_logRatio.resize(count);
    m_meter->measureVertices(deformed, m_logRatio);
    return m_logRatio;
}

}  // namespace ui::internal
