#pragma once
// render::PointFraming: frames a set of points as tightly as a perspective camera can from
// its current direction. OrbitCamera::frameAll() fits a box's eight corners, which from an
// oblique view leaves the model itself well inside the frame (a walking figure's box is far
// wider on screen than the figure); this fits the points themselves.
//
// For a camera looking along f with right r and up u, a point p is in view when
// |(p - E).r| <= tanX (p - E).f and the same with u and tanY, for eye E. Per axis the
// nearest eye that sees every point is where the two bounding planes of the frustum meet:
// with a = min(p.f - p.r / tanX) and b = min(p.f + p.r / tanX) the eye's depth is at most
// (a + b) / 2. The eye takes the smaller depth of the two axes; the axis with room to spare
// is then centred on screen: the eye's offset along it where the points' largest angles to
// either side are equal, found by bisection (the two are monotonic in the offset). add()
// keeps the minimums of every point (so every point stays in view) and, for the centring, at
// most kKeptPoints of them (12 bytes each: every point, then a pseudo-random half, quarter,
// ... once a clip's keys on a large mesh pass that; the centring is then good to a few
// pixels), so keys can be fed one after another.

#include <cstddef>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "render/camera.h"

namespace render {

class PointFraming {
public:
    // The direction and field of view are `camera`'s; aspect = width / height; margin > 1
    // leaves a border (1.05: the points fill 95 % of the frame's tighter side).
    PointFraming(const OrbitCamera& camera, float aspect, float margin = kTightMargin);
    static constexpr float kTightMargin = 1.05f;
    static constexpr std::size_t kKeptPoints = std::size_t(1) << 20;
    std::size_t keptPointCount() const { return m_points.size(); }

    void add(std::span<const glm::vec3> points);
    bool empty() const { return m_count == 0; }

    // Moves `camera`'s target and distance (yaw, pitch and fov kept) so that every added
    // point is in view, centred, the extreme ones at the margin. The target sits at the
    // depth of the points' middle, so orbiting turns about the model. Without points, or
    // when they are one point, the camera is left as it is and false is returned.
    bool applyTo(OrbitCamera& camera) const;

private:
    double centredOffset(const glm::vec3& axis, double eyeDepth) const;

    glm::vec3 m_right, m_up, m_forward;
    float m_tanX, m_tanY;
    // The four minimums (see above) and the depth range along forward.
    double m_leftPlane, m_rightPlane, m_bottomPlane, m_topPlane;
    double m_minDepth, m_maxDepth;
    glm::dvec3 m_min, m_max;  // the points' box, for the degenerate case
    long long m_count = 0;
    std::vector<glm::vec3> m_points;  // for centring the axis with room to spare
    long long m_stride = 1;           // keep 1 in m_stride of the points added
};

}  // namespace render
