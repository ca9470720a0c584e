#include "render/framing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <limits>

namespace render {

namespace {

// SplitMix64's finaliser: consecutive counts to well-spread values.
std::uint64_t scrambled(std::uint64_t x) {
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

}  // namespace

PointFraming::PointFraming(const OrbitCamera& camera, float aspect, float margin)
    : m_right(camera.right()), m_up(camera.up()), m_forward(camera.forward()) {
    m_tanY = std::tan(glm::radians(camera.fovYDeg) * 0.5f) / std::max(margin, 1.0f);
    m_tanX = m_tanY * std::max(aspect, 1e-3f);
    constexpr double inf = std::numeric_limits<double>::infinity();
    m_leftPlane = m_rightPlane = m_bottomPlane = m_topPlane = m_minDepth = inf;
    m_maxDepth = -inf;
    m_min = glm::dvec3(inf);
    m_max = glm::dvec3(-inf);
}

void PointFraming::add(std::span<const glm::vec3> points) {
    const double tanX = m_tanX, tanY = m_tanY;
    for (const glm::vec3& point : points) {
        const glm::dvec3 p(point);
        const double x = glm::dot(p, glm::dvec3(m_right));
        const double y = glm::dot(p, glm::dvec3(m_up));
        const double z = glm::dot(p, glm::dvec3(m_forward));
        m_leftPlane = std::min(m_leftPlane, z - x / tanX);
        m_rightPlane = std::min(m_rightPlane, z + x / tanX);
        m_bottomPlane = std::min(m_bottomPlane, z - y / tanY);
        m_topPlane = std::min(m_topPlane, z + y / tanY);
        m_minDepth = std::min(m_minDepth, z);
        m_maxDepth = std::max(m_maxDepth, z);
        m_min = glm::min(m_min, p);
        m_max = glm::max(m_max, p);
    }
    for (const glm::vec3& point : points) {
        // A pseudo-random 1 in m_stride, not every m_stride-th: a stride would alias with a
        // mesh's own vertex count (the same vertices kept at every key, the others never).
        if (scrambled(static_cast<std::uint64_t>(m_count)) % static_cast<std::uint64_t>(m_stride) ==
            0)
            m_points.push_back(point);
        ++m_count;
        if (m_points.size() < kKeptPoints) continue;
        // Full: keep every second point kept so far, and from now on half as many.
        for (std::size_t i = 0; 2 * i < m_points.size(); ++i) m_points[i] = m_points[2 * i];
        m_points.resize((m_points.size() + 1) / 2);
        m_stride *= 2;
    }
}

double PointFraming::centredOffset(const glm::vec3& axis, double eyeDepth) const {
    // Offset e of the eye along `axis`: the largest tangent to the + side, max (x - e) / d,
    // falls as e grows and the largest to the - side, max (e - x) / d, rises; they are
    // equal where the points look centred. d = depth from the eye (> 0 in the frustum).
    const glm::dvec3 along(axis), forward(m_forward);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const glm::vec3& p : m_points) {
        const double x = glm::dot(glm::dvec3(p), along);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    for (int iteration = 0; iteration < 40 && hi - lo > 1e-12 * (1.0 + std::abs(hi)); ++iteration) {
        const double e = 0.5 * (lo + hi);
        double plus = -std::numeric_limits<double>::infinity(), minus = plus;
        for (const glm::vec3& p : m_points) {
            const glm::dvec3 q(p);
            const double d = std::max(glm::dot(q, forward) - eyeDepth, 1e-12);
            const double x = glm::dot(q, along);
            plus = std::max(plus, (x - e) / d);
            minus = std::max(minus, (e - x) / d);
        }
        (plus > minus ? lo : hi) = e;
    }
    return 0.5 * (lo + hi);
}

bool PointFraming::applyTo(OrbitCamera& camera) const {
    if (m_count == 0 || !std::isfinite(m_leftPlane + m_topPlane)) return false;
    const double size = glm::length(m_max - m_min);
    if (!(size > 0.0)) return false;
    double z = std::min(0.5 * (m_leftPlane + m_rightPlane), 0.5 * (m_bottomPlane + m_topPlane));
    // The target: on the view axis at the depth of the points' middle. The near plane is
    // 2 % of that distance (OrbitCamera::projection): step back if the nearest point would
    // come closer than 5 % (a flat model seen edge on).
    double distance = 0.5 * (m_minDepth + m_maxDepth) - z;
    const double nearest = m_minDepth - z;
    if (nearest < 0.05 * distance) {
        const double back = (0.05 * distance - nearest) / 0.95;
        z -= back;
        distance += back;
    }
    distance = std::max(distance, 1e-4);
    const double x = centredOffset(m_right, z);
    const double y = centredOffset(m_up, z);
    const glm::dvec3 eye =
        x * glm::dvec3(m_right) + y * glm::dvec3(m_up) + z * glm::dvec3(m_forward);
    camera.target = glm::vec3(eye + distance * glm::dvec3(m_forward));
    camera.distance = static_cast<float>(distance);
    return true;
}

}  // namespace render
