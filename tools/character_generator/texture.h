#pragma once
// The character's texture and UV mapping.
//
// UVs are a front projection of the T-pose: u = (x + 0.9) / 1.8, v = (y + 0.025) / 1.8
// (v = 0 at the bottom row of the image, the OpenGL convention). It has no seam, so every
// vertex has one UV and the mesh stays watertight; front and back share the texture and the
// sides are stretched horizontally. The image colours each body part (left side warm, right
// side cool) under a checker of 32 x 32 squares (5.6 cm) with a grid line every 4 squares,
// so stretching and twisting show up at a glance.

#include <QImage>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "implicit_body.h"

namespace chargen {

glm::vec2 uvOf(const glm::dvec3& p);

// kTextureSize x kTextureSize, RGB.
inline constexpr int kTextureSize = 1024;
QImage makeTexture(const Body& body);

}  // namespace chargen
