// Shader building: every variant of the shipped shaders compiles and links; a shader that
// does not compile gives an error naming the file, the variant and the compiler log, and
// leaves the previous program in place (hot reload keeps the last good one).

#include <QOpenGLContext>
#include <QtTest>

#include "gl_test_support.h"
#include "render/compute_skinner.h"
#include "render/gpu_methods.h"
#include "render/shader_program.h"
#include "render/skinner_program.h"

class TstShaderProgram : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { SKIN_REQUIRE_GL(m_context); }

    void composesVersionAndDefines() {
        const render::ShaderSource source{"shaders/x.vert", "void main() {}\n"};
        const QByteArray text =
            render::composeShaderText(source, {"MODE_WEIGHTS", "MAX_JOINTS 64"});
        QVERIFY(text.startsWith(
            "#version 330 core\n#define MODE_WEIGHTS\n#define MAX_JOINTS 64\n#line 1\n"));
        QVERIFY(text.endsWith("void main() {}\n"));
        QVERIFY(
            render::composeShaderText(source, {}, 430).startsWith("#version 430 core\n#line 1\n"));
    }

    void paletteDefines() {
        render::SkinnerVariant variant;
        variant.skinning = {"PALETTE_SKINNING", "MAX_JOINTS 128", "JOINT_VEC4S 4"};
        QCOMPARE(render::skinnerDefines(variant), QStringList({"SKIN_IN_SHADER", "PALETTE_SKINNING",
                                                               "MAX_JOINTS 128", "JOINT_VEC4S 4"}));
        variant.skinning = {};
        QCOMPARE(render::skinnerDefines(variant), QStringList());
    }

    // The compute skinner builds for every compute row where the context has 4.3
    // (llvmpipe: 4.5), and says why not where it has not.
    void computeShaderBuilds_data() { rows(render::GpuStage::Compute); }
    void computeShaderBuilds() {
        QFETCH(QString, backend);
        const render::GpuMethodRow& row = *render::findGpuMethodRow(backend.toStdString());
        QOpenGLContext* context = QOpenGLContext::currentContext();
        if (context->format().version() < qMakePair(4, 3)) {
            QString error;
            render::ComputeSkinner skinner;
            QVERIFY(!skinner.create(core::SkinnedMesh(), defines(row), &error));
            QVERIFY2(error.startsWith("needs OpenGL 4.3 compute shaders; this context is 3."),
                     qPrintable(error));
            return;
        }
        render::ProgramDesc desc;
        QString error;
        desc.compute.emplace();
        QVERIFY(render::loadSkinningShader("skinner.comp", *desc.compute, &error));
        desc.version = 430;
        desc.defines = defines(row) << "LOCAL_SIZE 64";
        render::ShaderProgram program;
        QVERIFY2(program.build(desc, &error), qPrintable(error));
        QVERIFY(program.uniformLocation("u_vertexCount") >= 0);
    }

    // Every vertex-shader row (its method in the shader) and the streamed variant, in every
    // display mode, as a wireframe pass and for transform feedback.
    void everySkinnerVariantBuilds_data() {
        QTest::addColumn<QStringList>("skinning");
        QTest::addColumn<int>("mode");
        QTest::addColumn<bool>("wire");
        QTest::addColumn<bool>("feedback");
        std::vector<std::pair<QStringList, std::string>> kinds{{QStringList(), "streamed"}};
        for (const render::GpuMethodRow& row : render::gpuMethodRows())
            if (row.stage == render::GpuStage::VertexShader)
                kinds.push_back({defines(row), row.info.name});
        for (const auto& [skinning, name] : kinds) {
            for (int mode = 0; mode <= int(render::DisplayMode::Scalar); ++mode)
                QTest::addRow("%s-%s", name.c_str(), render::toString(render::DisplayMode(mode)))
                    << skinning << mode << false << false;
            QTest::addRow("%s-wireframe-pass", name.c_str()) << skinning << 1 << true << false;
            QTest::addRow("%s-feedback", name.c_str()) << skinning << 0 << false << true;
        }
    }

    void everySkinnerVariantBuilds() {
        QFETCH(QStringList, skinning);
        QFETCH(int, mode);
        QFETCH(bool, wire);
        QFETCH(bool, feedback);
        render::SkinnerVariant variant;
        variant.skinning = skinning;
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
        desc.vertex = {"shaders/broken.vert",
                       "void main() {\n    gl_Position = vec4(undeclared, 1.0);\n}\n"};
        desc.defines = {"SKIN_IN_SHADER"};
        render::ShaderProgram program;
        QVERIFY(!program.build(desc, &error));
        QVERIFY(!program.isLinked());
        qInfo("%s", qPrintable(error));
        QVERIFY2(error.startsWith("shaders/broken.vert [SKIN_IN_SHADER]: compile failed:\n"),
                 qPrintable(error));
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
    // The method's #defines for a 64-joint block.
    static QStringList defines(const render::GpuMethodRow& row) {
        return {QString(row.define), "MAX_JOINTS 64",
                QString("JOINT_VEC4S %1").arg(row.info.module->floatsPerJoint / 4)};
    }

    static void rows(render::GpuStage stage) {
        QTest::addColumn<QString>("backend");
        for (const render::GpuMethodRow& row : render::gpuMethodRows())
            if (row.stage == stage)
                QTest::newRow(row.info.name.c_str()) << QString::fromStdString(row.info.name);
    }

    render::OffscreenContext m_context;
};

SKIN_GL_TEST_MAIN(TstShaderProgram)
#include "tst_shader_program.moc"
