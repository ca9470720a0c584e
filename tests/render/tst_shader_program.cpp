// Shader building: every variant of the shipped shaders compiles and links; a shader that
// does not compile gives an error naming the file, the variant and the compiler log, and
// leaves the previous program in place (hot reload keeps the last good one).

#include <QtTest>

#include "gl_test_support.h"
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
    }

    void everySkinnerVariantBuilds_data() {
        QTest::addColumn<bool>("gpu");
        QTest::addColumn<int>("mode");
        QTest::addColumn<bool>("wire");
        QTest::addColumn<bool>("feedback");
        for (bool gpu : {true, false})
            for (int mode = 0; mode <= int(render::DisplayMode::WeightError); ++mode)
                QTest::addRow("%s-%s", gpu ? "gpu" : "cpu", render::toString(render::DisplayMode(mode)))
                    << gpu << mode << false << false;
        QTest::newRow("gpu-wireframe-pass") << true << 1 << true << false;
        QTest::newRow("cpu-wireframe-pass") << false << 1 << true << false;
        QTest::newRow("gpu-feedback") << true << 0 << false << true;
    }

    void everySkinnerVariantBuilds() {
        QFETCH(bool, gpu);
        QFETCH(int, mode);
        QFETCH(bool, wire);
        QFETCH(bool, feedback);
        render::SkinnerVariant variant;
        variant.gpuSkinning = gpu;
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
