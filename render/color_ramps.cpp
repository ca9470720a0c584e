#include "render/color_ramps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>

namespace render {
namespace {

// Sampled from matplotlib's viridis at t = 0, 0.1, ..., 1 (CC0).
constexpr std::array<glm::vec3, 11> kViridis{{
    {0.267004f, 0.004874f, 0.329415f},
    {0.282623f, 0.140926f, 0.457517f},
    {0.253935f, 0.265254f, 0.529983f},
    {0.206756f, 0.371758f, 0.553117f},
    {0.163625f, 0.471133f, 0.558148f},
    {0.127568f, 0.566949f, 0.550556f},
    {0.134692f, 0.658636f, 0.517649f},
    {0.266941f, 0.748751f, 0.440573f},
    {0.477504f, 0.821444f, 0.318195f},
    {0.741388f, 0.873449f, 0.149561f},
    {0.993248f, 0.906157f, 0.143936f},
}};

// ColorBrewer RdBu, 9 classes, from blue (u = -1) through #f7f7f7 to red (u = 1).
constexpr std::array<glm::vec3, 9> kRdBu{{
    {33.0f / 255.0f, 102.0f / 255.0f, 172.0f / 255.0f},   // #2166ac
    {67.0f / 255.0f, 147.0f / 255.0f, 195.0f / 255.0f},   // #4393c3
    {146.0f / 255.0f, 197.0f / 255.0f, 222.0f / 255.0f},  // #92c5de
    {209.0f / 255.0f, 229.0f / 255.0f, 240.0f / 255.0f},  // #d1e5f0
    {247.0f / 255.0f, 247.0f / 255.0f, 247.0f / 255.0f},  // #f7f7f7
    {253.0f / 255.0f, 219.0f / 255.0f, 199.0f / 255.0f},  // #fddbc7
    {244.0f / 255.0f, 165.0f / 255.0f, 130.0f / 255.0f},  // #f4a582
    {214.0f / 255.0f, 96.0f / 255.0f, 77.0f / 255.0f},    // #d6604d
    {178.0f / 255.0f, 24.0f / 255.0f, 43.0f / 255.0f},    // #b2182b
}};

// u in [-1, 1] -> kRdBu, linear between stops.
glm::vec3 rdBu(float u) {
    const float s = (std::clamp(u, -1.0f, 1.0f) + 1.0f) * 4.0f;
    const int i = std::min(static_cast<int>(s), 7);
    return glm::mix(kRdBu[static_cast<size_t>(i)], kRdBu[static_cast<size_t>(i) + 1],
                    s - static_cast<float>(i));
}

glm::vec3 hsv(float h, float s, float v) {
    const glm::vec3 k = glm::clamp(
        glm::abs(glm::fract(glm::vec3(h) + glm::vec3(1.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f -
                 3.0f) -
            1.0f,
        0.0f, 1.0f);
    return v * glm::mix(glm::vec3(1.0f), k, s);
}

}  // namespace

glm::vec3 viridis(float t) {
    const float s = std::clamp(t, 0.0f, 1.0f) * 10.0f;
    const int i = std::min(static_cast<int>(s), 9);
    return glm::mix(kViridis[static_cast<size_t>(i)], kViridis[static_cast<size_t>(i) + 1],
                    s - static_cast<float>(i));
}

glm::vec3 weightColor(float weight) {
    if (weight <= 0.0f) return kZeroWeightColor;
    const float t = std::clamp(weight / kWeightFadeBand, 0.0f, 1.0f);
    return glm::mix(kZeroWeightColor, viridis(weight), t * t * (3.0f - 2.0f * t));  // smoothstep
}

glm::vec3 paletteColor(int slot) {
    constexpr std::array<glm::vec3, kJointPaletteSize> kPalette{{
        {0x1f / 255.0f, 0x77 / 255.0f, 0xb4 / 255.0f},  // blue
        {0xff / 255.0f, 0x7f / 255.0f, 0x0e / 255.0f},  // orange
        {0x2c / 255.0f, 0xa0 / 255.0f, 0x2c / 255.0f},  // green
        {0xd6 / 255.0f, 0x27 / 255.0f, 0x28 / 255.0f},  // red
        {0x94 / 255.0f, 0x67 / 255.0f, 0xbd / 255.0f},  // purple
        {0x8c / 255.0f, 0x56 / 255.0f, 0x4b / 255.0f},  // brown
        {0xe3 / 255.0f, 0x77 / 255.0f, 0xc2 / 255.0f},  // pink
        {0xbc / 255.0f, 0xbd / 255.0f, 0x22 / 255.0f},  // olive
        {0x17 / 255.0f, 0xbe / 255.0f, 0xcf / 255.0f},  // cyan
        {0xff / 255.0f, 0xbb / 255.0f, 0x78 / 255.0f},  // light orange
        {0x98 / 255.0f, 0xdf / 255.0f, 0x8a / 255.0f},  // light green
        {0xc5 / 255.0f, 0xb0 / 255.0f, 0xd5 / 255.0f},  // light purple
    }};
    return kPalette[static_cast<size_t>(std::clamp(slot, 0, kJointPaletteSize - 1))];
}

std::vector<int> jointPaletteSlots(std::span<const int> parents) {
    const size_t n = parents.size();
    std::vector<int> slots(n, 0);
    std::array<int, kJointPaletteSize> used{};
    // Per parent (group 0: the roots), the colours its children took so far: siblings in
    // O(1) each, not a scan of every earlier joint (skeletons go up to kMaxJoints joints).
    std::vector<std::array<bool, kJointPaletteSize>> siblingColors(n + 1);
    for (size_t j = 0; j < n; ++j) {
        const int parent = parents[j];
        const bool hasParent = parent >= 0 && static_cast<size_t>(parent) < n;
        std::array<bool, kJointPaletteSize> taken =
            siblingColors[hasParent ? size_t(parent) + 1 : 0];
        const auto take = [&](int joint) {
            if (joint >= 0 && static_cast<size_t>(joint) < j)
                taken[size_t(slots[size_t(joint)])] = true;
        };
        take(parent);
        if (hasParent) take(parents[size_t(parent)]);
        // Of the free colours the least used so far, so that all twelve are dealt out (the
        // first free one gave most joints the same three). More neighbours than colours (a
        // joint with a dozen children): the least used of all.
        int chosen = -1;
        for (int c = 0; c < kJointPaletteSize; ++c)
            if (!taken[size_t(c)] && (chosen < 0 || used[size_t(c)] < used[size_t(chosen)]))
                chosen = c;
        if (chosen < 0)
            chosen = static_cast<int>(std::min_element(used.begin(), used.end()) - used.begin());
        slots[j] = chosen;
        ++used[size_t(chosen)];
        siblingColors[hasParent ? size_t(parent) + 1 : 0][size_t(chosen)] = true;
    }
    return slots;
}

std::vector<glm::vec3> jointColors(std::span<const int> parents) {
    const std::vector<int> slots = jointPaletteSlots(parents);
    std::vector<glm::vec3> colors(parents.size());
    for (size_t j = 0; j < colors.size(); ++j)
        colors[j] = j < size_t(kJointColorTableSize) ? paletteColor(slots[j])
                                                     : jointColor(static_cast<int>(j));
    return colors;
}

glm::vec3 jointColor(int joint) {
    return hsv(std::fmod(static_cast<float>(joint) * 0.618034f, 1.0f), 0.65f, 0.95f);
}

glm::vec3 influenceCountColor(int count) {
    constexpr std::array<glm::vec3, 5> kColors{{{0.1f, 0.1f, 0.1f},
                                                {0.26f, 0.46f, 0.86f},
                                                {0.30f, 0.74f, 0.36f},
                                                {0.96f, 0.70f, 0.20f},
                                                {0.86f, 0.22f, 0.20f}}};
    return kColors[static_cast<size_t>(std::clamp(count, 0, 4))];
}

glm::vec3 weightErrorColor(float error) {
    const float t = std::clamp((std::log10(std::max(error, 1e-12f)) + 6.0f) / 4.0f, 0.0f, 1.0f);
    return glm::mix(glm::vec3(0.78f, 0.78f, 0.76f), glm::vec3(0.90f, 0.10f, 0.08f), t);
}

// How far beyond an end a value must lie to count as clamped.
float clampTolerance(float min, float max) {
    return kScalarClampTolerance * std::max(std::abs(min), std::abs(max));
}

glm::vec3 sequentialScalarColor(float value, float min, float max) {
    if (std::isnan(value)) return kNoScalarColor;
    if (value > max + clampTolerance(min, max)) return kScalarAboveMaxColor;
    if (!(value > min)) return viridis(0.0f);
    // value > min, so t > 0; max == min (within the tolerance) gives +inf, clamped to 1.
    return viridis((value - min) / (max - min));
}

glm::vec3 divergingScalarColor(float value, float min, float max) {
    if (std::isnan(value)) return kNoScalarColor;
    const float tolerance = clampTolerance(min, max);
    if (value > max + tolerance) return kDivergingAboveMaxColor;
    if (value < min - tolerance) return kDivergingBelowMinColor;
    // Within the tolerance of an end u may pass +-1 (or be +-inf at max or min = 0): rdBu
    // clamps it to the end stop.
    if (value > 0.0f) return rdBu(value / max);
    if (value < 0.0f) return rdBu(-value / min);
    return rdBu(0.0f);
}

}  // namespace render
