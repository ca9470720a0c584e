#pragma once
// Shared by the fuzz targets: the invariant check that turns a broken promise into a crash
// libFuzzer records (with the input that caused it), and pose checks used by two targets.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/pose.h"

// Not SKIN_ASSERT: a failed invariant here is a finding about the reader, and the message
// says which promise of its header was broken.
#define FUZZ_CHECK(cond, what)                                                                  \
    do {                                                                                        \
        if (!(cond)) {                                                                          \
            std::fprintf(stderr, "%s:%d: fuzz invariant '%s' failed: %s\n", __FILE__, __LINE__, \
                         #cond, what);                                                          \
            std::abort();                                                                       \
        }                                                                                       \
    } while (false)

namespace fuzz {

inline bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline bool finite(const glm::quat& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// Every joint of `pose` has a finite position and orientation, and scale part when present.
inline bool finitePose(const core::Pose& pose) {
    for (int j = 0; j < pose.jointCount(); ++j) {
        if (!finite(pose.positions[size_t(j)]) || !finite(pose.orientations[size_t(j)]))
            return false;
        if (!pose.hasScale()) continue;
        const glm::mat3& m = pose.scales[size_t(j)];
        for (int c = 0; c < 3; ++c)
            if (!finite(m[c])) return false;
    }
    return true;
}

// Orientations are unit length to float precision (the clip normalises every rotation).
inline bool unitOrientations(const core::Pose& pose) {
    for (const glm::quat& q : pose.orientations)
        if (std::abs(glm::length(q) - 1.0f) > 1e-3f) return false;
    return true;
}

}  // namespace fuzz
