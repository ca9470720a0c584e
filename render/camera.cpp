#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace render {

glm::vec3 OrbitCamera::forward() const {
    const float yaw = glm::radians(yawDeg), pitch = glm::radians(pitchDeg);
    // The eye is at target - forward * distance: yaw 0, pitch 0 puts it on +Z.
    return -glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                      std::cos(yaw) * std::cos(pitch));
}

glm::vec3 OrbitCamera::right() const {
    const float yaw = glm::radians(yawDeg);
    return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

glm::vec3 OrbitCamera::up() const {
    return glm::cross(right(), forward());
}

glm::vec3 OrbitCamera::eye() const {
    return target - forward() * distance;
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), target, up());
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    // The near plane as far out as possible keeps depth precision for the overlays; the
    // frame-all sphere has radius ~ distance * sin(fov / 2), so distance / 20 stays clear.
    const float nearPlane = std::max(distance * 0.02f, 1e-4f);
    const float farPlane = distance * 20.0f;
    return glm::perspective(glm::radians(fovYDeg), std::max(aspect, 1e-3f), nearPlane, farPlane);
}

void OrbitCamera::frameAll(const glm::vec3& boxMin, const glm::vec3& boxMax, float aspect,
                           float margin) {
    target = 0.5f * (boxMin + boxMax);
    const float radius = std::max(0.5f * glm::length(boxMax - boxMin), 1e-4f);
    const float tanY = std::tan(glm::radians(fovYDeg) * 0.5f) / margin;
    const float tanX = tanY * std::max(aspect, 1e-3f);
    // Fit the eight corners rather than the bounding sphere: a long thin model (an arm, a
    // T-pose) then fills the view instead of a third of it. Corner c at offset o from the
    // target sits at depth d + o.f; it fits when |o.r| <= tanX (d + o.f), same for up.
    const glm::vec3 f = forward(), r = right(), u = up();
    float d = radius * 1.05f;  // never closer than the sphere: the near plane stays clear
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? boxMax.x : boxMin.x, i & 2 ? boxMax.y : boxMin.y,
                               i & 4 ? boxMax.z : boxMin.z);
        const glm::vec3 o = corner - target;
        d = std::max({d, std::abs(glm::dot(o, r)) / tanX - glm::dot(o, f),
                      std::abs(glm::dot(o, u)) / tanY - glm::dot(o, f)});
    }
    distance = d;
}

void OrbitCamera::orbit(float dYawDeg, float dPitchDeg) {
    yawDeg = std::fmod(yawDeg + dYawDeg, 360.0f);
    pitchDeg = std::clamp(pitchDeg + dPitchDeg, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeight) {
    // World units per pixel at the target's depth.
    const float perPixel =
        2.0f * distance * std::tan(glm::radians(fovYDeg) * 0.5f) / std::max(viewportHeight, 1.0f);
    target += (-dxPixels * right() + dyPixels * up()) * perPixel;
}

void OrbitCamera::zoom(float factor) {
    if (factor > 0.0f && std::isfinite(factor)) distance = std::max(distance / factor, 1e-4f);
}

glm::vec3 OrbitCamera::project(const glm::vec3& world, int width, int height) const {
    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    const glm::vec4 clip = projection(aspect) * view() * glm::vec4(world, 1.0f);
    if (clip.w <= 0.0f) return {0.0f, 0.0f, -1.0f};
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * static_cast<float>(width),
            (0.5f - ndc.y * 0.5f) * static_cast<float>(height), ndc.z * 0.5f + 0.5f};
}

}  // namespace render
