#pragma once
// An animation clip: key frames (one world Pose each) sampled at a fixed key rate.
//
// RawAnimation is editable; buildAnimation() validates it into the immutable, move-only
// Animation. Timing convention (see sampling.h): key k is at time k / keyRate; a looping
// clip has period frameCount / keyRate (the last key blends back into the first), a clip
// played once ends on its last key at (frameCount - 1) / keyRate.

#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/report.h"

namespace core {

inline constexpr float kDefaultKeyRate = 25.0f;  // key frames per second (the seed's FRAMERATE)

struct RawAnimation {
    std::string name;
    float keyRate = kDefaultKeyRate;  // key frames per second, > 0
    std::vector<Pose> keys;           // all with the same joint count
};

class Animation {
public:
    Animation() = default;
    Animation(const Animation&) = delete;
    Animation& operator=(const Animation&) = delete;
    Animation(Animation&&) noexcept = default;
    Animation& operator=(Animation&&) noexcept = default;

    const std::string& name() const { return m_name; }
    float keyRate() const { return m_keyRate; }
    int frameCount() const { return static_cast<int>(m_keys.size()); }
    int jointCount() const { return m_keys.empty() ? 0 : m_keys.front().jointCount(); }
    const Pose& key(int frame) const;
    // Seconds covered when looping (frameCount / keyRate) or played once
    // ((frameCount - 1) / keyRate; 0 for a single key).
    double duration(bool looping) const;
    RawAnimation toRaw() const;

private:
    friend std::optional<Animation> buildAnimation(RawAnimation, Report&, const std::string&);
    std::string m_name;
    float m_keyRate = kDefaultKeyRate;
    std::vector<Pose> m_keys;
};

// Validates and builds. Errors: no key, joint counts differing between keys, zero joints,
// non-finite or non-positive key rate, non-finite position or orientation, zero-length
// quaternion. Warnings: quaternions whose length differs from 1 by more than
// kUnitTolerance are normalised (one warning with the count). Returns nullopt on error.
std::optional<Animation> buildAnimation(RawAnimation raw, Report& report,
                                        const std::string& file = {});

}  // namespace core
