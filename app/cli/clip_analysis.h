#pragma once
// What `skinspect-cli check --anim A` adds per clip of A: the collapse findings of one
// skinning method over the clip (core::CollapseTracker fed at every core::scanTimes() time)
// and the clip's curve warnings (core::curveWarnings: quaternion sign flips, angular-speed
// jumps). They are notes, not warnings: a clip that twists a forearm is a valid clip, and
// check's exit code counts only the files' diagnostics.
//
// The method is a backend of the registry: --backend NAME, or by default linear blend,
// cpu-lbs-seed where the character and clip accept its seed formula, else cpu-lbs-palette.

#include <optional>
#include <string>
#include <vector>

#include "core/analysis/collapse_check.h"
#include "core/animation.h"
#include "core/character.h"

namespace cli {

struct ClipAnalysis {
    std::string clip;                             // the clip's name
    std::string backend;                          // registry name of the method's backend
    std::string method;                           // its module's label
    int scanTimes = 0;                            // poses the collapse check ran on
    std::vector<core::CollapseFinding> findings;  // CollapseTracker::findings()
    std::vector<std::string> findingTexts;        // core::formatFinding() of each
    std::vector<std::string> curveWarnings;       // core::curveWarnings()
    std::string notRun;  // why the collapse check did not run (no backend accepts the clip)
};

// Analyses every clip (each with `character`'s joint count). `backend`: a registry name,
// or nullopt for the default above. False with `error` set when the named backend is
// unknown or refuses the character or a clip, or a backend fails to skin.
bool analyseClips(const core::Character& character,
                  const std::vector<const core::Animation*>& clips,
                  const std::optional<std::string>& backend, std::vector<ClipAnalysis>& out,
                  std::string& error);

}  // namespace cli
