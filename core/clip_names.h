#pragma once
// Clip names that stay unique in a character's clip list: two BVH files both give a clip
// called "Motion"; the second is listed as "Motion (2)" so that --clip, the timeline and
// exports can tell them apart.

#include <span>
#include <string>

namespace core {

// `name` when no entry of `existing` equals it; else its base (`name` without a trailing
// " (N)") followed by " (N)" with the smallest N >= 2 that is free: "Motion" ->
// "Motion (2)", and with that taken too "Motion (3)"; "Motion (2)" when taken -> "Motion (3)".
// An empty name counts as "clip". Case-sensitive, like --clip.
std::string uniqueClipName(std::span<const std::string> existing, const std::string& name);

}  // namespace core
