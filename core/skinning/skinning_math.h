#pragma once
// Small vector and rigid-transform helpers the skinning modules share (one copy each).

#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/pose.h"

namespace core {

// n / |n|, or `fallback` when n has (near) zero length: a degenerate blend keeps the bind
// normal instead of turning into NaN.
inline glm::vec3 normalizeOr(const glm::vec3& n, const glm::vec3& fallback) {
    const float len2 = glm::dot(n, n);
    return len2 > 1e-30f ? n / std::sqrt(len2) : fallback;
}

inline glm::dvec3 normalizeOr(const glm::dvec3& n, const glm::dvec3& fallback) {
    const double len = glm::length(n);
    return len > 1e-300 ? n / len : fallback;
}

inline glm::dquat toDouble(const glm::quat& q) {
    return glm::dquat(q.w, q.x, q.y, q.z);
}

// q p conj(q) for unit q, in double: p + 2 w (v x p) + 2 v x (v x p), written out with the
// quaternion product so it does not depend on GLM's operator.
inline glm::dvec3 rotateDouble(const glm::dquat& q, const glm::dvec3& p) {
    const glm::dvec3 v(q.x, q.y, q.z);
    const glm::dvec3 t = 2.0 * glm::cross(v, p);
    return p + q.w * t + glm::cross(v, t);
}

// A rigid transform x -> rotation x + translation, in double.
struct RigidTransform {
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit
    glm::dvec3 translation{0.0};

    glm::dvec3 apply(const glm::dvec3& x) const { return rotateDouble(rotation, x) + translation; }
};

// The skinning transform of one joint: pose * inverse(bind), i.e. the map from a bind-pose
// position to the posed one: rotation d = q conj(q_bind) (both normalised first: file
// quaternions are unit only to 1e-5), translation p - d p_bind.
inline RigidTransform skinningTransform(const glm::vec3& bindPosition,
                                        const glm::quat& bindOrientation, const glm::vec3& position,
                                        const glm::quat& orientation) {
    RigidTransform s;
    s.rotation = glm::normalize(glm::normalize(toDouble(orientation)) *
                                glm::conjugate(glm::normalize(toDouble(bindOrientation))));
    s.translation = glm::dvec3(position) - rotateDouble(s.rotation, glm::dvec3(bindPosition));
    return s;
}

// An affine map x -> linear x + translation, in double.
struct AffineTransform {
    glm::dmat3 linear{1.0};
    glm::dvec3 translation{0.0};

    glm::dvec3 apply(const glm::dvec3& x) const { return linear * x + translation; }
};

// The rigid skinning transform of joint j (above) from the two poses.
inline RigidTransform rigidSkinningTransform(const Pose& bind, const Pose& pose, std::size_t j) {
    return skinningTransform(bind.positions[j], bind.orientations[j], pose.positions[j],
                             pose.orientations[j]);
}

// Whether a scale part differs from the identity by more than `tolerance` in any entry.
inline bool isStretched(const glm::dmat3& m, double tolerance) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::abs(m[c][r] - (c == r ? 1.0 : 0.0)) > tolerance) return true;
    return false;
}

// The scale of joint j relative to its bind pose, in the joint's frame: Q = P_pose
// inverse(P_bind) (Pose::scales; the identity when neither pose has scale). The seed
// formula and the rigid dual quaternion are exact only where Q is the identity.
inline glm::dmat3 relativeScale(const Pose& bind, const Pose& pose, std::size_t j) {
    if (!bind.hasScale() && !pose.hasScale()) return glm::dmat3(1.0);
    return glm::dmat3(pose.scale(int(j))) * glm::inverse(glm::dmat3(bind.scale(int(j))));
}

// The skinning transform pose * inverse(bind) of joint j split as D * A: D the rigid part
// above, A = T(p_bind) R_bind Q R_bind^T T(-p_bind) the relative scale Q applied in the bind
// frame about the joint's bind position. A is the identity for rigid poses.
inline AffineTransform bindSpaceStretch(const Pose& bind, const Pose& pose, std::size_t j) {
    AffineTransform a;
    const glm::dmat3 q = relativeScale(bind, pose, j);
    if (!bind.hasScale() && !pose.hasScale()) return a;
    const glm::dmat3 r = glm::mat3_cast(glm::normalize(toDouble(bind.orientations[j])));
    a.linear = r * q * glm::transpose(r);
    const glm::dvec3 pivot(bind.positions[j]);
    a.translation = pivot - a.linear * pivot;
    return a;
}

// The full skinning matrix pose * inverse(bind) of joint j: D * A.
inline AffineTransform skinningMatrix(const Pose& bind, const Pose& pose, std::size_t j) {
    const RigidTransform d = rigidSkinningTransform(bind, pose, j);
    const AffineTransform a = bindSpaceStretch(bind, pose, j);
    const glm::dmat3 rd = glm::mat3_cast(d.rotation);
    return {rd * a.linear, rd * a.translation + d.translation};
}

}  // namespace core
