#include "render/skinner_program.h"

#include "render/joint_block.h"

namespace render {

QStringList skinnerDefines(const SkinnerVariant& variant) {
    QStringList defines;
    if (variant.gpuSkinning) {
        defines << QStringLiteral("GPU_SKINNING") << QStringLiteral("MAX_JOINTS %1").arg(variant.maxJoints);
    }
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
    if (variant.gpuSkinning) program.bindUniformBlock("Joints", kJointBlockBinding);
    return true;
}

}  // namespace render
