#pragma once
// Drives an existing character with clips imported from another file (typically BVH
// motion capture), matching joints by name. No Assimp here: it works on core types.

#include <optional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/report.h"
#include "import/import_scene.h"

namespace import {

struct AppliedAnimation {
    std::vector<core::Animation> clips;      // one per source clip, character.skeleton joints
    std::vector<std::string> matchedJoints;  // character joint names
    std::vector<std::string> unmatchedCharacterJoints;  // no source joint of that name
    std::vector<std::string> unmatchedSourceJoints;     // source joints the character lacks
};

// For every source clip and key frame: a character joint whose name a source joint has
// takes that joint's world pose as is (no retargeting of proportions or rest
// orientations: the source must share the character's bind conventions and units); an
// unmatched joint keeps its bind offset to its parent (its bind pose for a root).
// `sourceSkeleton` is the skeleton the clips drive. Errors (nullopt): no joint matches, a
// clip whose joint count is not sourceSkeleton's. Unmatched joints give one warning each
// way listing the first names.
std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile = {});

// The same for an imported scene: its skeleton() and clips (file name from `sourceFile`).
std::optional<AppliedAnimation> applyAnimation(const ImportedScene& source,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile = {});

}  // namespace import
