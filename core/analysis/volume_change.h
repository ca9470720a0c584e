#pragma once
// Local volume change of a deformed mesh against its bind shape: how much each vertex's
// neighbourhood and each joint's blend zone shrink or grow. Linear blend skinning collapses
// a joint's blend zone when the joint twists (the "candy wrapper": L. Kavan, S. Collins,
// J. Zara, C. O'Sullivan, "Geometric skinning with approximate dual quaternion blending",
// ACM TOG 27(4), 2008, figure 2); this measures it on any method's output.
//
// Per vertex (the heatmap): the area of its one-ring (the triangles sharing it) in the pose
// over that area in the bind shape, as log2: 0 unchanged, -1 half, +1 double. A surface
// measure, well conditioned on flat rings where a tetrahedron volume to the ring centroid
// would be ~0 in the bind pose.
//
// Per blend zone (collapse detection): for each pair of joints (a, b) that share vertices
// with both weights >= kBlendZoneMinWeight, the zone is those vertices and the triangles
// whose three vertices are all in it. Its volume is the sum over those triangles of the
// signed tetrahedron volume to the zone's centroid (mean of its vertices) in the same pose:
// for a band around a limb, the band's solid less the cones over its two open ends (2/3 of
// a cylinder's volume), which scales like the solid under rigid motion (1), uniform scale
// (s^3) and rings shrinking towards the axis. The loss is 1 - V_pose / V_bind (0
// unchanged, 1 collapsed; negative for growth). It can exceed 1 where the zone is pushed
// through itself: linear blend at a 180-degree twist takes a band's rings through the axis
// and the end cones then outweigh what is left (the shipped character's elbow zones read
// 1.04 at the `twist` clip's peak, under dual quaternions 0.03).
// Only bands count for collapse detection (BlendZone::band): zones whose open edges form
// exactly two loops, solid enough to measure (bind volume >= 1 % of the cube of the zone's
// bind diagonal). Zones over a junction of three joints (shoulder, neck, groin) are cups
// with one open edge; their figure follows the bending of the cup, so a large bend there
// reads as a loss under any method (the shipped `walk`, arms hanging from the T-pose bind:
// spine_03 / upperarm 0.40 under linear blend, 0.29 under dual quaternions). Flat strips
// (an ear, a fin) enclose no volume to lose.
//
// VolumeMeter is built once per character (one-rings, zones, bind values); measure...()
// are then called per pose and allocate nothing.

#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/character.h"

namespace core {

inline constexpr float kBlendZoneMinWeight = 0.05f;

// One blend zone: the two joints (a < b) and its bind volume (m^3, > 0).
struct BlendZone {
    int jointA = -1;
    int jointB = -1;
    int vertexCount = 0;
    double bindVolume = 0.0;
    bool band = false;  // a band around a limb (above): what collapse detection measures
};

class VolumeMeter {
public:
    VolumeMeter() = default;
    // Builds the one-rings and blend zones of `character.mesh` and their bind values (from
    // the mesh's bind positions). Vertices in no triangle, and zones with fewer than 8
    // vertices or a bind volume below 1e-12 m^3, are left out. The sign of a zone's bind
    // volume follows the winding of its triangles; an inward-wound zone is flipped once here,
    // so that bindVolume > 0 and a loss is a loss either way.
    explicit VolumeMeter(const Character& character);

    int vertexCount() const;
    std::span<const BlendZone> zones() const;

    // log2(ring area in the pose / ring area in the bind shape) for every vertex into
    // `logRatio` (vertexCount() entries), from `deformed` (vertexCount() positions, any
    // method or device). Vertices in no triangle, or whose bind ring area is 0, get 0.
    // A ring area below 2^kCollapsedLogRatio of its bind area (0 included, and a NaN from
    // non-finite positions) gives kCollapsedLogRatio. Allocates nothing.
    void measureVertices(std::span<const glm::vec3> deformed, std::span<float> logRatio) const;

    // The loss 1 - V_pose / V_bind of every zone into `loss` (zones().size() entries), from
    // `deformed` (vertexCount() positions). Allocates nothing.
    void measureZones(std::span<const glm::vec3> deformed, std::span<double> loss) const;

private:
    struct Data;
    std::shared_ptr<const Data> m_data;  // shared: copies are cheap, immutable after build
};

inline constexpr float kCollapsedLogRatio = -10.0f;  // area below 2^-10 of the bind area

}  // namespace core
