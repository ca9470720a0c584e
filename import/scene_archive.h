#pragma once
// A compact binary form of an ImportedScene and the diagnostics of its import: what the
// import worker process (skinspect-import-worker) writes and the program that started it
// reads back (isolated_import.h). Both sides are the same build, so the format is private:
// a magic word and a version guard against reading a stale or foreign file, nothing more.
//
// Everything round-trips exactly: the character (skeleton, mesh with every influence slot,
// bind pose with its scales, name), the animation-only skeleton and rest pose, every clip
// as its channels (nodes, rest transforms, key times, values and cubic-spline tangents,
// interpolation, duration, key rate, ticks per second), the texture and the whole
// ImportReport. Reading rebuilds the core objects through their validating
// builders, so a damaged archive gives an error, never an invalid object.

#include <filesystem>
#include <optional>

#include "core/report.h"
#include "import/import_scene.h"

namespace import {

// Writes `scene` (may be null: a failed import) and the diagnostics of `diagnostics` to
// `path`. False with an error in `diagnostics` when the file cannot be written.
bool writeSceneArchive(const std::filesystem::path& path, const ImportedScene* scene,
                       core::Report& diagnostics);

// Reads an archive: appends its diagnostics to `report` and returns its scene, or nullopt
// when it holds none (the import failed: its errors are in `report`) or the file is not a
// complete archive of this version (an error naming `sourceFile`, the imported file).
std::optional<ImportedScene> readSceneArchive(const std::filesystem::path& path,
                                              const std::string& sourceFile, core::Report& report);

}  // namespace import
