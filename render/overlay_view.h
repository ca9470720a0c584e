#pragma once
// render::OverlayView: what the overlays drawn over the character (skeleton, joint axes)
// need of the camera for one frame. Plain value, no GL.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace render {

struct OverlayView {
    glm::mat4 viewProj{1.0f};
    glm::vec2 viewport{1.0f};              // the target's size in pixels
    glm::vec3 eye{0.0f};                   // camera position, world
    glm::vec3 lightDir{0.0f, 1.0f, 0.0f};  // unit, towards the key light
};

}  // namespace render
