#pragma once
// Invariants of any clip a builder or reader accepted, shared by fuzz_animation and
// fuzz_build_clip: key times, durations, and sample() at awkward times in every mode.

#include <cmath>
#include <limits>

#include "core/animation.h"
#include "core/sampling.h"
#include "fuzz/fuzz_checks.h"

namespace fuzz {

inline void checkClipTiming(const core::Animation& clip) {
    FUZZ_CHECK(clip.frameCount() >= 1 && clip.jointCount() >= 1, "an empty clip was accepted");
    FUZZ_CHECK(std::isfinite(clip.keyRate()) && clip.keyRate() > 0.0f, "key rate");
    const auto times = clip.keyTimes();
    FUZZ_CHECK(times.front() == 0.0, "the first key is not at 0");
    for (size_t k = 1; k < times.size(); ++k)
        FUZZ_CHECK(std::isfinite(times[k]) && times[k] > times[k - 1], "key times not increasing");
    for (bool looping : {true, false}) {
        const double d = clip.duration(looping);
        FUZZ_CHECK(std::isfinite(d) && d >= 0.0, "duration not finite and >= 0");
    }
    FUZZ_CHECK(clip.duration(false) + 1e-9 >= times.back(), "once duration ends before a key");
}

// Times a player or a script can ask for: keys, between keys, both ends, past them,
// negative, huge and non-finite (which sample() treats as 0).
inline void sampleEverywhere(const core::Animation& clip, bool expectFinite) {
    const double inf = std::numeric_limits<double>::infinity();
    const double d = clip.duration(true);
    const double times[] = {
        0.0,       0.37 * d, 0.5 * d, d,    d * 1.0001,
        -0.25 * d, 1e-300,   1e9,     -1e9, 1e25,
        1e308,     -1e308,   inf,     -inf, std::numeric_limits<double>::quiet_NaN()};
    core::Pose pose;
    for (auto space : {core::InterpolationSpace::Local, core::InterpolationSpace::World})
        for (auto interp : {core::Interpolation::Slerp, core::Interpolation::Nearest})
            for (bool looping : {true, false})
                for (double t : times) {
                    core::sample(clip, t, {looping, interp, space}, pose);
                    FUZZ_CHECK(pose.jointCount() == clip.jointCount(), "sampled pose size");
                    if (expectFinite) FUZZ_CHECK(finitePose(pose), "non-finite sampled pose");
                    const auto at = core::clipKeyIntervalAt(clip, t, looping);
                    FUZZ_CHECK(at.current >= 0 && at.current < clip.frameCount() && at.next >= 0 &&
                                   at.next < clip.frameCount() && at.ratio >= 0.0f &&
                                   at.ratio < 1.0f,
                               "key interval out of range");
                }
    // A few keys (not all: a long clip would make every input slow).
    for (int f : {0, clip.frameCount() / 2, clip.frameCount() - 1}) {
        core::sampleAtKey(clip, f, pose);
        if (expectFinite) FUZZ_CHECK(finitePose(pose), "non-finite key pose");
    }
}

}  // namespace fuzz
