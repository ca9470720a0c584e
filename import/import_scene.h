#pragma once
// Import of characters and clips from any format Assimp 5.2 reads (glTF, FBX, Collada,
// DirectX .x, MD5, SMD, BVH, ...) into core types. See docs/import.md for the conversion
// rules and per-format notes.
//
// The library links Assimp; the core, render and ui layers do not. Thread-safe in the
// sense that separate calls share nothing: run importScene() on a worker thread and post
// the result back (conventions §11).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/report.h"
#include "import/import_report.h"

namespace import {

inline constexpr float kDefaultClipKeyRate = 30.0f;  // key rate of clips whose keys are on no grid
// Longest clip imported (a week): a longer one comes from broken key times and is skipped
// with a warning.
inline constexpr double kMaxClipSeconds = 7.0 * 24.0 * 3600.0;
inline constexpr double kDefaultTicksPerSecond = 25.0;  // Assimp's advice for "0 = unknown"

struct ImportOptions {
    // Influence slots per vertex, 1..core::kMaxInfluences. Vertices with more keep their
    // largest weights, renormalised, and the report counts them. 4 suits every backend;
    // core::kMaxInfluences keeps what the file has (the mesh then has as many slots as
    // its most influenced vertex, at least 4).
    int maxInfluences = core::kSeedInfluences;
    // Key rate of the built clips: the step of the timeline and the default rate of exports
    // that need a key grid. Clips are never resampled: their channels keep the file's keys.
    // 0: per clip, the rate of its keys when they all lie on one grid (raised to a multiple
    // >= 24/s for sparse keys; at most 240/s; a rate within 1% of a frame of a whole number is
    // rounded to it), else kDefaultClipKeyRate.
    float keyRate = 0.0f;
    // Used when the file says mTicksPerSecond = 0 (the report marks it guessed).
    double defaultTicksPerSecond = kDefaultTicksPerSecond;
    // Upper bound of (key-rate grid keys) * joints per clip: what resampling a clip to world
    // poses at its key rate (exports) produces. A longer clip gets a lower key rate (warning).
    long long maxClipSamples = 4'000'000;  // ~112 MB of poses
    // Hand Assimp aiProcess_Triangulate (ear clipping): right for concave polygons, but
    // the polygons are then lost. Off by default; the report counts non-convex polygons.
    bool triangulate = false;
    // Turn files whose metadata says Z up (FBX UpAxis = 2) Y up: a rotation of -90 degrees
    // about X (+90 for Z-), exact (influence local positions do not change). The report's
    // axisNote says when it was applied. Off by default (the library returns Assimp's
    // axes); the app and the CLI turn it on.
    bool convertToYUp = false;
    // Cancellation: when `cancel` becomes true (from any thread), or `progress` returns
    // false, importScene() stops at its next check and returns nullopt with the error
    // "import cancelled". Assimp 5.2.5 ignores cancellation inside ReadFile() (it calls
    // the handler at 0 and 0.5 only and ignores the answer), so the parse runs to the end;
    // the conversion after it checks between meshes and between clips.
    // `progress` gets 0..1 (0-0.5 Assimp's read, then the skin, then the clips) and is
    // called on the importing thread. Neither is owned; both may be null/empty.
    const std::atomic<bool>* cancel = nullptr;
    std::function<bool(float fraction)> progress;
};

// The colour texture (diffuse, or glTF base colour) of the character's first textured
// material, as the file gives it: decoding is the caller's (this library has no image
// codecs). Exactly one of `file`, `encoded` and `rgba` is non-empty.
struct ImportedTexture {
    std::string reference;              // what the material names: "*0", "tex/skin.png"
    std::filesystem::path file;         // an external image that exists (absolute path)
    std::vector<std::uint8_t> encoded;  // an embedded image file's bytes (PNG, JPEG, ...)
    std::string formatHint;             // the embedded type Assimp gives ("png", "jpg"), lower case
    int width = 0;                      // an embedded uncompressed image:
    int height = 0;                     //   width * height texels,
    std::vector<std::uint8_t> rgba;     //   4 bytes each (R, G, B, A), top row first
};

// What importScene() returns: a complete character (or none, for animation-only files)
// and every clip, each driving the same joints.
struct ImportedScene {
    // The skinned character: bindPoseSource == Imported, name = the file's stem. Absent
    // for animation-only files: no mesh, or a scene Assimp marks incomplete (a lone
    // .md5anim). BVH files keep Assimp's stick-figure mesh (one box per joint) here.
    std::optional<core::Character> character;
    // Only for animation-only files: the animated nodes as joints, and their rest pose
    // (the node transforms without animation). Empty when `character` is set.
    core::Skeleton animationSkeleton;
    core::Pose animationRestPose;
    // One per aiAnimation with node channels, in file order, names made unique: the file's
    // local channels on the joints' nodes and their ancestors, not resampled (docs/import.md,
    // Clips). Each has the joint count of the character (or of animationSkeleton); time 0
    // = its first key.
    std::vector<core::Animation> clips;
    // The character's texture when its material names one that could be found (the
    // report's `texture` says what was looked for and what was found).
    std::optional<ImportedTexture> texture;
    ImportReport report;

    // The skeleton the clips drive: the character's, or animationSkeleton.
    const core::Skeleton& skeleton() const {
        return character ? character->skeleton : animationSkeleton;
    }
};

// Reads `path` with Assimp and converts it (rules in docs/import.md). Returns nullopt with
// at least one error in `report` when the file cannot be read, Assimp rejects it, it has
// neither a mesh nor an animation, a known Assimp defect would give a wrong result (IQM
// files lose their skin), the result fails core validation, or the import was cancelled.
// Never a partial scene. Warnings in `report` say what was skipped or approximated;
// `ImportedScene::report` holds the numbers. Messages are prefixed with the file name.
std::optional<ImportedScene> importScene(const std::filesystem::path& path,
                                         const ImportOptions& options, core::Report& report);

// File extensions Assimp can read, lower case without the dot ("gltf", "fbx", ...), sorted
// and unique: for the Open dialog's filter ("*.gltf *.fbx ...").
std::vector<std::string> supportedExtensions();
// True when supportedExtensions() holds the extension of `path` (case-insensitive).
bool isSupportedFile(const std::filesystem::path& path);

}  // namespace import
