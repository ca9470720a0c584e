#include "render/skeleton_shapes.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace render {

Octahedron boneOctahedron(const glm::vec3& head, const glm::vec3& tail,
                          const glm::quat& headOrientation, float maxHalfWidth) {
    Octahedron o;
    o.head = head;
    o.tail = tail;
    const glm::vec3 bone = tail - head;
    const float length = glm::length(bone);
    if (!(length > 1e-7f)) {
        o.tail = head;
        o.ring.fill(head);
        return o;
    }
    const glm::vec3 d = bone / length;
    // The joint's axis most perpendicular to the bone (the first of a tie) gives the roll.
    const glm::vec3 axes[3] = {headOrientation * glm::vec3(1, 0, 0),
                               headOrientation * glm::vec3(0, 1, 0),
                               headOrientation * glm::vec3(0, 0, 1)};
    glm::vec3 side = axes[0];
    for (const glm::vec3& a : axes)
        if (std::abs(glm::dot(a, d)) < std::abs(glm::dot(side, d)) - 1e-6f) side = a;
    const glm::vec3 u = glm::normalize(side - glm::dot(side, d) * d);
    const glm::vec3 v = glm::cross(d, u);  // (u, v, d) right-handed
    const glm::vec3 centre = head + d * (kOctahedronWidestAt * length);
    const float w = std::min(kOctahedronHalfWidth * length, maxHalfWidth);
    // Counter-clockwise seen from the head: screen right = u, screen up = -v there.
    o.ring = {centre + w * (u + v), centre + w * (u - v), centre + w * (-u - v),
              centre + w * (-u + v)};
    return o;
}

std::array<glm::vec3, kOctahedronVertices> octahedronTriangles(const Octahedron& o) {
    std::array<glm::vec3, kOctahedronVertices> out;
    for (int i = 0; i < 4; ++i) {
        const glm::vec3& a = o.ring[size_t(i)];
        const glm::vec3& b = o.ring[size_t((i + 1) % 4)];
        // The ring runs counter-clockwise seen from the head and so clockwise from the tail.
        out[size_t(3 * i)] = o.head;
        out[size_t(3 * i + 1)] = a;
        out[size_t(3 * i + 2)] = b;
        out[size_t(12 + 3 * i)] = o.tail;
        out[size_t(12 + 3 * i + 1)] = b;
        out[size_t(12 + 3 * i + 2)] = a;
    }
    return out;
}

std::vector<float> jointAxisLengths(std::span<const glm::vec3> positions,
                                    std::span<const int> parents, float fallback, float maxLength) {
    const size_t n = std::min(positions.size(), parents.size());
    std::vector<float> shortest(n, std::numeric_limits<float>::infinity());
    for (size_t j = 0; j < n; ++j) {
        const int parent = parents[j];
        if (parent < 0 || static_cast<size_t>(parent) >= n) continue;
        const float length = glm::length(positions[j] - positions[size_t(parent)]);
        if (!(length > 0.0f)) continue;
        shortest[j] = std::min(shortest[j], length);
        shortest[size_t(parent)] = std::min(shortest[size_t(parent)], length);
    }
    std::vector<float> out(n, fallback);
    for (size_t j = 0; j < n; ++j)
        if (std::isfinite(shortest[j]))
            out[j] = std::min(kJointAxisFraction * shortest[j], maxLength);
    return out;
}

std::vector<unsigned char> relationshipBones(std::span<const int> parents,
                                             std::span<const int> influencedVertices) {
    std::vector<unsigned char> out(parents.size(), 0);
    for (size_t j = 0; j < parents.size(); ++j) {
        const int parent = parents[j];
        if (parent < 0) continue;
        const auto p = static_cast<size_t>(parent);
        out[j] = p >= influencedVertices.size() || influencedVertices[p] == 0 ? 1 : 0;
    }
    return out;
}

}  // namespace render
