#pragma once
// A skeleton pose: per joint a world-space position, a unit orientation quaternion and,
// where the clip or bind pose carries scale, the rest of the world linear map.
//
// The seed animation format stores position and orientation per key frame; files with
// scale (glTF, FBX, ...) also give each joint a world 3x3 part that is not a rotation. It is
// kept as `scales[j]`, with worldLinear = mat3_cast(orientation) * scales[j]: a diagonal
// matrix for axis scale, any matrix once a parent's non-uniform scale meets a child's
// rotation (shear). Every skinning backend consumes a Pose. Plain value type (buffers are
// reused across frames).

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace core {

struct Pose {
    std::vector<glm::vec3> positions;     // world position of each joint, metres
    std::vector<glm::quat> orientations;  // world orientation of each joint, unit length
    // Empty: every joint rigid (scale 1). Else one per joint (see above).
    std::vector<glm::mat3> scales;

    Pose() = default;
    explicit Pose(int jointCount)
        : positions(static_cast<size_t>(jointCount), glm::vec3(0.0f)),
          orientations(static_cast<size_t>(jointCount), glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {}

    int jointCount() const { return static_cast<int>(positions.size()); }
    bool hasScale() const { return !scales.empty(); }
    // The scale part of joint j: the identity when the pose has none.
    glm::mat3 scale(int joint) const {
        return scales.empty() ? glm::mat3(1.0f) : scales[static_cast<size_t>(joint)];
    }
    void resize(int jointCount) {
        positions.resize(static_cast<size_t>(jointCount), glm::vec3(0.0f));
        orientations.resize(static_cast<size_t>(jointCount), glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
        if (!scales.empty()) scales.resize(static_cast<size_t>(jointCount), glm::mat3(1.0f));
    }
    friend bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace core
