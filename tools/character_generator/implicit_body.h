#pragma once
// The character's shape as an implicit surface: a smooth union of round cones, ellipsoids
// and rounded boxes laid along the bones of the T-pose (negative inside, metres).
//
// Each primitive belongs to one joint (its vertices follow that joint; see weights.h). The
// torso, limbs, head and palms form one group blended with the polynomial smooth minimum.
// Each finger is a group of its own: its phalanges join with a plain minimum, and the
// finger joins the body with a small blend, so fingers never fuse with one another.

#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace chargen {

enum class ShapeKind { RoundCone, Ellipsoid, RoundBox };

struct Primitive {
    ShapeKind kind = ShapeKind::RoundCone;
    glm::dvec3 a{0.0}, b{0.0};  // cone axis end points; ellipsoid/box centre in a
    double ra = 0.0, rb = 0.0;  // cone radii at a and b; box rounding in ra
    glm::dvec3 size{0.0};       // ellipsoid radii / box half extents (before rounding)
    double blend = 0.0;         // smooth-union width with what comes before it (body group)
    int group = 0;              // 0 = body, >0 = one finger
    int joint = -1;             // the joint the surface around this primitive follows
    // Optional split along a bone: points past `splitT` on segment splitA->splitB belong to
    // `joint2`. Twist joints take the distal half of the upper arm, forearm and neck; the
    // hand takes the first third of each proximal phalanx (the webs between fingers).
    int joint2 = -1;
    glm::dvec3 splitA{0.0}, splitB{0.0};
    double splitT = 0.5;

    // Signed distance (exact for cones and boxes, a Lipschitz-1 lower bound for ellipsoids).
    double distance(const glm::dvec3& p) const;
    // The joint owning point p (joint, or joint2 past the split).
    int jointAt(const glm::dvec3& p) const;
};

class Body {
public:
    Body();
    std::span<const Primitive> primitives() const { return m_prims; }
    // Field value at p using only the primitives listed in `candidates` (increasing indices;
    // every primitive that can matter near p must be in it). Lipschitz <= 1.
    double field(const glm::dvec3& p, std::span<const int> candidates) const;
    double field(const glm::dvec3& p) const;  // all primitives
    // Primitives that can influence the field anywhere within `radius` of `centre`.
    void candidatesNear(const glm::dvec3& centre, double radius, std::vector<int>& out) const;
    // Unit gradient of the field (central differences), over all primitives or over the
    // candidates for a region around p.
    glm::dvec3 gradient(const glm::dvec3& p) const;
    glm::dvec3 gradient(const glm::dvec3& p, std::span<const int> candidates) const;
    // The joint of the primitive whose own distance is smallest at p.
    int jointAt(const glm::dvec3& p) const;
    double maxBlend() const { return m_maxBlend; }

private:
    std::vector<Primitive> m_prims;
    std::vector<int> m_all;
    int m_groupCount = 0;
    double m_maxBlend = 0.0;
};

inline constexpr double kFingerBlend = 0.008;  // finger-to-palm smooth union width

}  // namespace chargen
