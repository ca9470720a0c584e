// Animation building: validation of the key poses and the timing helpers.
#include "core/animation.h"

#include <cmath>

#include "core/assert.h"
#include "core/quaternion.h"

namespace core {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

std::string where(int frame, size_t joint) {
    return "frame " + std::to_string(frame) + ", joint " + std::to_string(joint) + ": ";
}

// Checks one key; normalises its quaternions in place, counting them in `normalised`.
bool checkKey(Pose& key, int frame, int jointCount, int& normalised, Report& report,
              const std::string& file) {
    if (key.jointCount() != jointCount ||
        key.orientations.size() != static_cast<size_t>(jointCount)) {
        report.error(file, 0,
                     "frame " + std::to_string(frame) + ": " +
                         std::to_string(key.positions.size()) + " positions and " +
                         std::to_string(key.orientations.size()) + " orientations, expected " +
                         std::to_string(jointCount));
        return false;
    }
    for (size_t j = 0; j < key.positions.size(); ++j) {
        glm::quat& q = key.orientations[j];
        if (!finite(key.positions[j]) || !finite(q)) {
            report.error(file, 0, where(frame, j) + "position or orientation is not finite");
            return false;
        }
        // Length in double: the unit test must not depend on float rounding of the sum.
        const double len = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z +
                                     double(q.w) * q.w);
        if (len == 0.0) {
            report.error(file, 0, where(frame, j) + "zero quaternion");
            return false;
        }
        if (std::fabs(len - 1.0) > kUnitTolerance) {
            q = glm::quat(float(q.w / len), float(q.x / len), float(q.y / len), float(q.z / len));
            ++normalised;
        }
    }
    return true;
}

}  // namespace

std::optional<Animation> buildAnimation(RawAnimation raw, Report& report, const std::string& file) {
    if (raw.keys.empty()) {
        report.error(file, 0, "animation has no key frame");
        return std::nullopt;
    }
    if (!std::isfinite(raw.keyRate) || raw.keyRate <= 0.0f) {
        report.error(file, 0,
                     "key rate " + std::to_string(raw.keyRate) + " must be a finite number > 0");
        return std::nullopt;
    }
    const int jointCount = raw.keys.front().jointCount();
    if (jointCount == 0) {
        report.error(file, 0, "animation has zero joints");
        return std::nullopt;
    }
    int normalised = 0;
    for (size_t k = 0; k < raw.keys.size(); ++k)
        if (!checkKey(raw.keys[k], static_cast<int>(k), jointCount, normalised, report, file))
            return std::nullopt;
    if (normalised > 0)
        report.warning(file, 0,
                       std::to_string(normalised) + " non-unit quaternions were normalised");
    Animation a;
    a.m_name = std::move(raw.name);
    a.m_keyRate = raw.keyRate;
    a.m_keys = std::move(raw.keys);
    return a;
}

const Pose& Animation::key(int frame) const {
    SKIN_ASSERT(frame >= 0 && frame < frameCount(), "core::Animation::key(): frame out of range");
    return m_keys[static_cast<size_t>(frame)];
}

double Animation::duration(bool looping) const {
    if (m_keys.empty()) return 0.0;
    // Never (frames - 1) as a divisor: a single key is a static pose of duration 0.
    const double frames = looping ? double(m_keys.size()) : double(m_keys.size() - 1);
    return frames / double(m_keyRate);
}

RawAnimation Animation::toRaw() const {
    return RawAnimation{m_name, m_keyRate, m_keys};
}

}  // namespace core
