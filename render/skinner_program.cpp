#include "render/skinner_program.h"

#include "render/joint_block.h"

namespace render {

QStringList skinnerDefines(const SkinnerVariant& variant) {
    QStringList defines;
    if (variant.skinsInShader()) defines << QStringLiteral("SKIN_IN_SHADER") << variant.skinning;
    switch (variant.mode) {
        case DisplayMode::Weights:
            defines << QStringLiteral("MODE_WEIGHTS");
            break;
        case DisplayMode::Dominant:
            defines << QStringLiteral("MODE_DOMINANT");
            break;
        case DisplayMode::Influences:
            defines << QStringLiteral("MODE_INFLUENCES");
            break;
        case DisplayMode::WeightError:
            defines << QStringLiteral("MODE_WEIGHT_ERROR");
            break;
        case DisplayMode::Scalar:
            defines << QStringLiteral("MODE_SCALAR");
            break;
        case DisplayMode::Shaded:
        case DisplayMode::Wireframe:
            break;  // wireframe = shaded + a WIREFRAME_PASS variant
    }
    if (variant.wireframePass) defines << QStringLiteral("WIREFRAME_PASS");
    return defines;
}

bool loadSkinningShader(const QString& file, ShaderSource& out, QString* error) {
    ShaderSource library;
    if (!loadShaderFile(QStringLiteral("skinning.glsl"), library, error) ||
        !loadShaderFile(file, out, error))
        return false;
    out.name = library.name + QStringLiteral(" + ") + out.name;
    out.text = library.text + QByteArrayLiteral("\n#line 1\n") + out.text;
    return true;
}

bool buildSkinnerProgram(const SkinnerVariant& variant, ShaderProgram& program, QString* error) {
    ProgramDesc desc;
    const bool loaded = variant.skinsInShader()
                            ? loadSkinningShader(QStringLiteral("skinner.vert"), desc.vertex, error)
                            : loadShaderFile(QStringLiteral("skinner.vert"), desc.vertex, error);
    if (!loaded || !loadShaderFile(QStringLiteral("skinner.frag"), desc.fragment, error))
        return false;
    desc.defines = skinnerDefines(variant);
    if (variant.feedback) desc.feedbackVaryings = {"tf_position", "tf_normal"};
    if (!program.build(desc, error)) return false;
    program.bind();
    program.setUniform("u_texture", 0);
    if (variant.skinsInShader()) program.bindUniformBlock("Joints", kJointBlockBinding);
    return true;
}

}  // namespace render
