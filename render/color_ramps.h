#pragma once
// The colours of the overlay display modes, on the CPU. shaders/skinner.frag computes the
// same ones on the GPU (keep both in sync; tst_render_image checks rendered pixels against
// these functions, so a drift shows up as a failing test).

#include <glm/vec3.hpp>

namespace render {

// Colour of a zero weight in the heatmap: a neutral mid grey, clearly apart from the
// ramp's dark purple start, so "no influence" never reads as "a little influence".
inline constexpr glm::vec3 kZeroWeightColor{0.42f, 0.42f, 0.44f};

// Viridis (Smith & van der Walt, matplotlib 2015): perceptually uniform, readable in grey
// and by colour-blind viewers. 11 stops, linear in between; t clamped to [0, 1].
glm::vec3 viridis(float t);

// Heatmap colour of a weight: kZeroWeightColor for w <= 0, else viridis(w).
glm::vec3 weightColor(float weight);

// Distinct colour per joint for the dominant-joint mode (golden-ratio hue steps).
glm::vec3 jointColor(int joint);

// Colour of a vertex's non-zero influence count (0..4, more saturates).
glm::vec3 influenceCountColor(int count);

// |sum of weights - 1| -> light grey (exact) .. red (>= 1e-2), logarithmic from 1e-6.
glm::vec3 weightErrorColor(float error);

}  // namespace render
