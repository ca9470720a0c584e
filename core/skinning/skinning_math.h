#pragma once
// Small vector and rigid-transform helpers the skinning modules share (one copy each).

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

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

}  // namespace core
