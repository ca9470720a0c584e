#pragma once
// Reader and writer of the seed animation format ".animation": the frame count first
// (optionally followed by the joint count and the key rate), then for each frame one line
// per joint `px py pz qx qy qz qw`. See docs/formats.md.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/animation.h"
#include "core/report.h"

namespace core::io {

// Parses a whole .animation text. `name` becomes the clip's name. `jointCount` is the
// character's joint count when known: without a joint count in the header it decides how
// lines split into frames, with one it must match (else a clear error). 0 = not known, in
// which case the header's joint count is used, or lines / frames when it has none.
// `parents` (the character's Skeleton::parents(), empty when unknown) turn the world keys
// into local channels on that hierarchy (core::buildAnimation); ignored when their count is
// not the clip's joint count.
std::optional<Animation> readAnimation(std::string_view text, const std::string& fileName,
                                       const std::string& name, int jointCount, Report& report,
                                       std::span<const int> parents = {});
// Reads the file; the clip's name is the file's stem ("walk" for walk.animation).
std::optional<Animation> readAnimationFile(const std::filesystem::path& path, int jointCount,
                                           Report& report, std::span<const int> parents = {});

// Writes the frame count and joint count (and the key rate when it is not 25), then keys.
std::string writeAnimation(const Animation& animation);
bool writeAnimationFile(const std::filesystem::path& path, const Animation& animation,
                        Report& report);

}  // namespace core::io
