#pragma once
// The geometry of the skeleton overlays, without OpenGL (tested on hand-computed cases):
// bones as tapered octahedra (Blender's "octahedral" bone display) and the length of each
// joint's axis lines.

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <span>
#include <vector>

namespace render {

// Where along the bone (fraction of its length from the head) the octahedron is widest,
// and the half-width of its square cross-section there (also a fraction of the length):
// Blender's proportions.
inline constexpr float kOctahedronWidestAt = 0.1f;
inline constexpr float kOctahedronHalfWidth = 0.1f;

// A bone from `head` (the parent joint) to `tail` (the child): the two tips and the four
// corners of the square at kOctahedronWidestAt, in order around the bone (counter-clockwise
// seen from the head, looking down the bone). The square's sides follow the axis of
// `headOrientation` (the parent's world orientation) most perpendicular to the bone, so it
// turns when the joint twists. maxHalfWidth caps the half-width (so that a long bone, a
// root on the floor to the hips say, stays a spike rather than a wedge wider than the limbs
// around it). A bone shorter than 1e-7 collapses to the head.
struct Octahedron {
    glm::vec3 head{0.0f};
    glm::vec3 tail{0.0f};
    std::array<glm::vec3, 4> ring{};
};
Octahedron boneOctahedron(const glm::vec3& head, const glm::vec3& tail,
                          const glm::quat& headOrientation,
                          float maxHalfWidth = std::numeric_limits<float>::infinity());

// The 8 faces of `o` as 24 vertices (non-indexed triangles, 3 per face: 4 around the head,
// then 4 around the tail), each wound counter-clockwise seen from outside, so back-face
// culling leaves the visible surface of the closed solid.
inline constexpr int kOctahedronVertices = 24;
std::array<glm::vec3, kOctahedronVertices> octahedronTriangles(const Octahedron& o);

// Which bones are relationship lines rather than deforming bones: the bone of joint j (to
// its parent) when the parent moves no vertex, as a root on the floor that only carries the
// hips. They are drawn thin and grey, the way Blender links a bone to an unconnected
// parent, so that such a root does not plant a long solid spike between the legs.
// influencedVertices: per joint, how many vertices it weights (core::jointWeightStats()); a
// joint past its end counts as weighting none. One entry per joint of `parents`.
std::vector<unsigned char> relationshipBones(std::span<const int> parents,
                                             std::span<const int> influencedVertices);
// A relationship line's half-width, as a fraction of the bones' cap (boneOctahedron()).
inline constexpr float kRelationshipWidthScale = 0.2f;

// The length of each joint's axis lines: kJointAxisFraction of the shortest bone it ends
// (to its parent or a child, world lengths) but at most maxLength, and `fallback` for a
// joint with no bone longer than zero. positions: world, one per joint; parents: -1 for a
// root; the result has min(positions.size(), parents.size()) entries.
inline constexpr float kJointAxisFraction = 0.5f;
std::vector<float> jointAxisLengths(std::span<const glm::vec3> positions,
                                    std::span<const int> parents, float fallback,
                                    float maxLength = std::numeric_limits<float>::infinity());

}  // namespace render
