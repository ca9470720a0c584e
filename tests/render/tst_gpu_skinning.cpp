// Every GPU backend (gpu-lbs-seed, gpu-lbs-palette, gpu-lbs-compute) against the
// double-precision reference (core/reference_skinning.h): positions and normals read back
// from the GPU agree within 1e-5 x the model's size (normals 1e-5), at several times of
// every animation found (the arm fixture, and data_skinning/anim/*.animation when present).
// Also: what prepare() refuses, and that deformInPlace() runs without a read-back.

#include <QDir>
#include <QOpenGLContext>
#include <QtTest>
#include <filesystem>

#include "core/cpu_backends.h"
#include "core/io/animation_io.h"
#include "core/reference_skinning.h"
#include "core/sampling.h"
#include "core/test_fixtures.h"
#include "gl_test_support.h"
#include "render/gpu_backends.h"
#include "test_config.h"

namespace {

const char* const kGpuBackends[] = {"gpu-lbs-seed", "gpu-lbs-palette", "gpu-lbs-compute"};

struct Case {
    std::string mesh;
    std::string animation;
};

// The arm fixture with its clips, then the shipped character with every shipped clip.
std::vector<Case> cases() {
    const std::string data = SKIN_TEST_DATA_DIR;
    std::vector<Case> out{{data + "/arm.basemesh", data + "/arm_bend.animation"},
                          {data + "/arm.basemesh", data + "/arm_bind.animation"}};
    // SKINSPECT_DATA_DIR points at another data_skinning-shaped tree (e.g. fresh generator
    // output) without touching the shipped one.
    const QByteArray overridden = qgetenv("SKINSPECT_DATA_DIR");
    const std::filesystem::path shipped = overridden.isEmpty() ? SKIN_SHIPPED_DATA_DIR : overridden.toStdString();
    const std::filesystem::path body = shipped / "mesh" / "body.basemesh";
    if (std::filesystem::exists(body) && std::filesystem::is_directory(shipped / "anim"))
        for (const auto& entry : std::filesystem::directory_iterator(shipped / "anim"))
            if (entry.path().extension() == ".animation") out.push_back({body.string(), entry.path().string()});
    std::sort(out.begin() + 2, out.end(), [](const Case& a, const Case& b) { return a.animation < b.animation; });
    return out;
}

struct MaxDiff {
    double position = 0.0;
    double normal = 0.0;
};

MaxDiff compare(std::span<const glm::vec3> p, std::span<const glm::vec3> n, const std::vector<glm::dvec3>& refP,
                const std::vector<glm::dvec3>& refN) {
    MaxDiff d;
    for (size_t v = 0; v < p.size(); ++v) {
        d.position = std::max(d.position, glm::length(glm::dvec3(p[v]) - refP[v]));
        d.normal = std::max(d.normal, glm::length(glm::dvec3(n[v]) - refN[v]));
    }
    return d;
}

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

    void registeredAfterSeed() {
        const core::BackendRegistry registry = render::allBackends();
        std::vector<std::string> names;
        for (const core::BackendInfo& info : registry.list()) names.push_back(info.name);
        const auto seed = std::find(names.begin(), names.end(), "gpu-lbs-seed");
        QVERIFY(seed != names.end());
        QVERIFY(seed + 2 < names.end());
        QCOMPARE(*(seed + 1), std::string("gpu-lbs-palette"));
        QCOMPARE(*(seed + 2), std::string("gpu-lbs-compute"));
        for (const char* name : kGpuBackends) {
            QCOMPARE(registry.find(name)->device, core::SkinningDevice::Gpu);
            QCOMPARE(registry.find(name)->method, core::SkinningMethod::LinearBlend);
            QCOMPARE(registry.create(name)->info().name, std::string(name));
        }
        QVERIFY(registry.find("cpu-lbs-seed"));  // the CPU ones are still there
    }

