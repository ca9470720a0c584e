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
#include "core/clip_bounds.h"
#include "core/pose.h"
#include "core/report.h"
#include "core/sampling.h"
#include "core/skinning/method_module.h"
#if SKIN_HAVE_IMPORT
#include "import/import_scene.h"
#endif

namespace cli {

struct LoadedCharacter {
    core::Character character;
    std::vector<core::Animation> clips;  // the file's own clips (imported files)
    std::string importReport;            // formatted import report, empty for seed files
#if SKIN_HAVE_IMPORT
    std::optional<import::ImportedTexture> texture;  // an imported file's own texture
#endif
};

// True for the seed formats' extensions (.basemesh, .skeleton, .animation).
bool isSeedFile(const std::string& path);

// Reads `meshPath`: a .basemesh through the core, anything else through the importer.
// nullopt with errors in `report`.
std::optional<LoadedCharacter> loadAnyCharacter(const std::string& meshPath, core::Report& report);

// The pose for the command line's --anim / --clip / --time / --once / --nearest / --interp /
// --blend / --blend-weight / --allow-partial:
//   --anim FILE   a seed .animation, or an imported file whose clips are applied to the
//                 character by joint name (BVH motion capture, say); a mapping that matches
//                 fewer than half of the animated joints is refused without --allow-partial;
//   --clip NAME|INDEX  which of the chosen clips (default: the first);
//   neither       the character's own first clip if it has one, else the bind pose;
//   --interp local|world  core::SampleOptions::space (default local);
//   --blend CLIP2 a second clip (a name or index among the same clips, else a file read like
//                 --anim, its first clip) sampled at the same time and crossfaded with the
//                 first in local joint space (core::blendPoses) by --blend-weight W in
//                 [0, 1] (default 0.5; 0 gives the first clip exactly, 1 the second).
// `what` describes the result ("'walk' at 0.5 s"). `visitClipKeys` (optional) is called with
// the deformed mesh at the sampled keys of the chosen clip (core::visitClipKeys; both clips
// when blending), for framing; never for the bind pose. `method` (optional) is the backend's
// skinning method: a clip it cannot deform exactly (core::acceptsClip: seed-formula methods and
// clips that scale joints) is refused with its message. False with `error` set.
bool choosePose(const Options& options, LoadedCharacter& loaded, core::Pose& pose,
                std::string& what, std::string& error,
                const core::KeyPositionsVisitor* visitClipKeys = nullptr,
                const core::MethodModule* method = nullptr);

// What choosePose() says in `what` when it gives the bind pose.
inline constexpr const char* kBindPoseText = "bind pose";

// A warning on stderr when --time was given but choosePose() gave the bind pose (`what`):
// there was no clip for the time to sample. "skinspect-cli COMMAND: warning: --time T is
// unused: ...; VERBING the bind pose" ("writing", "rendering"). Nothing else changes.
void warnIfTimeUnused(const Options& options, const std::string& what, const char* command,
                      const char* verbing);

// The whole clip --anim / --clip select, as choosePose() picks it, for commands that cycle
// through a clip (bench): `clip` is null when there is none (bind pose). Clips read from
// --anim are kept in `storage`, which must outlive `clip`. False with `error` set.
bool chooseClip(const Options& options, LoadedCharacter& loaded,
                std::vector<core::Animation>& storage, const core::Animation*& clip,
                std::string& error);

// The clips of an animation file for `character`, as --anim reads it: a seed .animation
// (checked to fit), or an imported file whose clips are applied by joint name (refused
// without `allowPartial` when the mapping needs confirmation). Appends to `clips`; false
// with errors in `report`.
bool readClipsFor(const std::string& path, const core::Character& character, bool allowPartial,
                  std::vector<core::Animation>& clips, core::Report& report);

// Index of a clip among `clips` by name, else by index (a --clip selector); -1 when none.
int findClip(const std::vector<core::Animation>& clips, const std::string& selector);

// --once, --nearest and --interp local|world into `options` (what choosePose() samples
// with). False with `error` set for another --interp value.
bool readSampleOptions(const Options& options, core::SampleOptions& sampleOptions,
                       std::string& error);

}  // namespace cli
