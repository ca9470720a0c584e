// The GPU backends' contract, for every row of render/gpu_methods.h: registration, what
// prepare() refuses (no context, more than 4 influences, a bind residual the method does not
// accept), and skin() / deformInPlace() without a context. Agreement with each method's
// double-precision reference is tst_backend_conformance's.

#include <QDir>
#include <QOpenGLContext>
#include <QtTest>
#include <filesystem>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "core/test_fixtures.h"
#include "gl_test_support.h"
#include "render/gpu_backends.h"
#include "render/gpu_methods.h"
#include "test_config.h"

namespace {

core::Character loadCharacterOrDie(const std::string& path) {
    core::Report report;
    auto character = core::loadCharacter(path, report);
    if (!character) qFatal("%s", report.text().c_str());
    return std::move(*character);
}

}  // namespace

class TstGpuSkinning : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        qInfo("%s", qPrintable(m_context.description()));
    }

    void everyRowIsRegisteredAfterTheCpuBackends() {
        const core::BackendRegistry& registry = render::allBackends();
        const std::vector<core::BackendInfo> list = registry.list();
        const auto rows = render::gpuMethodRows();
        QVERIFY(rows.size() >= 5);
        QVERIFY(list.size() > rows.size());
        const size_t firstGpu = list.size() - rows.size();
        for (size_t i = 0; i < list.size(); ++i)
            QCOMPARE(list[i].device,
                     i < firstGpu ? core::SkinningDevice::Cpu : core::SkinningDevice::Gpu);
        for (size_t i = 0; i < rows.size(); ++i) {
            const core::BackendInfo& info = list[firstGpu + i];
            QCOMPARE(info.name, rows[i].info.name);
            QVERIFY(info.module == rows[i].info.module && info.module);
            QCOMPARE(registry.create(info.name)->info().name, info.name);
            QVERIFY(render::findGpuMethodRow(info.name) == &rows[i]);
            // Every GPU method is one the CPU computes too: picking and export follow it.
            bool cpuTwin = false;
            for (size_t j = 0; j < firstGpu; ++j)
                cpuTwin = cpuTwin || list[j].module == info.module;
            QVERIFY2(cpuTwin, info.name.c_str());
        }
    }

    void needsContext_data() { backendRows(); }
    void needsContext() {
        QFETCH(QString, backend);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const core::Character arm =
            loadCharacterOrDie(std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh");
        auto gpu = render::allBackends().create(backend.toStdString());
        core::Report report;
        m_context.doneCurrent();
        QVERIFY(!gpu->prepare(arm, report));
        QVERIFY2(report.text().find("needs a current OpenGL 3.3 context") != std::string::npos,
                 report.text().c_str());
        QVERIFY(m_context.makeCurrent());
        QVERIFY(gpu->prepare(arm, report));
        std::vector<glm::vec3> p(static_cast<size_t>(arm.mesh.vertexCount()));
        m_context.doneCurrent();
        QVERIFY(!gpu->skin(arm.bindPose, p, {}));  // no context: false, not a crash
        QVERIFY(!gpu->deformInPlace(arm.bindPose, true));
        QVERIFY(m_context.makeCurrent());
        QVERIFY(gpu->skin(arm.bindPose, p, {}));
        std::vector<glm::vec3> wrong(3);
        QVERIFY(!gpu->skin(arm.bindPose, wrong, {}));
        QVERIFY(!gpu->deformInPlace(core::Pose(2), true));  // wrong joint count
    }

    void moreThanFourInfluencesIsRefused_data() { backendRows(); }
    void moreThanFourInfluencesIsRefused() {
        QFETCH(QString, backend);
        std::mt19937 rng(7);
        core::Report report;
        auto character =
            core::buildCharacter("six", core::flatSkeleton(8), fixtures::randomMesh(rng, 20, 8, 6),
                                 std::nullopt, report);
        QVERIFY2(character, report.text().c_str());
        auto gpu = render::allBackends().create(backend.toStdString());
        QVERIFY(!gpu->prepare(*character, report));
        QVERIFY2(report.text().find(backend.toStdString() +
                                    ": supports up to 4 influences per vertex, the mesh has 6") !=
                     std::string::npos,
                 report.text().c_str());
    }

    // Random local positions that no bind pose reproduces: the seed formula still deforms
    // them (it never uses the bind positions); the matrix backends refuse.
    void largeBindResidualIsRefused() {
        std::mt19937 rng(11);
        core::Report report;
        auto character =
            core::buildCharacter("scattered", core::flatSkeleton(6),
                                 fixtures::randomMesh(rng, 40, 6, 3), std::nullopt, report);
        QVERIFY2(character, report.text().c_str());
        QVERIFY(core::bindResidual(*character) > 1e-3f);
        int refused = 0;
        for (const render::GpuMethodRow& row : render::gpuMethodRows()) {
            if (row.info.module == &core::kLbsSeedMethod) continue;
            SKIN_REQUIRE_COMPUTE_FOR(QString::fromStdString(row.info.name));
            core::Report r;
            auto gpu = render::allBackends().create(row.info.name);
            QVERIFY(!gpu->prepare(*character, r));
            QVERIFY2(r.text().find(row.info.name + ": ") != std::string::npos, r.text().c_str());
            QVERIFY2(r.text().find("per-influence bind residual") != std::string::npos,
                     r.text().c_str());
            ++refused;
        }
        QVERIFY(refused >= 4);
        auto seed = render::allBackends().create("gpu-lbs-seed");
        QVERIFY2(seed->prepare(*character, report), report.text().c_str());
    }

    void cleanupTestCase() { m_context.doneCurrent(); }

private:
    static void backendRows() {
        QTest::addColumn<QString>("backend");
        for (const render::GpuMethodRow& row : render::gpuMethodRows())
            QTest::newRow(row.info.name.c_str()) << QString::fromStdString(row.info.name);
    }

    render::OffscreenContext m_context;
};

SKIN_GL_TEST_MAIN(TstGpuSkinning)
#include "tst_gpu_skinning.moc"
