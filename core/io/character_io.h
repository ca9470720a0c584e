#pragma once
// Writing a whole character and its clips in the seed formats: the mesh, the .skeleton
// beside it (with the bind pose, so nothing has to be fitted on reading), and one
// .animation per clip. This is how imported characters are exported.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/report.h"

namespace core::io {

// A file name for a clip: its name with every character other than letters, digits, '-',
// '_' and '.' replaced by '_' ("Armature|Walk" -> "Armature_Walk"), "clip" when empty.
std::string clipFileStem(const std::string& clipName);

// Writes meshPath (.basemesh), skeletonPathFor(meshPath) and, for each clip, a file
// clipFileStem(name) + ".animation" in meshPath's directory (a "_2", "_3"… suffix keeps
// names unique). Every clip must have the character's joint count (asserted). `written`
// (optional) receives the paths in order. False with an error at the first file that
// cannot be written.
bool writeSeedCharacter(const std::filesystem::path& meshPath, const Character& character,
                        std::span<const Animation> clips, Report& report,
                        std::vector<std::filesystem::path>* written = nullptr);

}  // namespace core::io
