#pragma once
// One aiAnimation as a core::Animation of local channels, exactly as the file defines
// them (no resampling). Internal to skinspect_import.

#include <assimp/anim.h>

#include <optional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/report.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#include "import/internal/scene_graph.h"
#include "import/internal/skin_builder.h"

namespace import::internal {

enum class ChannelPath { Translation, Rotation, Scale };

// One component channel as the file itself stores it, where Assimp loses part of it (glTF
// STEP and CUBICSPLINE samplers, normalised integer rotations: gltf_animation.h). Times in
// the file's seconds (not shifted); `node` is the name Assimp gives the target node.
struct FileChannel {
    std::string node;
    ChannelPath path = ChannelPath::Translation;
    core::Channel<glm::dvec3> vector;    // translation or scale
    core::Channel<glm::dquat> rotation;  // rotation
    // Keys the reader left out (a value not finite) and rotations it normalised (length
    // further than kRotationUnitTolerance from 1), with the first of each named as in
    // clip warnings ("node 'n', rotation key 2") and the first length.
    int droppedKeys = 0;
    std::string firstDropped;
    int nonUnitKeys = 0;
    std::string firstNonUnit;
    double firstNonUnitLength = 0.0;
};

// glTF-Validator's ROTATION_NON_UNIT tolerances on |length - 1| of a rotation key: float
// values, and normalised integers (which are unit only to their quantisation).
inline constexpr double kRotationUnitTolerance = 0.0005;
inline constexpr double kQuantisedRotationUnitTolerance = 0.00769;

// Builds the clip of `anim` for `joints`:
//  - nodes: each joint's node and all its ancestors, parents first (the rest of the
//    hierarchy is pruned); a joint without node becomes a root node resting at its bind
//    world transform. Rest = the node's mTransformation split into T, R, S.
//  - channels: the cleaned keys of the first usable aiNodeAnim per node (non-finite keys
//    dropped, unsorted keys sorted and counted, equal times keep the last), linear, in
//    seconds with the clip's first key at 0; `fileChannels` (may be null) replace the
//    channel of the same node and path.
//  - keyRate: the keys' grid rate when they lie on one, else ImportOptions::keyRate or
//    kDefaultClipKeyRate (timeline steps and export only), lowered so that the grid stays
//    within ImportOptions::maxClipSamples.
// Fills `clip` (its name is the caller's). nullopt when no channel is usable or the clip
// lasts longer than kMaxClipSeconds (warnings), or core validation fails (error).
std::optional<core::Animation> clipFromAnimation(const aiAnimation& anim, const NodeTable& nodes,
                                                 const JointSet& joints,
                                                 const ImportOptions& options,
                                                 const std::vector<FileChannel>* fileChannels,
                                                 ClipReport& clip, core::Report& report,
                                                 const std::string& file);

// A transform split as Assimp's aiMatrix4x4::Decompose splits it (a mirrored matrix gets all
// three scales negated), in double: the rest value of components a channel does not animate.
// Non-finite parts become the identity's.
core::LocalTransform decomposeTransform(const glm::dmat4& m);

}  // namespace import::internal
