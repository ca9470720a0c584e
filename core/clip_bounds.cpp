#include "core/clip_bounds.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/assert.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/method_module.h"
#include "core/skinning/seed_form.h"

namespace core {

int visitClipKeys(const Character& character, const Animation& clip,
                  const KeyPositionsVisitor& visit, int maxKeys) {
    SKIN_ASSERT(clip.jointCount() == character.skeleton.jointCount(),
                "core::visitClipKeys(): the clip's joint count is not the character's");
    SKIN_ASSERT(maxKeys >= 2, "core::visitClipKeys(): maxKeys must be at least 2");
    const int n = character.mesh.vertexCount();
    if (n == 0) return 0;
    // The seed formula ignores scale: a clip that scales joints is deformed with the matrix
    // palette, which takes it (when the character has the bind-position form it needs).
    Report report;
    std::unique_ptr<SkinningBackend> cpu;
    if (findScaledJoint(character, clip)) {
        cpu = makeCpuLbsPaletteBackend();
        if (!cpu->prepare(character, report)) cpu.reset();
    }
    if (!cpu) {
        cpu = makeCpuLbsSeedBackend();
        if (!cpu->prepare(character, report)) return 0;
    }
    std::vector<glm::vec3> positions(static_cast<size_t>(n));
    const int frames = clip.frameCount();
    const int samples = std::min(frames, maxKeys);
    int visited = 0;
    for (int s = 0; s < samples; ++s) {
        const int key =
            samples == 1
                ? 0
                : static_cast<int>((static_cast<long long>(s) * (frames - 1)) / (samples - 1));
        if (!cpu->skin(clip.key(key), positions, {})) continue;
        visit(positions);
        ++visited;
    }
    return visited;
}

Bounds clipBounds(const Character& character, const Animation& clip, int maxKeys) {
    Bounds b{character.mesh.boundsMin(), character.mesh.boundsMax()};
    bool first = true;
    visitClipKeys(
        character, clip,
        [&](std::span<const glm::vec3> positions) {
            for (const glm::vec3& p : positions) {
                b.min = first ? p : glm::min(b.min, p);
                b.max = first ? p : glm::max(b.max, p);
                first = false;
            }
        },
        maxKeys);
    return b;
}

}  // namespace core
