#pragma once
// Loading the files named on a skinspect-cli command line, by extension.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/io/skeleton_io.h"
#include "core/report.h"

namespace cli {

// Imported: any other format the importer reads (only in builds with import/).
enum class FileKind { Mesh, Skeleton, Animation, Imported, Unknown };

FileKind kindOf(const std::filesystem::path& path);
const char* toString(FileKind kind);

struct LoadedFile {
    std::string path;
    FileKind kind = FileKind::Unknown;
    core::Report report;  // everything the readers and checks said about this file
    std::optional<core::Character> character;
    std::optional<core::io::SkeletonFile> skeleton;
    std::optional<core::Animation> animation;
    std::vector<core::Animation> clips;  // an imported file's own clips
    std::string importReport;            // an imported file's formatted import report

    bool ok() const { return character || skeleton || animation || !clips.empty(); }
};

// Loads every path. Meshes come first (with their .skeleton); each animation is read with
// the joint count of the first character that loaded, and checked against it. Clip names
// are made unique over all files, in order (core::uniqueClipName: "Motion", "Motion (2)").
std::vector<LoadedFile> loadFiles(const std::vector<std::string>& paths);

// The first loaded character among `files`, or nullptr.
const core::Character* firstCharacter(const std::vector<LoadedFile>& files);

}  // namespace cli
