// gpu-lbs-seed against cpu-lbs-seed: positions and normals read back from the GPU (transform
// feedback) agree with the CPU within 1e-5 x the model's size, at several times of every
// animation found (the arm fixture, and data_skinning/anim/*.animation when present).

#include <QDir>
#include <QtTest>
#include <filesystem>

#include "core/cpu_backends.h"
#include "core/test_fixtures.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "gl_test_support.h"
#include "render/gpu_backends.h"
#include "test_config.h"

namespace {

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
    float position = 0.0f;
    float normal = 0.0f;
};

MaxDiff compare(std::span<const glm::vec3> a, std::span<const glm::vec3> b,
                std::span<const glm::vec3> na, std::span<const glm::vec3> nb) {
    MaxDiff d;
    for (size_t v = 0; v < a.size(); ++v) {
        d.position = std::max(d.position, glm::length(a[v] - b[v]));
        d.normal = std::max(d.normal, glm::length(na[v] - nb[v]));
    }
    return d;
}

}  // namespace

class TstGpuSkinning : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { SKIN_REQUIRE_GL(m_context); qInfo("%s", qPrintable(m_context.description())); }

    void registered() {
        core::BackendRegistry registry = render::allBackends();
        const core::BackendInfo* info = registry.find("gpu-lbs-seed");
        QVERIFY(info);
        QCOMPARE(info->device, core::SkinningDevice::Gpu);
        QVERIFY(registry.find("cpu-lbs-seed"));  // the CPU ones are still there
    }

    void needsContext() {
        core::Report report;
        auto character = core::loadCharacter(std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh", report);
        QVERIFY(character);
        auto backend = render::makeGpuLbsSeedBackend();
        m_context.doneCurrent();
        QVERIFY(!backend->prepare(*character, report));
        QVERIFY2(report.text().find("needs a current OpenGL 3.3 context") != std::string::npos, report.text().c_str());
        QVERIFY(m_context.makeCurrent());
        QVERIFY(backend->prepare(*character, report));
        std::vector<glm::vec3> p(static_cast<size_t>(character->mesh.vertexCount()));
        m_context.doneCurrent();
        QVERIFY(!backend->skin(character->bindPose, p, {}));  // no context: false, not a crash
        QVERIFY(m_context.makeCurrent());
        QVERIFY(backend->skin(character->bindPose, p, {}));
        std::vector<glm::vec3> wrong(3);
        QVERIFY(!backend->skin(character->bindPose, wrong, {}));
    }

    void moreThanFourInfluencesIsRefused() {
        std::mt19937 rng(7);
        core::Report report;
        auto character = core::buildCharacter("six", core::flatSkeleton(8), fixtures::randomMesh(rng, 20, 8, 6),
                                              std::nullopt, report);
        QVERIFY2(character, report.text().c_str());
        auto backend = render::makeGpuLbsSeedBackend();
        QVERIFY(!backend->prepare(*character, report));
        QVERIFY2(report.text().find("up to 4 influences per vertex, the mesh has 6") != std::string::npos,
                 report.text().c_str());
    }

    void matchesCpu_data() {
        QTest::addColumn<QString>("mesh");
        QTest::addColumn<QString>("animation");
        for (const Case& c : cases())
            QTest::newRow(std::filesystem::path(c.animation).filename().string().c_str())
                << QString::fromStdString(c.mesh) << QString::fromStdString(c.animation);
    }

    void matchesCpu() {
        QFETCH(QString, mesh);
        QFETCH(QString, animation);
        core::Report report;
        auto character = core::loadCharacter(mesh.toStdString(), report);
        QVERIFY2(character, report.text().c_str());
        auto anim = core::io::readAnimationFile(animation.toStdString(), character->skeleton.jointCount(), report);
        QVERIFY2(anim, report.text().c_str());
        QVERIFY2(core::checkAnimationFits(*character, *anim, animation.toStdString(), report), report.text().c_str());
        auto gpu = render::makeGpuLbsSeedBackend();
        auto cpu = core::makeCpuLbsSeedBackend();
        QVERIFY2(gpu->prepare(*character, report) && cpu->prepare(*character, report), report.text().c_str());
        const size_t n = static_cast<size_t>(character->mesh.vertexCount());
        std::vector<glm::vec3> gp(n), gn(n), cp(n), cn(n);
        const double duration = anim->duration(true);
        const float tolerance = 1e-5f * character->mesh.size();
        MaxDiff worst;
        core::Pose pose;
        qint64 gpuNs = 0, cpuNs = 0;  // skin() wall time (GPU: dispatch + read-back)
        for (double f : {0.0, 0.13, 0.37, 0.5, 0.71, 0.94}) {
            core::sample(*anim, f * duration, {}, pose);
            QElapsedTimer t;
            t.start();
            QVERIFY(gpu->skin(pose, gp, gn));
            gpuNs += t.nsecsElapsed();
            t.restart();
            QVERIFY(cpu->skin(pose, cp, cn));
            cpuNs += t.nsecsElapsed();
            const MaxDiff d = compare(gp, cp, gn, cn);
            worst.position = std::max(worst.position, d.position);
            worst.normal = std::max(worst.normal, d.normal);
        }
        qInfo("%s: %zu vertices, size %.3f m: max |dp| %.3g m (%.3g x size), max |dn| %.3g; "
              "skin() gpu %.3f ms, cpu %.3f ms",
              qPrintable(QFileInfo(animation).fileName()), n, character->mesh.size(), worst.position,
              worst.position / character->mesh.size(), worst.normal, gpuNs / 6e6, cpuNs / 6e6);
        QVERIFY2(worst.position <= tolerance, qPrintable(QString::number(worst.position)));
        QVERIFY2(worst.normal <= 1e-5f, qPrintable(QString::number(worst.normal)));
    }

    void cleanupTestCase() { m_context.doneCurrent(); }

private:
    render::OffscreenContext m_context;
};

SKIN_GL_TEST_MAIN(TstGpuSkinning)
#include "tst_gpu_skinning.moc"
