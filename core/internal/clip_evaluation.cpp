// Channel evaluation (step, linear / slerp, cubic Hermite spline) and forward kinematics.
//
// Slerp: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985.
// Cubic spline: the glTF 2.0 specification, Appendix C ("Spline Interpolation"): a cubic
// Hermite spline per component with the keys' out- and in-tangents scaled by the key
// interval; rotations are normalised after.
#include "core/internal/clip_evaluation.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>

#include "core/skinning/skinning_math.h"

namespace core::internal {

namespace {

constexpr double kRatioSnap = 1.0 / 16777216.0;  // as sampling.cpp: 2^-24

glm::dvec3 mixValue(const glm::dvec3& a, const glm::dvec3& b, double u) {
    return (1.0 - u) * a + u * b;  // exact at both ends
}

// Slerp on the shortest arc in double; nlerp when nearly parallel.
glm::dquat mixValue(const glm::dquat& a, const glm::dquat& b, double u) {
    return slerpShortest(a, b, u);
}

glm::dvec3 finish(const glm::dvec3& v) {
    return v;
}
glm::dquat finish(const glm::dquat& q) {
    const double len = glm::length(q);
    return len > 1e-300 ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

template <class V>
V hermite(const Channel<V>& c, size_t i, double u, double span) {
    const V& p0 = c.values[3 * i + 1];
    const V m0 = c.values[3 * i + 2] * span;  // out-tangent of key i
    const V& p1 = c.values[3 * (i + 1) + 1];
    const V m1 = c.values[3 * (i + 1)] * span;  // in-tangent of key i + 1
    const double u2 = u * u, u3 = u2 * u;
    return finish((2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
                  (u3 - u2) * m1);
}

template <class V>
const V& valueAt(const Channel<V>& c, size_t key) {
    return c.interpolation == ChannelInterpolation::CubicSpline ? c.values[3 * key + 1]
                                                                : c.values[key];
}

// Between key i and key i + 1, at ratio u in (0, 1); span = their time difference.
template <class V>
V between(const Channel<V>& c, size_t i, double u, double span) {
    switch (c.interpolation) {
        case ChannelInterpolation::Step:
            return valueAt(c, i);
        case ChannelInterpolation::CubicSpline:
            return hermite(c, i, u, span);
        case ChannelInterpolation::Linear:
            break;
    }
    return mixValue(valueAt(c, i), valueAt(c, i + 1), u);
}

template <class V>
V evaluate(const Channel<V>& c, const V& rest, const EvaluationPoint& at) {
    if (c.empty()) return rest;
    if (at.onGrid) {  // seed clips: every channel has every key of the grid
        if (at.ratio == 0.0 || at.stepped) return valueAt(c, size_t(at.current));
        return mixValue(valueAt(c, size_t(at.current)), valueAt(c, size_t(at.next)), at.ratio);
    }
    const auto& t = c.times;
    if (at.time <= t.front()) return valueAt(c, 0);            // before the first key: held
    if (at.time >= t.back()) return valueAt(c, t.size() - 1);  // after the last: held
    const size_t i = size_t(std::upper_bound(t.begin(), t.end(), at.time) - t.begin()) - 1;
    const double span = t[i + 1] - t[i];
    const double u = (at.time - t[i]) / span;
    if (u < kRatioSnap || at.stepped) return valueAt(c, i);
    if (u > 1.0 - kRatioSnap) return valueAt(c, i + 1);
    return between(c, i, u, span);
}

glm::dmat3 rotationMatrix(const glm::dquat& q) {
    return glm::mat3_cast(glm::normalize(q));
}

}  // namespace

LocalTransform evaluateNodeLocal(const Animation& clip, const EvaluationPoint& at, int node) {
    const ClipNode& n = clip.nodes()[static_cast<size_t>(node)];
    return {evaluate(n.translation, n.rest.translation, at),
            evaluate(n.rotation, n.rest.rotation, at), evaluate(n.scale, n.rest.scale, at)};
}

void evaluateLocal(const Animation& clip, const EvaluationPoint& at,
                   std::vector<LocalTransform>& local) {
    local.resize(clip.nodes().size());
    for (size_t n = 0; n < local.size(); ++n) local[n] = evaluateNodeLocal(clip, at, int(n));
}

void forwardKinematics(const Animation& clip, Scratch& s, Pose& out) {
    const auto nodes = clip.nodes();
    const size_t count = nodes.size();
    const bool scaled = clip.hasScale();
    s.position.resize(count);
    s.orientation.resize(count);
    if (scaled) s.scale.resize(count);
    for (size_t n = 0; n < count; ++n) {
        const LocalTransform& l = s.local[n];
        const int parent = nodes[n].parent;
        if (parent < 0) {
            s.position[n] = l.translation;
            s.orientation[n] = l.rotation;
            if (scaled)
                s.scale[n] = glm::dmat3(glm::dvec3(l.scale.x, 0, 0), glm::dvec3(0, l.scale.y, 0),
                                        glm::dvec3(0, 0, l.scale.z));
            continue;
        }
        const auto p = size_t(parent);
        // world = parent * local: the parent's linear part R_p P_p maps the local translation;
        // the orientation composes the rotations (not normalised: a seed clip's parent * local
        // gives the file's quaternion back); the scale part is r^T P_p r S_local.
        const glm::dvec3 offset = scaled ? s.scale[p] * l.translation : l.translation;
        s.position[n] = s.position[p] + rotateDouble(glm::normalize(s.orientation[p]), offset);
        s.orientation[n] = s.orientation[p] * l.rotation;
        if (scaled) {
            const glm::dmat3 r = rotationMatrix(l.rotation);
            glm::dmat3 m = glm::transpose(r) * s.scale[p] * r;
            m[0] *= l.scale.x;
            m[1] *= l.scale.y;
            m[2] *= l.scale.z;
            s.scale[n] = m;
        }
    }
    const auto joints = clip.jointNodes();
    out.resize(static_cast<int>(joints.size()));
    if (scaled)
        out.scales.resize(joints.size());
    else
        out.scales.clear();
    for (size_t j = 0; j < joints.size(); ++j) {
        const auto n = size_t(joints[j]);
        out.positions[j] = glm::vec3(s.position[n]);
        const glm::dquat& q = s.orientation[n];
        out.orientations[j] = glm::quat(float(q.w), float(q.x), float(q.y), float(q.z));
        if (scaled) out.scales[j] = glm::mat3(s.scale[n]);
    }
}

}  // namespace core::internal
