#pragma once
// Which joint of an animation source (a BVH file, a lone .md5anim, another character's
// skeleton) drives which joint of a character, by name.
//
// Rules, per character joint in index order:
//   1. Exact: a source joint of exactly that name.
//   2. Suggested: otherwise the first source joint, not taken by rule 1 or by an earlier
//      character joint, whose suggestion key (suggestionKey()) equals the character joint's:
//      names compared case-insensitively after stripping namespace prefixes and common rig
//      prefixes, so "mixamorig:Hips", "Armature|Hips", "Bip01_Hips" and "hips" all map to
//      "Hips".
//   3. Otherwise the joint is unmatched (applyAnimation() keeps it at its bind offset).
// Each source joint drives at most one character joint.
//
// The mapping is judged on the character's animated joints (those that some vertex weighs:
// the joints whose motion can be seen); when fewer than half of them match, it should not
// be applied without asking (needsConfirmation). Pure data: the app's dialog and the
// command line's --allow-partial read the same result.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/character.h"
#include "core/skeleton.h"

namespace core {

enum class JointMatch { None, Exact, Suggested };

// "exact", "suggested" or "none".
const char* toString(JointMatch match);

// One row per character joint.
struct JointPair {
    int characterJoint = -1;
    std::string characterName;
    int sourceJoint = -1;    // -1 when unmatched
    std::string sourceName;  // empty when unmatched
    JointMatch match = JointMatch::None;
    bool animated = false;  // some vertex of the character weighs this joint
};

struct JointMapping {
    std::vector<JointPair> pairs;              // one per character joint, in index order
    std::vector<int> sourceOf;                 // per character joint, its source joint or -1
    std::vector<std::string> unmatchedSource;  // source joints that drive nothing, in order
    int matchedCount = 0;                      // character joints with a source joint
    int exactCount = 0;                        // of which matched by rule 1
    int animatedCount = 0;                     // character joints some vertex weighs
    int matchedAnimatedCount = 0;              // of which matched
    // matchedAnimatedCount / animatedCount; over all character joints when none is
    // animated (0 for no joint at all).
    double matchedFraction = 0.0;
    // True when fewer than half of the animated joints match: the caller asks the user
    // (or, on the command line, wants --allow-partial) before applying.
    bool needsConfirmation = true;
};

// The key rule 2 compares: `name` after the last ':' or '|' (namespaces: "mixamorig:",
// "Armature|"), without a leading rig prefix ("mixamorig", "bip001", "bip01", "armature",
// any case) and the separators (' ', '_', '.', '-') after it, lower-cased (ASCII). A prefix
// is only stripped when something follows it. "mixamorig:LeftArm" -> "leftarm",
// "Bip01_Spine" -> "spine", "Bip01" -> "bip01".
std::string suggestionKey(std::string_view name);

// One line for people: the suggestion rule above, for dialogs and the command line.
const char* suggestionRuleText();

// For messages: "3 of 10 animated joints matched (30%); of all 12 joints 5 matched (4
// exact, 1 suggested); character joints without a match (7): a, b, ...; source joints
// unused (2): x, y", at most
// `maxNames` names per list (then ", ...").
std::string describeMapping(const JointMapping& mapping, int maxNames = 8);

// Per joint of `character`, whether some vertex gives it a non-zero weight.
std::vector<bool> animatedJoints(const Character& character);

// Maps the joints of `character` onto those of `source` (rules above).
JointMapping mapJoints(const Character& character, const Skeleton& source);
// The same from names alone; `animated` has one entry per character name (the joints that
// count for matchedFraction).
JointMapping mapJoints(std::span<const std::string> characterNames,
                       const std::vector<bool>& animated, std::span<const std::string> sourceNames);

}  // namespace core
