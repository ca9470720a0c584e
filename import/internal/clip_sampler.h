#pragma once
// Sampling of one aiAnimation into a core::Animation of world poses. Internal.

#include <assimp/anim.h>

#include <functional>
#include <optional>
#include <string>

#include "core/animation.h"
#include "core/report.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#include "import/internal/scene_graph.h"
#include "import/internal/skin_builder.h"

namespace import::internal {

// Samples `anim` at the rate chosen per ImportOptions::sampleRate: local transforms of
// the channels' nodes are interpolated (position and scaling lerp, rotation slerp on the
// shortest arc; before the first key the first, after the last the last), non-animated
// nodes keep their rest transform, and forward kinematics over the whole node hierarchy
// gives each joint's world transform, of which the pose keeps translation and rotation.
// Fills `clip` (name not included). nullopt when the clip has no usable channel
// (warning), on cancellation (no message) or when core validation fails (error).
std::optional<core::Animation> sampleClip(const aiAnimation& anim, const NodeTable& nodes,
                                          const JointSet& joints, const ImportOptions& options,
                                          const std::function<bool()>& cancelled, ClipReport& clip,
                                          core::Report& report, const std::string& file);

}  // namespace import::internal
