#include "ui/internal/picking.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <limits>

namespace ui::picking {

namespace {

bool visible(const glm::vec3& projected) {
    return projected.z >= 0.0f && projected.z <= 1.0f;
}

float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
    const glm::vec2 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? glm::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

// Möller–Trumbore ray/triangle intersection: distance along the ray, or a negative value.
float intersect(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    constexpr float kEpsilon = 1e-12f;
    const glm::vec3 e1 = b - a;
    const glm::vec3 e2 = c - a;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < kEpsilon) return -1.0f;
    const float inv = 1.0f / det;
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    return glm::dot(e2, q) * inv;
}

}  // namespace

Ray rayThroughPixel(const render::OrbitCamera& camera, const glm::vec2& pixel, int width,
                    int height) {
    const float w = static_cast<float>(std::max(width, 1));
    const float h = static_cast<float>(std::max(height, 1));
    const glm::mat4 inverse = glm::inverse(camera.projection(w / h) * camera.view());
    const float x = 2.0f * pixel.x / w - 1.0f;
    const float y = 1.0f - 2.0f * pixel.y / h;
    glm::vec4 nearPoint = inverse * glm::vec4(x, y, -1.0f, 1.0f);
    glm::vec4 farPoint = inverse * glm::vec4(x, y, 1.0f, 1.0f);
    nearPoint /= nearPoint.w;
    farPoint /= farPoint.w;
    return {glm::vec3(nearPoint), glm::normalize(glm::vec3(farPoint - nearPoint))};
}

int pickJointOrBone(const core::Skeleton& skeleton, const core::Pose& pose,
                    const render::OrbitCamera& camera, const glm::vec2& pixel, int width,
                    int height, float radiusPx) {
    const int count = std::min(skeleton.jointCount(), pose.jointCount());
    int bestJoint = -1;
    float bestJointDistance = radiusPx;
    int bestBone = -1;
    float bestBoneDistance = radiusPx;
    for (int j = 0; j < count; ++j) {
        const glm::vec3 p = camera.project(pose.positions[static_cast<size_t>(j)], width, height);
        if (!visible(p)) continue;
        const float d = glm::length(glm::vec2(p) - pixel);
        if (d <= bestJointDistance) {
            bestJoint = j;
            bestJointDistance = d;
        }
        const int parent = skeleton.parent(j);
        if (parent < 0) continue;
        const glm::vec3 q =
            camera.project(pose.positions[static_cast<size_t>(parent)], width, height);
        if (!visible(q)) continue;
        const float boneDistance = distanceToSegment(pixel, glm::vec2(q), glm::vec2(p));
        if (boneDistance < bestBoneDistance) {
            bestBone = parent;
            bestBoneDistance = boneDistance;
        }
    }
    return bestJoint >= 0 ? bestJoint : bestBone;
}

int pickVertex(std::span<const glm::vec3> positions, std::span<const std::uint32_t> triangles,
               const Ray& ray) {
    float nearest = std::numeric_limits<float>::max();
    int best = -1;
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const std::uint32_t i[3] = {triangles[t], triangles[t + 1], triangles[t + 2]};
        if (i[0] >= positions.size() || i[1] >= positions.size() || i[2] >= positions.size())
            continue;
        const float distance = intersect(ray, positions[i[0]], positions[i[1]], positions[i[2]]);
        if (distance <= 0.0f || distance >= nearest) continue;
        nearest = distance;
        const glm::vec3 hit = ray.origin + distance * ray.direction;
        float closest = std::numeric_limits<float>::max();
        for (std::uint32_t v : i) {
            const float d = glm::length(positions[v] - hit);
            if (d < closest) {
                closest = d;
                best = static_cast<int>(v);
            }
        }
    }
    return best;
}

}  // namespace ui::picking
