#pragma once
// The volume change heatmap's values for the Comparison: core::VolumeMeter built once per
// character (on first use), measureVertices() of the deformed positions it is given,
// recomputed only after invalidate().

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/analysis/volume_change.h"
#include "core/character.h"

namespace ui::internal {

class VolumeField {
public:
    // Drops the meter and the values when `character` differs from the last one.
    void setCharacter(std::shared_ptr<const core::Character> character);
    // The values are stale: the next values() measures again.
    void invalidate() { m_dirty = true; }
    bool isDirty() const { return m_dirty; }
    // log2 ring area ratios of `deformed` (the character's vertex count; else, or without a
    // character, empty), measured when stale; `version` is then taken for them.
    std::span<const float> values(std::span<const glm::vec3> deformed, std::uint64_t version);
    std::uint64_t version() const { return m_version; }

private:
    std::shared_ptr<const core::Character> m_character;
    std::unique_ptr<core::VolumeMeter> m_meter;
    std::vector<float> m_logRatio;
    std::uint64_t m_version = 0;
    bool m_dirty = true;
};

}  // namespace ui::internal
