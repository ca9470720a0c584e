#pragma once
// A skeleton pose: per joint a world-space position and a unit orientation quaternion.
// This is what the seed animation format stores per key frame and what every skinning
// backend consumes. Pose is a plain value type (buffers are reused across frames).

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace core {

struct Pose {
    std::vector<glm::vec3> positions;     // world position of each joint, metres
    std::vector<glm::quat> orientations;  // world orientation of each joint, unit length

    Pose() = default;
    explicit Pose(int jointCount)
        : positions(static_cast<size_t>(jointCount), glm::vec3(0.0f)),
          orientations(static_cast<size_t>(jointCount), glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {}

    int jointCount() const { return static_cast<int>(positions.size()); }
    void resize(int jointCount) {
        positions.resize(static_cast<size_t>(jointCount), glm::vec3(0.0f));
        orientations.resize(static_cast<size_t>(jointCount), glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
    }
    friend bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace core
