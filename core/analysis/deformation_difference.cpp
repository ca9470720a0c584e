#include "core/analysis/deformation_difference.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/assert.h"

namespace core {

namespace {

double distance(const glm::vec3& a, const glm::vec3& b) {
    return glm::length(glm::dvec3(a) - glm::dvec3(b));
}

// Accumulates distances one by one into the summary (the two differenceStats() overloads
// share it, so they agree on ties and on the threshold test).
struct StatsAccumulator {
    double threshold = 0.0;
    double sumSquares = 0.0;
    DifferenceStats stats;

    void add(double d) {
        // Strictly greater keeps the lowest index on ties; the first vertex always counts
        // (a maximum of 0 still has a vertex).
        if (d > stats.maxDistance || stats.worstVertex < 0) {
            stats.maxDistance = d;
            stats.worstVertex = stats.vertexCount;
        }
        if (d > threshold) ++stats.aboveThreshold;
        sumSquares += d * d;
        ++stats.vertexCount;
    }

    DifferenceStats finish() {
        if (stats.vertexCount > 0) stats.rmsDistance = std::sqrt(sumSquares / stats.vertexCount);
        return stats;
    }
};

}  // namespace

void vertexDistances(std::span<const glm::vec3> a, std::span<const glm::vec3> b,
                     std::span<float> distances) {
    SKIN_ASSERT(a.size() == b.size() && a.size() == distances.size(),
                "core::vertexDistances(): a, b and distances differ in size");
    for (std::size_t i = 0; i < a.size(); ++i) distances[i] = float(distance(a[i], b[i]));
}

DifferenceStats differenceStats(std::span<const float> distances, double threshold) {
    StatsAccumulator acc{threshold, 0.0, {}};
    for (float d : distances) acc.add(double(d));
    return acc.finish();
}

DifferenceStats differenceStats(std::span<const glm::vec3> a, std::span<const glm::vec3> b,
                                double threshold) {
    SKIN_ASSERT(a.size() == b.size(), "core::differenceStats(): a and b differ in size");
    StatsAccumulator acc{threshold, 0.0, {}};
    for (std::size_t i = 0; i < a.size(); ++i) acc.add(distance(a[i], b[i]));
    return acc.finish();
}

std::vector<double> scanTimes(const Animation& clip, bool looping) {
    const std::span<const double> keys = clip.keyTimes();
    if (keys.size() <= 1) return {0.0};
    std::vector<double> times;
    times.reserve(2 * keys.size() + 1);
    for (std::size_t k = 0; k < keys.size(); ++k) {
        times.push_back(keys[k]);
        if (k + 1 < keys.size()) times.push_back(0.5 * (keys[k] + keys[k + 1]));
    }
    // A seed clip loops one key interval past its last key (the last key blends back into
    // the first): that blend is only seen when looping.
    const double loopEnd = clip.duration(true);
    if (looping && loopEnd > clip.duration(false) && loopEnd > keys.back())
        times.push_back(0.5 * (keys.back() + loopEnd));
    return times;
}

}  // namespace core
