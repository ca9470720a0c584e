#pragma once
// glTF 2.0 animation samplers read from the file itself. Assimp 5.2.5 keeps only the key
// values of a sampler: STEP becomes linear, CUBICSPLINE loses its tangents, and integer
// (normalised) rotation outputs are copied as if they were floats. Internal.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/report.h"
#include "import/internal/clip_builder.h"

namespace import::internal {

// The channels of every animation of a .gltf / .glb file (index = glTF animation index,
// which is Assimp's) whose sampler Assimp reads wrong: interpolation STEP or CUBICSPLINE,
// or an output that is not FLOAT. Translation, rotation and scale targets with a node;
// times in the file's seconds, values as stored (rotations (w, x, y, z), tangents
// included). Buffers: data: URIs (base64), files beside the model, the GLB BIN chunk.
// Everything is bounds-checked (a count against the bytes it needs, offsets against their
// buffer view and buffer). A channel that fails a check is left out; the caller keeps
// Assimp's keys for it (one warning naming the first problem: animation, channel, node,
// path). A CUBICSPLINE output with one value per key (no tangents) is read as LINEAR (a
// warning naming the channel). Keys with a non-finite value are left out and rotations made
// unit, counted in FileChannel for the clip's warnings. nullopt with a warning when the
// file's JSON or GLB container cannot be read.
std::optional<std::vector<std::vector<FileChannel>>> readGltfChannels(
    const std::filesystem::path& path, core::Report& report, const std::string& file);

}  // namespace import::internal
