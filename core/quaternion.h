#pragma once
// Quaternion helpers shared by sampling and skinning. GLM stores quaternions as (w, x, y, z)
// in its constructor but xyzw in memory order .x .y .z .w; the seed files store x y z w.
//
// References: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985 (slerp);
// the nlerp fallback near parallel inputs follows the glTF 2.0 sampler notes.

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace core {

// Length tolerance under which a quaternion counts as unit (file readers leave it as is).
inline constexpr float kUnitTolerance = 1e-5f;
// Above this |dot| slerp falls back to normalised lerp (sin(theta) would be ~0).
inline constexpr float kSlerpLinearThreshold = 0.9995f;

// q normalised; the identity when q has (near) zero length or is not finite. Never NaN.
glm::quat normalizeSafe(const glm::quat& q);

// Spherical linear interpolation on the shortest arc: when dot(a, b) < 0 one input is
// negated. t in [0, 1]. Near-parallel inputs use nlerp; the result is always unit length
// and finite for finite unit inputs (equal, opposite and nearly equal included).
glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t);

// Normalised linear interpolation on the shortest arc (same sign rule as slerpShortest).
glm::quat nlerpShortest(const glm::quat& a, const glm::quat& b, float t);

// The same two in double, for clip channels and analysis (nlerp above |dot| 0.9999995).
// slerpShortest(a, b, 0) and (a, b, 1) are a and +-b normalised.
glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double t);
glm::dquat nlerpShortest(const glm::dquat& a, const glm::dquat& b, double t);

// q * p * conj(q) for unit q: rotates p. The same formula the GLSL applyRotation() uses:
// p + 2 w (v x p) + 2 v x (v x p), with q = (v, w).
inline glm::vec3 applyRotation(const glm::quat& q, const glm::vec3& p) {
    const glm::vec3 v(q.x, q.y, q.z);
    const glm::vec3 t = 2.0f * glm::cross(v, p);
    return p + q.w * t + glm::cross(v, t);
}

}  // namespace core
