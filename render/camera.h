#pragma once
// render::OrbitCamera: orbit / pan / zoom around a target, frame-all, projection and
// screen-space projection for picking. Pure math (GLM), no OpenGL: tested without a context.
//
// Conventions: Y is up; yaw 0 and pitch 0 look down -Z (the eye sits on +Z of the target);
// positive yaw moves the eye towards +X, positive pitch raises it. Screen coordinates are
// pixels with (0, 0) at the top-left, as in QImage and mouse events.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace render {

class OrbitCamera {
public:
    glm::vec3 target{0.0f};
    float distance = 3.0f;  // eye to target, > 0
    float yawDeg = 0.0f;
    float pitchDeg = 0.0f;  // clamped to (-89, 89) by orbit()
    float fovYDeg = 35.0f;  // vertical field of view

    glm::vec3 eye() const;
    glm::vec3 forward() const;  // unit, eye -> target
    glm::vec3 right() const;    // unit, screen +x in world space
    glm::vec3 up() const;       // unit, screen +y (upwards) in world space

    glm::mat4 view() const;
    // Perspective with near/far planes placed around the target from `distance` (so a
    // framed model never clips); aspect = width / height.
    glm::mat4 projection(float aspect) const;

    // Places target and distance so the box [boxMin, boxMax] fills the view at `aspect`
    // with `margin` (1.1 = 10 % free border). Keeps yaw and pitch.
    void frameAll(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect,
                  float margin = 1.1f);
    // Mouse-style controls: degrees of yaw/pitch, pixels of pan (at the target's depth for a
    // viewport `viewportHeight` pixels tall), zoom factor (> 1 moves closer).
    void orbit(float dYawDeg, float dPitchDeg);
    void pan(float dxPixels, float dyPixels, float viewportHeight);
    void zoom(float factor);

    // World point -> pixel position (x right, y down) and depth in [0, 1] (z); a point
    // behind the eye gets z < 0 or > 1 (not visible).
    glm::vec3 project(const glm::vec3& world, int width, int height) const;
};

}  // namespace render
