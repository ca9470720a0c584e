// Quaternion helpers: safe normalisation, shortest-arc slerp and nlerp.
//
// References:
//   K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985, pp. 245-254:
//   slerp(a, b; t) = sin((1-t) theta) / sin(theta) a + sin(t theta) / sin(theta) b,
//   with cos(theta) = a . b.
//   glTF 2.0 specification, Appendix "Interpolation" / sampler notes: fall back to a
//   normalised lerp when the inputs are nearly parallel (sin(theta) ~ 0).
//
// Robustness notes (see shared/reference/bad-inputs.md items 29, 45-47):
//   - only ONE input is negated when dot < 0 (negating both changes nothing);
//   - the nlerp fallback uses the same sign flip;
//   - the dot is clamped to [0, 1] before acos (round-off can push it above 1);
//   - exactly opposite inputs (b == -a) are the same rotation: after the flip they are
//     equal, dot == 1, and the nlerp branch returns a;
//   - the blend itself is done in double so that theta near the threshold keeps its digits.

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>

namespace core {

namespace {

// Squared length under which a quaternion is treated as zero (identity fallback).
constexpr double kMinLengthSquared = 1e-20;

struct DQuat {
    double w, x, y, z;
};

DQuat toDouble(const glm::quat& q) {
    return {q.w, q.x, q.y, q.z};
}

double dot(const DQuat& a, const DQuat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// ka * a + kb * b, normalised and converted to float; identity when degenerate.
glm::quat blendNormalized(const DQuat& a, double ka, const DQuat& b, double kb) {
    const DQuat r{ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y,
                  ka * a.z + kb * b.z};
    const double len2 = dot(r, r);
    if (!std::isfinite(len2) || len2 < kMinLengthSquared) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const double inv = 1.0 / std::sqrt(len2);
    return glm::quat(static_cast<float>(r.w * inv), static_cast<float>(r.x * inv),
                     static_cast<float>(r.y * inv), static_cast<float>(r.z * inv));
}

// Brings b into a's hemisphere (negates b alone when dot < 0); returns the (new) dot.
double alignHemisphere(const DQuat& a, DQuat& b) {
    double d = dot(a, b);
    if (d < 0.0) {
        b = {-b.w, -b.x, -b.y, -b.z};
        d = -d;
    }
    return d;
}

}  // namespace

glm::quat normalizeSafe(const glm::quat& q) {
    const DQuat d = toDouble(q);
    return blendNormalized(d, 1.0, d, 0.0);
}

glm::quat nlerpShortest(const glm::quat& a, const glm::quat& b, float t) {
    const DQuat da = toDouble(a);
    DQuat db = toDouble(b);
    alignHemisphere(da, db);
    const double s = t;
    return blendNormalized(da, 1.0 - s, db, s);
}

glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t) {
    const DQuat da = toDouble(a);
    DQuat db = toDouble(b);
    // The cosine of the half-angle between the rotations; in [0, 1] after the flip and clamp
    // (non-unit inputs can exceed 1, NaN inputs fall through to the normalisation fallback).
    const double cosTheta = std::min(alignHemisphere(da, db), 1.0);
    const double s = t;
    if (!(cosTheta <= static_cast<double>(kSlerpLinearThreshold))) {
        // Nearly parallel (or opposite before the flip): sin(theta) ~ 0, so Shoemake's weights
        // would divide by ~0. nlerp differs from slerp by O(theta^3) here.
        return blendNormalized(da, 1.0 - s, db, s);
    }
    const double theta = std::acos(cosTheta);
    const double sinTheta = std::sin(theta);  // >= sin(acos(0.9995)) ~ 0.0316, never ~0
    const double ka = std::sin((1.0 - s) * theta) / sinTheta;
    const double kb = std::sin(s * theta) / sinTheta;
    return blendNormalized(da, ka, db, kb);
}

glm::dquat slerpShortest(const glm::dquat& a, const glm::dquat& b, double t) {
    double d = glm::dot(a, b);
    const glm::dquat c = d < 0.0 ? -b : b;
    d = std::abs(d);
    if (d > 0.9999995) return glm::normalize((1.0 - t) * a + t * c);
    const double theta = std::acos(std::min(d, 1.0));
    const double s = std::sin(theta);
    return glm::normalize(std::sin((1.0 - t) * theta) / s * a + std::sin(t * theta) / s * c);
}

glm::dquat nlerpShortest(const glm::dquat& a, const glm::dquat& b, double t) {
    const glm::dquat c = glm::dot(a, b) < 0.0 ? -b : b;
    return glm::normalize((1.0 - t) * a + t * c);
}

}  // namespace core
