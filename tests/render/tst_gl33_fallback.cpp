// A machine with OpenGL 3.3 only: contexts fall back from the 4.3 request to 3.3 core,
// gpu-lbs-compute refuses with a clear message, and the other backends still deform and
// draw. The 3.3-only driver is Mesa told so (MESA_GL_VERSION_OVERRIDE=3.3, set before the
// application starts), which is what CI runs under Xvfb.

#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QtTest>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "core/test_fixtures.h"
#include "gl_test_support.h"
#include "render/context_format.h"
#include "render/gpu_backends.h"
#include "render/gpu_methods.h"
#include "render/renderer.h"
#include "test_config.h"

class TstGl33Fallback : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        qInfo("%s", qPrintable(m_context.description()));
        const auto* version = reinterpret_cast<const char*>(
            m_context.context()->functions()->glGetString(GL_VERSION));
        if (!QByteArray(version).contains("Mesa"))
            QSKIP(qPrintable(
                QStringLiteral("a 3.3-only context is made with Mesa's MESA_GL_VERSION_OVERRIDE; "
                               "this driver is %1")
                    .arg(version)));
        m_arm = fixtures::loadArm();
        core::Report report;
        auto anim =
            core::io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation",
                                        m_arm->skeleton.jointCount(), report);
        QVERIFY2(anim, report.text().c_str());
        core::sample(*anim, 0.3, {}, m_bent);
    }

    void fallsBackTo33() {
        QVERIFY(!render::computeContextAvailable());
        const QSurfaceFormat preferred = render::preferredFormat();
        QCOMPARE(preferred.version(), qMakePair(3, 3));
        QCOMPARE(preferred.profile(), QSurfaceFormat::CoreProfile);
        const QSurfaceFormat got = m_context.context()->format();
        QCOMPARE(got.version(), qMakePair(3, 3));
        QCOMPARE(got.profile(), QSurfaceFormat::CoreProfile);
    }

    void computeIsRefused_data() { rows(true); }
    void computeIsRefused() {
        QFETCH(QString, backend);
        auto compute = render::allBackends().create(backend.toStdString());
        core::Report report;
        QVERIFY(!compute->prepare(*m_arm, report));
        QVERIFY2(report.text().find(backend.toStdString() +
                                    ": needs OpenGL 4.3 compute shaders; this context is 3.3") !=
                     std::string::npos,
                 report.text().c_str());
        std::vector<glm::vec3> p(static_cast<size_t>(m_arm->mesh.vertexCount()));
        QVERIFY(!compute->skin(m_bent, p, {}));
        QVERIFY(!compute->deformInPlace(m_bent, true));
    }

    void vertexShaderBackendsStillWork_data() { rows(false); }

    void vertexShaderBackendsStillWork() {
        QFETCH(QString, backend);
        auto gpu = render::allBackends().create(backend.toStdString());
        core::Report report;
        QVERIFY2(gpu->prepare(*m_arm, report), report.text().c_str());
        const size_t n = static_cast<size_t>(m_arm->mesh.vertexCount());
        std::vector<glm::vec3> p(n), normals(n);
        QVERIFY(gpu->skin(m_bent, p, normals));
        QVERIFY(gpu->deformInPlace(m_bent, true));
        std::vector<glm::dvec3> rp, rn;
        gpu->info().module->reference(*m_arm, m_bent, rp, &rn);
        for (size_t v = 0; v < n; ++v) {
            QVERIFY(glm::length(glm::dvec3(p[v]) - rp[v]) <= 1e-5 * m_arm->mesh.size());
            QVERIFY(glm::length(glm::dvec3(normals[v]) - rn[v]) <= 1e-5);
        }
        // ... and draw the same picture as the CPU.
        render::RenderOptions options;
        options.size = QSize(160, 120);
        options.backend = backend.toStdString();
        QImage image, cpu;
        QString error;
        QVERIFY2(render::renderToImage(*m_arm, m_bent, options, image, &error), qPrintable(error));
        options.backend = cpuTwin(backend.toStdString());
        QVERIFY2(render::renderToImage(*m_arm, m_bent, options, cpu, &error), qPrintable(error));
        QCOMPARE(image.size(), cpu.size());
        int differing = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb a = image.pixel(x, y), b = cpu.pixel(x, y);
                if (std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b))}) > 2)
                    ++differing;
            }
        QVERIFY(differing <= image.width() * image.height() / 100);
    }

    void rendererRefusesCompute() {
        render::Renderer renderer;
        QString error;
        QVERIFY2(renderer.initialize(&error), qPrintable(error));
        QVERIFY2(renderer.setBackend("gpu-lbs-seed", *m_arm, &error), qPrintable(error));
        QVERIFY2(renderer.setCharacter(*m_arm, &error), qPrintable(error));
        QVERIFY(!renderer.setBackend("gpu-lbs-compute", *m_arm, &error));
        QVERIFY2(error.contains("needs OpenGL 4.3 compute shaders; this context is 3.3"),
                 qPrintable(error));
        QCOMPARE(renderer.backendName(), std::string("gpu-lbs-seed"));
        renderer.cleanup();
    }

    void cleanupTestCase() { m_context.doneCurrent(); }

private:
    // The GPU backends that need compute shaders (or those that do not).
    static void rows(bool compute) {
        QTest::addColumn<QString>("backend");
        for (const render::GpuMethodRow& row : render::gpuMethodRows())
            if ((row.stage == render::GpuStage::Compute) == compute)
                QTest::newRow(row.info.name.c_str()) << QString::fromStdString(row.info.name);
    }

    // The first CPU backend of the same method as GPU backend `name`.
    static std::string cpuTwin(const std::string& name) {
        const core::BackendRegistry& registry = render::allBackends();
        for (const core::BackendInfo& info : registry.list())
            if (info.device == core::SkinningDevice::Cpu &&
                info.module == registry.find(name)->module)
                return info.name;
        return {};
    }

    render::OffscreenContext m_context;
    std::optional<core::Character> m_arm;
    core::Pose m_bent;
};

int main(int argc, char** argv) {
    // Before anything loads Mesa: the driver then offers OpenGL 3.3 (GLSL 3.30) at most.
    qputenv("MESA_GL_VERSION_OVERRIDE", "3.3");
    qputenv("MESA_GLSL_VERSION_OVERRIDE", "330");
    gltest::preparePlatform();
    QGuiApplication app(argc, argv);
    TstGl33Fallback test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "tst_gl33_fallback.moc"
