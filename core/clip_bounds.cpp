#include "core/clip_bounds.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/assert.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/method_module.h"
#include "core/skinning/seed_form.h"

namespace core {

Bounds clipBounds(const Character& character, const Animation& clip, int maxKeys) {
    SKIN_ASSERT(clip.jointCount() == character.skeleton.jointCount(),
                "core::clipBounds(): the clip's joint count is not the character's");
    SKIN_ASSERT(maxKeys >= 2, "core::clipBounds(): maxKeys must be at least 2");
    Bounds b{character.mesh.boundsMin(), character.mesh.boundsMax()};
    const int n = character.mesh.vertexCount();
    // The seed formula ignores scale: a clip that scales joints is bounded with the matrix
    // palette, which takes it (when the character has the bind-position form it needs).
    Report report;
    std::unique_ptr<SkinningBackend> cpu;
    if (findScaledJoint(character, clip)) {
        cpu = makeCpuLbsPaletteBackend();
        if (!cpu->prepare(character, report)) cpu.reset();
    }
    if (!cpu) {
        cpu = makeCpuLbsSeedBackend();
        if (n == 0 || !cpu->prepare(character, report)) return b;
    }
    std::vector<glm::vec3> positions(static_cast<size_t>(n));
    const int frames = clip.frameCount();
    const int samples = std::min(frames, maxKeys);
    bool first = true;
    for (int s = 0; s < samples; ++s) {
        const int key =
            samples == 1
                ? 0
                : static_cast<int>((static_cast<long long>(s) * (frames - 1)) / (samples - 1));
        if (!cpu->skin(clip.key(key), positions, {})) continue;
        for (const glm::vec3& p : positions) {
            b.min = first ? p : glm::min(b.min, p);
            b.max = first ? p : glm::max(b.max, p);
            first = false;
        }
    }
    return b;
}

}  // namespace core
