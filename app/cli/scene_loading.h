#pragma once
// Loading a character and the clip to pose it with, for `skin` and `render`: a seed
// .basemesh (with its .skeleton) or, when built with import/, any file Assimp reads
// (glTF, FBX, Collada, .x, MD5, BVH, ...), whose clips usually live in the same file.

#include <optional>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "core/animation.h"
#include "core/character.h"
#include "core/pose.h"
#include "core/report.h"

namespace cli {

struct LoadedCharacter {
    core::Character character;
    std::vector<core::Animation> clips;  // the file's own clips (imported files)
    std::string importReport;            // formatted import report, empty for seed files
};

// True for the seed formats' extensions (.basemesh, .skeleton, .animation).
bool isSeedFile(const std::string& path);

// Reads `meshPath`: a .basemesh through the core, anything else through the importer.
// nullopt with errors in `report`.
std::optional<LoadedCharacter> loadAnyCharacter(const std::string& meshPath, core::Report& report);

// The pose for the command line's --anim / --clip / --time / --once / --nearest:
//   --anim FILE   a seed .animation, or an imported file whose clips are applied to the
//                 character by joint name (BVH motion capture, say);
//   --clip NAME|INDEX  which of the chosen clips (default: the first);
//   neither       the character's own first clip if it has one, else the bind pose.
// `what` describes the result ("'walk' at 0.5 s"). False with `error` set.
bool choosePose(const Options& options, LoadedCharacter& loaded, core::Pose& pose,
                std::string& what, std::string& error);

}  // namespace cli
