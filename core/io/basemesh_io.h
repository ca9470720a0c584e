#pragma once
// Reader and writer of the seed mesh format ".basemesh" ("AOFF"). The format is specified
// in docs/formats.md; this header only states the contract.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/report.h"
#include "core/skinned_mesh.h"

namespace core::io {

// Parses a whole .basemesh text. `fileName` prefixes every message ("body.basemesh:12: …").
// `jointCount` is the skeleton's joint count when known (indices are checked against it),
// else 0. Returns the built mesh, or nullopt with at least one error in `report`; never a
// partial mesh. Allocation is bounded by the text's size, not by the header's counts.
std::optional<SkinnedMesh> readBasemesh(std::string_view text, const std::string& fileName,
                                        int jointCount, Report& report);
// Reads the file then readBasemesh(); an unreadable file is an error naming the path.
std::optional<SkinnedMesh> readBasemeshFile(const std::filesystem::path& path, int jointCount,
                                            Report& report);

// The mesh as .basemesh text; numbers in shortest round-trip form, so
// readBasemesh(writeBasemesh(m)) reproduces m bit for bit.
std::string writeBasemesh(const SkinnedMesh& mesh);
// Writes writeBasemesh() to `path`; false with an error in `report` when it cannot.
bool writeBasemeshFile(const std::filesystem::path& path, const SkinnedMesh& mesh, Report& report);

}  // namespace core::io
