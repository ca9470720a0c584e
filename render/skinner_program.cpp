#include "render/skinner_program.h"

#include "render/joint_block.h"
#include "render/matrix_palette.h"

namespace render {

QStringList skinnerDefines(const SkinnerVariant& variant) {
    QStringList defines;
    switch (variant.skinning) {
        case ShaderSkinning::Seed: defines << QStringLiteral("GPU_SKINNING"); break;
        case ShaderSkinning::Palette: defines << QStringLiteral("PALETTE_SKINNING"); break;
        case ShaderSkinning::Streamed: break;
    }
    if (variant.skinning != ShaderSkinning::Streamed) defines << QStringLiteral("MAX_JOINTS %1").arg(variant.maxJoints);
    switch (variant.mode) {
        case DisplayMode::Weights: defines << QStringLiteral("MODE_WEIGHTS"); break;
        case DisplayMode::Dominant: defines << QStringLiteral("MODE_DOMINANT"); break;
        case DisplayMode::Influences: defines << QStringLiteral("MODE_INFLUENCES"); break;
        case DisplayMode::WeightError: defines << QStringLiteral("MODE_WEIGHT_ERROR"); break;
        case DisplayMode::Shaded:
        case DisplayMode::Wireframe: break;  // wireframe = shaded + a WIREFRAME_PASS variant
    }
    if (variant.wireframePass) defines << QStringLiteral("WIREFRAME_PASS");
    return defines;
}

bool buildSkinnerProgram(const SkinnerVariant& variant, ShaderProgram& program, QString* error) {
    ProgramDesc desc;
    if (!loadShaderFile(QStringLiteral("skinner.vert"), desc.vertex, error) ||
        !loadShaderFile(QStringLiteral("skinner.frag"), desc.fragment, error))
        return false;
    desc.defines = skinnerDefines(variant);
    if (variant.feedback) desc.feedbackVaryings = {"tf_position", "tf_normal"};
    if (!program.build(desc, error)) return false;
    program.bind();
    program.setUniform("u_texture", 0);
    if (variant.skinning == ShaderSkinning::Seed) program.bindUniformBlock("Joints", kJointBlockBinding);
    if (variant.skinning == ShaderSkinning::Palette) program.bindUniformBlock("Palette", kPaletteBlockBinding);
    return true;
}

}  // namespace render
