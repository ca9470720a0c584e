#pragma once
// The variants of shaders/skinner.vert + skinner.frag and how to build one. A variant is a
// set of #defines, never a copy of the shader (conventions item 9).

#include <QString>
#include <QStringList>

#include "render/render_options.h"
#include "render/shader_program.h"

namespace render {

struct SkinnerVariant {
    // Where the vertex shader gets deformed vertices from: empty for attributes 8/9 (filled
    // by a CPU backend or a compute skinner), else the method's #defines
    // (GpuDeformer::shaderDefines(): the method's define, MAX_JOINTS, JOINT_VEC4S), which
    // make it deform in the shader with shaders/skinning.glsl.
    QStringList skinning;
    DisplayMode mode = DisplayMode::Shaded;
    bool wireframePass = false;  // WIREFRAME_PASS: flat edge colour
    bool feedback = false;       // link with the transform feedback varyings

    bool skinsInShader() const { return !skinning.isEmpty(); }
    friend bool operator==(const SkinnerVariant&, const SkinnerVariant&) = default;
};

// The #define lines of `variant`, e.g. {"SKIN_IN_SHADER", "SEED_SKINNING", "MAX_JOINTS 64",
// "JOINT_VEC4S 3", "MODE_WEIGHTS"}.
QStringList skinnerDefines(const SkinnerVariant& variant);

// Loads shaders/skinning.glsl followed by `file` (skinner.vert or skinner.comp) as one
// source; "#line 1" between them keeps compiler messages on `file`'s own line numbers.
bool loadSkinningShader(const QString& file, ShaderSource& out, QString* error);

// Loads skinner.vert/.frag and builds `variant` into `program` (context current). The
// Joints block, when there is one, is bound to kJointBlockBinding and u_texture to unit 0.
// False with *error naming the file, the variant and the compiler log.
bool buildSkinnerProgram(const SkinnerVariant& variant, ShaderProgram& program, QString* error);

}  // namespace render
