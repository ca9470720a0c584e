#pragma once
// Viewport picking on the CPU (no GL read-back, so it works the same with every backend and
// with multisampling): joints and bones by their projected distance to the cursor, vertices
// by casting a ray through the deformed triangles.

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>

#include "core/pose.h"
#include "core/skeleton.h"
#include "render/camera.h"

namespace ui::picking {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

// The ray from the eye through `pixel` (x right, y down) of a width x height viewport.
Ray rayThroughPixel(const render::OrbitCamera& camera, const glm::vec2& pixel, int width,
                    int height);

// The joint whose projected centre is nearest to `pixel` within radiusPx; else the bone
// (parent to child segment) nearest within radiusPx, which selects its parent joint (the
// bone moves with the parent's frame). -1 when neither is that close.
int pickJointOrBone(const core::Skeleton& skeleton, const core::Pose& pose,
                    const render::OrbitCamera& camera, const glm::vec2& pixel, int width,
                    int height, float radiusPx);

// The vertex of the first triangle the ray hits that is nearest to the hit point; -1 when
// the ray misses. triangles: 3 indices each into positions.
int pickVertex(std::span<const glm::vec3> positions, std::span<const std::uint32_t> triangles,
               const Ray& ray);

}  // namespace ui::picking
