// Clip length bound, key-rate detection and the scale summary of a built clip.
#include "import/internal/clip_analysis.h"

#include <cmath>
#include <cstdio>

namespace import::internal {
namespace {

// Every key time of the channels that change (a lone key is a constant), sorted.
std::vector<double> changingKeyTimes(const core::RawClip& raw) {
    std::vector<double> times;
    for (const core::ClipNode& n : raw.nodes)
        for (const auto* ts : {&n.translation.times, &n.rotation.times, &n.scale.times})
            if (ts->size() > 1) times.insert(times.end(), ts->begin(), ts->end());
    std::sort(times.begin(), times.end());
    return times;
}

// Rate of the grid every key time (seconds from 0) lies on, else 0.
double gridRate(const std::vector<double>& times) {
    double step = 0.0;
    for (size_t i = 1; i < times.size(); ++i) {
        const double d = times[i] - times[i - 1];
        if (d > 1e-9 && (step == 0.0 || d < step)) step = d;
    }
    if (step == 0.0) return 0.0;
    auto onGrid = [&](double r, double tolerance) {
        for (double t : times) {
            const double f = t * r;
            if (std::abs(f - std::round(f)) > tolerance) return false;
        }
        return true;
    };
    // Files round their rates (BVH frame time 0.0083333 s, Collada keys at 41.6666 ms):
    // prefer the whole rate when every key is within 1% of a frame of it.
    double rate = 1.0 / step;
    if (const double whole = std::round(rate); whole >= 1.0 && onGrid(whole, 1e-2))
        rate = whole;
    else if (!onGrid(rate, 1e-3))
        return 0.0;
    if (rate > 240.0) return 0.0;
    if (rate < 24.0)
        rate *= std::ceil(24.0 / rate - 1e-9);  // sparse keys: a multiple keeps them on the grid
    return rate;
}

// The value of key k (the middle of a cubic-spline triple).
const glm::dvec3& keyValue(const core::Channel<glm::dvec3>& c, size_t k) {
    return c.interpolation == core::ChannelInterpolation::CubicSpline ? c.values[3 * k + 1]
                                                                      : c.values[k];
}

bool uniform(const glm::dvec3& s) {
    const double tolerance = 1e-6 * std::max({1.0, std::abs(s.x), std::abs(s.y), std::abs(s.z)});
    return std::abs(s.x - s.y) <= tolerance && std::abs(s.x - s.z) <= tolerance;
}

bool differs(const glm::dvec3& a, const glm::dvec3& b) {
    const double tolerance = 1e-6 * std::max({1.0, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
    return std::abs(a.x - b.x) > tolerance || std::abs(a.y - b.y) > tolerance ||
           std::abs(a.z - b.z) > tolerance;
}

}  // namespace

bool checkClipLength(const ClipReport& clip, core::Report& report, const std::string& file) {
    // File data reach integers (the key grid) only through this check (bad-inputs: a mutated
    // key time of 1e30 ticks once overflowed a frame count).
    if (std::isfinite(clip.durationSeconds) && clip.durationSeconds <= kMaxClipSeconds) return true;
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "%.3g s (key times up to %.3g ticks at %.3g ticks/s)",
                  clip.durationSeconds, clip.endTicks, clip.ticksPerSecond);
    report.warning(file, 0,
                   "clip '" + clip.name + "' lasts " + numbers + ", more than " +
                       std::to_string(static_cast<long long>(kMaxClipSeconds)) + " s; skipped");
    return false;
}

float chooseKeyRate(const core::RawClip& raw, const ImportOptions& options, ClipReport& clip,
                    core::Report& report, const std::string& file) {
    const double detected = options.keyRate > 0.0f ? 0.0 : gridRate(changingKeyTimes(raw));
    double rate = options.keyRate > 0.0f ? options.keyRate
                                         : (detected > 0.0 ? detected : kDefaultClipKeyRate);
    clip.keyRateFromKeys = detected > 0.0;
    // The grid (duration * rate + 1 keys, times the joints) is what resampling the clip to
    // world poses would produce (seed export, glTF export): bounded like memory is.
    const double joints = std::max<double>(1.0, double(raw.jointNodes.size()));
    const double maxKeys = std::max(2.0, std::floor(double(options.maxClipSamples) / joints));
    if (raw.duration * rate + 1.0 > maxKeys) {
        rate = (maxKeys - 1.0) / raw.duration;
        clip.keyRateFromKeys = false;
        report.warning(file, 0,
                       "clip '" + clip.name +
                           "' is long: its key rate (timeline steps, export) is " +
                           std::to_string(rate) + "/s");
    }
    clip.keyRate = static_cast<float>(rate);
    return clip.keyRate;
}

void describeScale(const std::vector<core::ClipNode>& nodes, ClipReport& clip) {
    for (const core::ClipNode& n : nodes) {
        bool animated = false;
        bool nonUniform = !uniform(n.rest.scale) && n.scale.empty();
        for (size_t k = 0; k < n.scale.times.size(); ++k) {
            animated = animated || differs(keyValue(n.scale, k), keyValue(n.scale, 0));
            nonUniform = nonUniform || !uniform(keyValue(n.scale, k));
        }
        clip.nonUniformScale = clip.nonUniformScale || nonUniform;
        if (!animated) continue;
        if (clip.scaledNodes++ == 0) clip.firstScaledNode = n.name;
    }
}

}  // namespace import::internal
