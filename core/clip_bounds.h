#pragma once
// Bounds of a character over a whole clip, for framing a camera once so that the clip stays
// in view while it plays (a walk that travels, a bend that swings the mesh far from its
// bind pose), rather than on one pose.

#include <functional>
#include <glm/vec3.hpp>
#include <span>

#include "core/animation.h"
#include "core/character.h"

namespace core {

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
};

// Axis-aligned bounds of the mesh deformed (seed LBS) by the clip's key frames: every key
// when the clip has at most `maxKeys`, else `maxKeys` keys evenly spaced from the first to
// the last. Between keys the deformed mesh moves by interpolation, so a camera should keep
// a margin (OrbitCamera::frameAll's). `clip` must have the character's joint count
// (asserted); maxKeys >= 2. A character without vertices gives its bind bounds.
Bounds clipBounds(const Character& character, const Animation& clip, int maxKeys = 64);

// The deformed mesh at each key clipBounds() samples, in order: visit(positions) once per
// key (vertexCount() positions, valid during the call only), for framing a camera on the
// points themselves (render::PointFraming). Same preconditions as clipBounds(); returns the
// number of keys visited (0 when no CPU backend takes the character: nothing to frame).
using KeyPositionsVisitor = std::function<void(std::span<const glm::vec3>)>;
int visitClipKeys(const Character& character, const Animation& clip,
                  const KeyPositionsVisitor& visit, int maxKeys = 64);

}  // namespace core
