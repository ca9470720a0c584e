#pragma once
// Drives an existing character with clips imported from another file (typically BVH
// motion capture), matching joints by name (core/joint_mapping.h). No Assimp here: it
// works on core types.
//
// The clips are rebuilt as channel clips, without resampling: the source clip's nodes and
// channels are kept as they are; each matched character joint is driven by its source
// joint's node, so it takes the source's world pose as is at every time (no retargeting of
// proportions or rest orientations: the source must share the character's bind
// conventions and units); each unmatched joint gets a node of its own, parented to its
// character parent's node, whose rest transform is the joint's bind offset to that parent
// (a root: its bind pose), so it follows its parent rigidly.

#include <optional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/joint_mapping.h"
#include "core/report.h"
#include "import/import_scene.h"

namespace import {

struct AppliedAnimation {
    std::vector<core::Animation> clips;  // one per source clip, character.skeleton joints
    core::JointMapping mapping;          // how the joints were matched
};

// The joint mapping of `source` (the skeleton its clips drive) onto `character`: what the
// app shows in its confirmation dialog and the command line checks for --allow-partial.
core::JointMapping mapAnimationJoints(const ImportedScene& source,
                                      const core::Character& character);

// Builds the clips with `mapping` (from core::mapJoints(character, sourceSkeleton)); the
// caller decides beforehand whether a mapping that needsConfirmation may be applied.
// Errors (nullopt): no joint matches, a mapping or clip whose joint count is not the
// character's / sourceSkeleton's, a clip that fails core::buildClip. Warnings: the
// unmatched joints each way and the suggested matches, listing the first names.
std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               const core::JointMapping& mapping,
                                               core::Report& report,
                                               const std::string& sourceFile = {});

// The same with the mapping computed here (applied whether or not it needs confirmation;
// the result's mapping says).
std::optional<AppliedAnimation> applyAnimation(const core::Skeleton& sourceSkeleton,
                                               const std::vector<core::Animation>& sourceClips,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile = {});

// The same for an imported scene: its skeleton() and clips.
std::optional<AppliedAnimation> applyAnimation(const ImportedScene& source,
                                               const core::Character& character,
                                               core::Report& report,
                                               const std::string& sourceFile = {});

}  // namespace import
