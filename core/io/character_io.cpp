#include "core/io/character_io.h"

#include <set>

#include "core/assert.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"
#include "core/io/skeleton_io.h"

namespace core::io {

std::string clipFileStem(const std::string& clipName) {
    std::string stem = clipName;
    for (char& c : stem) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
        if (!keep) c = '_';
    }
    return stem.empty() || stem == "." || stem == ".." ? "clip" : stem;
}

bool writeSeedCharacter(const std::filesystem::path& meshPath, const Character& character,
                        std::span<const Animation> clips, Report& report,
                        std::vector<std::filesystem::path>* written) {
    auto note = [&](const std::filesystem::path& p) {
        if (written) written->push_back(p);
    };
    if (!writeBasemeshFile(meshPath, character.mesh, report)) return false;
    note(meshPath);
    const std::filesystem::path skeletonPath = skeletonPathFor(meshPath);
    if (!writeSkeletonFile(skeletonPath, character.skeleton, &character.bindPose, report))
        return false;
    note(skeletonPath);
    std::set<std::string> used;
    for (const Animation& clip : clips) {
        SKIN_ASSERT(
            clip.jointCount() == character.skeleton.jointCount(),
            "core::io::writeSeedCharacter(): clip joint count differs from the character's");
        const std::string base = clipFileStem(clip.name());
        std::string stem = base;
        for (int n = 2; used.count(stem); ++n) stem = base + "_" + std::to_string(n);
        used.insert(stem);
        const std::filesystem::path clipPath = meshPath.parent_path() / (stem + ".animation");
        if (!writeAnimationFile(clipPath, clip, report)) return false;
        note(clipPath);
    }
    return true;
}

}  // namespace core::io
