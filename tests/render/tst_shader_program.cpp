// Shader building: every variant of the shipped shaders compiles and links; a shader that
// does not compile gives an error naming the file, the variant and the compiler log, and
// leaves the previous program in place (hot reload keeps the last good one).

#include <QOpenGLContext>
#include <QtTest>

#include "gl_test_support.h"
#include "render/compute_skinner.h"
#include "render/shader_program.h"
#include "render/skinner_program.h"

class TstShaderProgram : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { SKIN_REQUIRE_GL(m_context); }

    void composesVersionAndDefines() {
        const render::ShaderSource source{"shaders/x.vert", "void main() {}\n"};
        const QByteArray text = render::composeShaderText(source, {"MODE_WEIGHTS", "MAX_JOINTS 64"});
        QVERIFY(text.startsWith("#version 330 core\n#define MODE_WEIGHTS\n#define MAX_JOINTS 64\n#line 1\n"));
        QVERIFY(text.endsWith("void main() {}\n"));
        QVERIFY(render::composeShaderText(source, {}, 430).startsWith("#version 430 core\n#line 1\n"));
    }

    void paletteDefines() {
        render::SkinnerVariant variant;
        variant.skinning = render::ShaderSkinning::Palette;
        variant.maxJoints = 128;
        QCOMPARE(render::skinnerDefines(variant), QStringList({"PALETTE_SKINNING", "MAX_JOINTS 128"}));
        variant.skinning = render::ShaderSkinning::Streamed;
        QCOMPARE(render::skinnerDefines(variant), QStringList());
    }

    // The compute skinner builds where the context has 4.3 (llvmpipe: 4.5), and says why
    // not where it has not.
    void computeShaderBuilds() {
        QOpenGLContext* context = QOpenGLContext::currentContext();
        if (context->format().version() < qMakePair(4, 3)) {
            QString error;
            render::ComputeSkinner skinner;
            QVERIFY(!skinner.create(core::SkinnedMesh(), 64, &error));
            QVERIFY2(error.startsWith("needs OpenGL 4.3 compute shaders; this context is 3."), qPrintable(error));
            return;
        }
        render::ProgramDesc desc;
        QString error;
        desc.compute.emplace();
        QVERIFY(render::loadShaderFile("skinner.comp", *desc.compute, &error));
        desc.version = 430;
        desc.defines = {"MAX_JOINTS 64", "LOCAL_SIZE 64"};
        render::ShaderProgram program;
        QVERIFY2(program.build(desc, &error), qPrintable(error));
        QVERIFY(program.uniformLocation("u_vertexCount") >= 0);
    }

    void everySkinnerVariantBuilds_data() {
        using render::ShaderSkinning;
        QTest::addColumn<int>("skinning");
        QTest::addColumn<int>("mode");
        QTest::addColumn<bool>("wire");
        QTest::addColumn<bool>("feedback");
        const std::pair<ShaderSkinning, const char*> kinds[] = {
            {ShaderSkinning::Seed, "gpu"}, {ShaderSkinning::Palette, "palette"}, {ShaderSkinning::Streamed, "cpu"}};
        for (const auto& [skinning, name] : kinds) {
            for (int mode = 0; mode <= int(render::DisplayMode::WeightError); ++mode)
                QTest::addRow("%s-%s", name, render::toString(render::DisplayMode(mode)))
                    << int(skinning) << mode << false << false;
            QTest::addRow("%s-wireframe-pass", name) << int(skinning) << 1 << true << false;
        }
        QTest::newRow("gpu-feedback") << int(ShaderSkinning::Seed) << 0 << false << true;
        QTest::newRow("palette-feedback") << int(ShaderSkinning::Palette) << 0 << false << true;
    }

    void everySkinnerVariantBuilds() {
        QFETCH(int, skinning);
        QFETCH(int, mode);
        QFETCH(bool, wire);
        QFETCH(bool, feedback);
        render::SkinnerVariant variant;
        variant.skinning = render::ShaderSkinning(skinning);
        variant.mode = render::DisplayMode(mode);
        variant.wireframePass = wire;
        variant.feedback = feedback;
        render::ShaderProgram program;
        QString error;
        QVERIFY2(render::buildSkinnerProgram(variant, program, &error), qPrintable(error));
        QVERIFY(program.isLinked());
    }

    void brokenShaderNamesFileAndLog() {
        render::ProgramDesc desc;
        QString error;
        QVERIFY(render::loadShaderFile("skinner.frag", desc.fragment, &error));
        // Goes through the same loader path as the real files, only the text is broken.
        desc.vertex = {"shaders/broken.vert", "void main() {\n    gl_Position = vec4(undeclared, 1.0);\n}\n"};
        desc.defines = {"GPU_SKINNING"};
        render::ShaderProgram program;
        QVERIFY(!program.build(desc, &error));
        QVERIFY(!program.isLinked());
        qInfo("%s", qPrintable(error));
        QVERIFY2(error.startsWith("shaders/broken.vert [GPU_SKINNING]: compile failed:\n"), qPrintable(error));
        QVERIFY2(error.contains("undeclared"), qPrintable(error));  // the driver's log is in it
        QVERIFY2(error.contains("2"), qPrintable(error));           // ... with the file's line
    }

    void failedRebuildKeepsOldProgram() {
        render::ShaderProgram program;
        QString error;
        QVERIFY2(render::buildSkinnerProgram({}, program, &error), qPrintable(error));
        const unsigned id = program.programId();
        render::ProgramDesc broken;
        QVERIFY(render::loadShaderFile("skinner.frag", broken.fragment, &error));
        broken.vertex = {"shaders/skinner.vert", "void main() { syntax error }\n"};
        QVERIFY(!program.build(broken, &error));
        QVERIFY(program.isLinked());
        QCOMPARE(program.programId(), id);
    }

    void missingFileIsNamed() {
        render::ShaderSource source;
        QString error;
        QVERIFY(!render::loadShaderFile("nope.vert", source, &error));
        QVERIFY2(error.contains("shaders/nope.vert"), qPrintable(error));
    }

private:
    render::OffscreenContext m_context;
};

SKIN_GL_TEST_MAIN(TstShaderProgram)
#include "tst_shader_program.moc"
