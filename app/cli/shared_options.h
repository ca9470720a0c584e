#pragma once
// Options several commands take, described once for their --help (options.h). What they do
// is choosePose()'s and chooseClip()'s (scene_loading.h).

#include "app/cli/options.h"

namespace cli {

inline constexpr OptionSpec kMeshOption{
    "mesh", "M",
    "The character: a .basemesh (the .skeleton beside it is read too) or, with import, any "
    "model the importer reads (glTF, FBX, COLLADA, ...)."};
inline constexpr OptionSpec kAnimOption{
    "anim", "A",
    "The clips to pose with: a seed .animation, or an imported file whose clips are applied "
    "to the character by joint name (BVH motion capture, say). Default: the mesh file's own "
    "clips, else the bind pose."};
inline constexpr OptionSpec kClipOption{
    "clip", "NAME|INDEX", "Which of the clips, by name or index (default: the first)."};
inline constexpr OptionSpec kTimeOption{"time", "T", "Seconds from the clip's start (default 0)."};
inline constexpr OptionSpec kOnceOption{
    "once", nullptr, "Play the clip once (past its end it holds the last key) instead of looping."};
inline constexpr OptionSpec kNearestOption{
    "nearest", nullptr, "Step to the nearest key instead of interpolating between keys."};
inline constexpr OptionSpec kInterpOption{
    "interp", "local|world",
    "Between keys: each joint's local channels (default), or the two keys' world poses "
    "blended (the seed lab's method: bones shorten); both agree at keys."};
inline constexpr OptionSpec kBlendOption{
    "blend", "CLIP2",
    "Crossfade with a second clip at the same time, in local joint space: a name or index "
    "among the same clips, else a file read like --anim."};
inline constexpr OptionSpec kBlendWeightOption{
    "blend-weight", "W",
    "The weight of --blend's clip, in [0, 1] (default 0.5): 0 gives the first clip exactly, "
    "1 the second."};
inline constexpr OptionSpec kAllowPartialOption{
    "allow-partial", nullptr,
    "Apply an animation file whose joint names match fewer than half of the character's "
    "animated joints (refused without it, with the matched and unmatched counts)."};
inline constexpr OptionSpec kJsonOption{"json", nullptr,
                                        "Print the result as one JSON object instead of text."};

}  // namespace cli
