#pragma once
// The variants of shaders/skinner.vert + skinner.frag and how to build one. A variant is a
// set of #defines, never a copy of the shader (conventions item 9).

#include <QString>
#include <QStringList>

#include "render/render_options.h"
#include "render/shader_program.h"

namespace render {

// Where the vertex shader gets deformed vertices from.
enum class ShaderSkinning {
    Streamed,  // attributes 8/9, filled by a CPU backend or the compute skinner
    Seed,      // GPU_SKINNING: the seed formula from the Joints block (gpu-lbs-seed)
    Palette,   // PALETTE_SKINNING: blended matrices from the Palette block (gpu-lbs-palette)
};

struct SkinnerVariant {
    ShaderSkinning skinning = ShaderSkinning::Seed;
    DisplayMode mode = DisplayMode::Shaded;
    bool wireframePass = false;  // WIREFRAME_PASS: flat edge colour
    bool feedback = false;       // link with the transform feedback varyings
    int maxJoints = 64;          // MAX_JOINTS (Seed and Palette only)

    friend bool operator==(const SkinnerVariant&, const SkinnerVariant&) = default;
};

// The #define lines of `variant`, e.g. {"GPU_SKINNING", "MAX_JOINTS 64", "MODE_WEIGHTS"}.
QStringList skinnerDefines(const SkinnerVariant& variant);

// Loads skinner.vert/.frag and builds `variant` into `program` (context current). The
// uniform block, when there is one, is bound to kJointBlockBinding (Joints) or
// kPaletteBlockBinding (Palette) and u_texture to unit 0. False with *error naming the
// file, the variant and the compiler log.
bool buildSkinnerProgram(const SkinnerVariant& variant, ShaderProgram& program, QString* error);

}  // namespace render
