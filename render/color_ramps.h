#pragma once
// The colours of the overlay display modes, on the CPU. shaders/skinner.frag computes the
// same ones on the GPU (keep both in sync; tst_render_image checks rendered pixels against
// these functions, so a drift shows up as a failing test; tst_render_scalar does the same
// for the scalar ramps).

#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace render {

// Colour of a zero weight in the heatmap: a neutral mid grey, clearly apart from the
// ramp's dark purple start (weights from kWeightFadeBand up).
inline constexpr glm::vec3 kZeroWeightColor{0.42f, 0.42f, 0.44f};

// Viridis (Smith & van der Walt, matplotlib 2015): perceptually uniform, readable in grey
// and by colour-blind viewers. 11 stops, linear in between; t clamped to [0, 1].
glm::vec3 viridis(float t);

// The weights over which the heatmap fades from viridis into kZeroWeightColor.
inline constexpr float kWeightFadeBand = 0.05f;

// Heatmap colour of a weight: viridis(w), faded into kZeroWeightColor below kWeightFadeBand
// (smoothstep; kZeroWeightColor at w <= 0). The fade makes the colour continuous at w = 0:
// the weight is interpolated across each triangle, and a step to grey where it reaches 0
// drew the influence's edge as jagged triangle facets. shaders/skinner.frag mirrors it.
glm::vec3 weightColor(float weight);

// Dominant-joint colours. A categorical palette of kJointPaletteSize well-separated colours
// (Tableau 10 without its grey, then three lighter ones; Stone, Tableau 2016) is dealt out
// over the skeleton so that neighbours differ: each joint, in joint order (parents first),
// takes, of the colours its parent, its grandparent and its siblings coloured before it do
// not have, the least used so far: the regions that meet on the mesh (a joint and its
// parent, children or siblings) never share a colour, and all twelve colours are used.
// (Golden-ratio hue steps by index gave two cyans to joints 5, 8 or 13 apart, which are often
// neighbours.)
inline constexpr int kJointPaletteSize = 12;
// The shader's table holds this many joints; joints past it get jointColor().
inline constexpr int kJointColorTableSize = 128;
glm::vec3 paletteColor(int slot);  // slot in 0..kJointPaletteSize - 1
// Per joint of `parents` (-1 for a root; parents before children): its palette slot.
std::vector<int> jointPaletteSlots(std::span<const int> parents);
// Per joint: paletteColor(jointPaletteSlots()) for the first kJointColorTableSize joints,
// jointColor() past them.
std::vector<glm::vec3> jointColors(std::span<const int> parents);

// A hue per joint index (golden-ratio steps): the dominant-joint colour of joints past the
// shader's table.
glm::vec3 jointColor(int joint);

// Colour of a vertex's non-zero influence count (0..4, more saturates).
glm::vec3 influenceCountColor(int count);

// |sum of weights - 1| -> light grey (exact) .. red (>= 1e-2), logarithmic from 1e-6.
glm::vec3 weightErrorColor(float error);

// DisplayMode::Scalar (DrawOptions::scalars, scalarMin / scalarMax, scalarRamp).
//
// No field (empty or mis-sized DrawOptions::scalars) or a NaN value: the zero-weight grey,
// apart from both ramps (viridis has no grey; the diverging middle is near-white).
inline constexpr glm::vec3 kNoScalarColor = kZeroWeightColor;
// Sequential, value > max: a light magenta, far from every viridis colour (purple, blue,
// green, yellow) in hue and from its dark start in lightness, so clamping shows.
inline constexpr glm::vec3 kScalarAboveMaxColor{1.0f, 0.45f, 0.85f};
// Diverging, value < min / > max: the two darkest classes of ColorBrewer RdBu-11
// (#053061, #67001f), beyond the ends of the 9-class ramp below, so clamping shows.
inline constexpr glm::vec3 kDivergingBelowMinColor{5.0f / 255.0f, 48.0f / 255.0f, 97.0f / 255.0f};
inline constexpr glm::vec3 kDivergingAboveMaxColor{103.0f / 255.0f, 0.0f, 31.0f / 255.0f};

// A value counts as beyond an end (clamp colour) only when it passes it by more than
// kScalarClampTolerance * max(|min|, |max|): the GPU interpolates the value across each
// triangle, and a triangle whose vertices all sit exactly at max (a legend fitted to the
// field's largest value) would otherwise speckle with the clamp colour where rounding lands
// a hair above it (llvmpipe's perspective-correct interpolation is off by up to ~2e-5
// relative). The shader uses the same tolerance.
inline constexpr float kScalarClampTolerance = 1e-4f;

// Sequential ramp: viridis((value - min) / (max - min)) for min < value <= max,
// viridis(0) for value <= min, kScalarAboveMaxColor for value > max (beyond the tolerance;
// checked first), kNoScalarColor for NaN.
glm::vec3 sequentialScalarColor(float value, float min, float max);

// Diverging ramp: ColorBrewer RdBu, 9 classes (Cynthia Brewer, colorbrewer2.org, Apache
// 2.0 licence), reversed so blue is negative (shrink) and red positive (grow), linear
// between 9 equally spaced stops over u in [-1, 1]:
//   u = -1     #2166ac (0.129, 0.400, 0.675)    u = 0.25  #fddbc7 (0.992, 0.859, 0.780)
//   u = -0.75  #4393c3 (0.263, 0.576, 0.765)    u = 0.5   #f4a582 (0.957, 0.647, 0.510)
//   u = -0.5   #92c5de (0.573, 0.773, 0.871)    u = 0.75  #d6604d (0.839, 0.376, 0.302)
//   u = -0.25  #d1e5f0 (0.820, 0.898, 0.941)    u = 1     #b2182b (0.698, 0.094, 0.169)
//   u = 0      #f7f7f7 (0.969, 0.969, 0.969)
// where u = value / max for 0 < value <= max and u = -value / min for min <= value < 0
// (each half scaled to its own end, so an asymmetric range keeps white at 0).
// value < min: kDivergingBelowMinColor; value > max: kDivergingAboveMaxColor (both beyond
// the tolerance; min <= 0 <= max expected, else a value outside [min, max] still takes the
// clamp colour); NaN: kNoScalarColor.
glm::vec3 divergingScalarColor(float value, float min, float max);

}  // namespace render
