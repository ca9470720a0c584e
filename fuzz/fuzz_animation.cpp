// libFuzzer target for core::io::readAnimation(): any bytes, read as .animation text, first
// with nothing known about the character, then (when accepted) again with its joint count
// and a chain hierarchy, which turns the world keys into local channels on that chain. An
// accepted clip must have sane timing and sample to finite poses at any time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <string_view>
#include <vector>

#include "core/io/animation_io.h"
#include "fuzz/clip_checks.h"

namespace {

// Keys beyond this magnitude may overflow float when a chain rotates them between keys
// (float range, not a reader bug), so finiteness is only demanded below it.
constexpr float kFiniteBound = 1e18f;

bool keysBounded(const core::Animation& clip) {
    for (int f = 0; f < clip.frameCount(); ++f)
        for (const glm::vec3& p : clip.key(f).positions)
            if (!(glm::all(glm::lessThan(glm::abs(p), glm::vec3(kFiniteBound))))) return false;
    return true;
}

void checkClip(const core::Animation& clip) {
    fuzz::checkClipTiming(clip);
    FUZZ_CHECK(clip.isSeedGrid(), "a seed clip is not on its key grid");
    for (int f = 0; f < clip.frameCount(); ++f) {
        const core::Pose key = clip.key(f);
        FUZZ_CHECK(fuzz::finitePose(key) && fuzz::unitOrientations(key), "bad key pose");
    }
    fuzz::sampleEverywhere(clip, keysBounded(clip));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    core::Report report;
    const auto clip = core::io::readAnimation(text, "fuzz.animation", "fuzz", 0, report);
    FUZZ_CHECK(clip.has_value() != report.hasErrors(), "result and report disagree");
    if (!clip) return 0;
    checkClip(*clip);

    // The same text for a character of that joint count, joints chained 0 <- 1 <- 2 ...
    std::vector<int> parents(size_t(clip->jointCount()));
    std::iota(parents.begin(), parents.end(), -1);
    core::Report again;
    const auto chained =
        core::io::readAnimation(text, "fuzz.animation", "fuzz", clip->jointCount(), again, parents);
    FUZZ_CHECK(chained.has_value(), "accepted without a character, refused with its joint count");
    FUZZ_CHECK(chained->frameCount() == clip->frameCount(), "frame count changed");
    checkClip(*chained);
    return 0;
}