    void needsContext_data() { backendRows(); }
    void needsContext() {
        QFETCH(QString, backend);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const core::Character arm = loadCharacterOrDie(std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh");
        auto gpu = render::allBackends().create(backend.toStdString());
        core::Report report;
        m_context.doneCurrent();
        QVERIFY(!gpu->prepare(arm, report));
        QVERIFY2(report.text().find("needs a current OpenGL 3.3 context") != std::string::npos, report.text().c_str());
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
        auto character = core::buildCharacter("six", core::flatSkeleton(8), fixtures::randomMesh(rng, 20, 8, 6),
                                              std::nullopt, report);
        QVERIFY2(character, report.text().c_str());
        auto gpu = render::allBackends().create(backend.toStdString());
        QVERIFY(!gpu->prepare(*character, report));
        QVERIFY2(report.text().find(backend.toStdString() + ": supports up to 4 influences per vertex, the mesh has 6") !=
                     std::string::npos,
                 report.text().c_str());
    }

    // Random local positions that no bind pose reproduces: the seed formula still deforms
    // them (it never uses the bind positions); the matrix backends refuse.
    void largeBindResidualIsRefused() {
        std::mt19937 rng(11);
        core::Report report;
        auto character = core::buildCharacter("scattered", core::flatSkeleton(6), fixtures::randomMesh(rng, 40, 6, 3),
                                              std::nullopt, report);
        QVERIFY2(character, report.text().c_str());
        QVERIFY(core::bindResidual(*character) > 1e-3f);
        for (const char* name : {"gpu-lbs-palette", "gpu-lbs-compute"}) {
            SKIN_REQUIRE_COMPUTE_FOR(name);
            core::Report r;
            auto gpu = render::allBackends().create(name);
            QVERIFY(!gpu->prepare(*character, r));
            QVERIFY2(r.text().find(std::string(name) + ": needs local positions that agree with the bind pose (bind residual") !=
                         std::string::npos,
                     r.text().c_str());
        }
        auto seed = render::makeGpuLbsSeedBackend();
        QVERIFY2(seed->prepare(*character, report), report.text().c_str());
    }

    void matchesReference_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<QString>("mesh");
        QTest::addColumn<QString>("animation");
        for (const char* backend : kGpuBackends)
            for (const Case& c : cases())
                QTest::addRow("%s/%s", backend, std::filesystem::path(c.animation).filename().string().c_str())
                    << QString(backend) << QString::fromStdString(c.mesh) << QString::fromStdString(c.animation);
    }

    void matchesReference() {
        QFETCH(QString, backend);
        QFETCH(QString, mesh);
        QFETCH(QString, animation);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const core::Character character = loadCharacterOrDie(mesh.toStdString());
        core::Report report;
        auto anim = core::io::readAnimationFile(animation.toStdString(), character.skeleton.jointCount(), report);
        QVERIFY2(anim, report.text().c_str());
        QVERIFY2(core::checkAnimationFits(character, *anim, animation.toStdString(), report), report.text().c_str());
        auto gpu = render::allBackends().create(backend.toStdString());
        QVERIFY2(gpu->prepare(character, report), report.text().c_str());
        const size_t n = static_cast<size_t>(character.mesh.vertexCount());
        std::vector<glm::vec3> gp(n), gn(n), positionsOnly(n);
        std::vector<glm::dvec3> rp, rn;
        const double duration = anim->duration(true);
        const double size = character.mesh.size();
        MaxDiff worst;
        core::Pose pose;
        qint64 skinNs = 0, inPlaceNs = 0;
        const double times[] = {0.0, 0.13, 0.37, 0.5, 0.71, 0.94};
        for (double f : times) {
            core::sample(*anim, f * duration, {}, pose);
            core::referenceSkinLbs(character.mesh, pose, rp, &character.bindPose, &rn);
            QElapsedTimer t;
            t.start();
            QVERIFY(gpu->skin(pose, gp, gn));
            skinNs += t.nsecsElapsed();
            const MaxDiff d = compare(gp, gn, rp, rn);
            worst.position = std::max(worst.position, d.position);
            worst.normal = std::max(worst.normal, d.normal);
            // Positions alone: the same positions.
            QVERIFY(gpu->skin(pose, positionsOnly, {}));
            QVERIFY(positionsOnly == gp);
            t.restart();
            QVERIFY(gpu->deformInPlace(pose, true));
            inPlaceNs += t.nsecsElapsed();
        }
        const double runs = std::size(times) * 1e6;
        qInfo("%s %s: %zu vertices, size %.3f m: max |dp| %.3g m (%.3g x size), max |dn| %.3g; "
              "skin() %.3f ms, deformInPlace() %.3f ms",
              qPrintable(backend), qPrintable(QFileInfo(animation).fileName()), n, size, worst.position,
              worst.position / size, worst.normal, skinNs / runs, inPlaceNs / runs);
        QVERIFY2(worst.position <= 1e-5 * size, qPrintable(QString::number(worst.position)));
        QVERIFY2(worst.normal <= 1e-5, qPrintable(QString::number(worst.normal)));
    }

    void cleanupTestCase() { m_context.doneCurrent(); }

private:
    static void backendRows() {
        QTest::addColumn<QString>("backend");
        for (const char* backend : kGpuBackends) QTest::newRow(backend) << QString(backend);
    }

    render::OffscreenContext m_context;
};

SKIN_GL_TEST_MAIN(TstGpuSkinning)
#include "tst_gpu_skinning.moc"
