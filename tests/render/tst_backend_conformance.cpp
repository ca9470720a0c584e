// The conformance test: every backend of render::allBackends(), CPU and GPU, on the arm
// fixture, on the shipped character with every shipped clip and on rigged models of
// assimp-testmodels, at key and between-key times (and, for the methods that take scale,
// with every joint scaled non-uniformly), against its own method module's
// double-precision reference: positions within 1e-5 x the model's size, normals within
// 1e-5 of the reference's and of unit length. A backend registered tomorrow is covered by
// being registered. prepare() must succeed exactly where the method accepts the character
// (and, on the GPU, where the row's device limits allow it).

#include <QOpenGLContext>
#include <QtTest>
#include <filesystem>
#include <map>

#include "conformance.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "gl_test_support.h"
#if SKIN_HAVE_IMPORT
#include "import/import_scene.h"
#endif
#include "render/gpu_backends.h"
#include "render/gpu_deformer.h"
#include "test_config.h"

namespace {

// A character with the clips to sample it with.
struct Subject {
    core::Character character;
    std::vector<core::Animation> clips;
};

#if SKIN_HAVE_IMPORT
// Rigged test models the importer accepts (docs/import.md), with their animations.
const char* const kImportedModels[] = {"X/Testwuson.X",
                                       "X/BCN_Epileptic.X",
                                       "glTF2/simple_skin/simple_skin.gltf",
                                       "FBX/animation_with_skeleton.fbx",
                                       "FBX/huesitos.fbx",
                                       "Collada/box_nested_animation.dae"};
#endif

// Fractions of a clip's duration sampled: its first key, a key-aligned time and times
// between keys.
const double kTimes[] = {0.0, 0.13, 0.5, 0.77};

// `pose` with every joint scaled in its frame, non-uniformly and differently per joint
// (0.7..1.3 per axis): what a clip with scale hands the methods that take it.
core::Pose scaledCopy(const core::Pose& pose) {
    core::Pose s = pose;
    s.scales.resize(pose.positions.size());
    for (size_t j = 0; j < s.scales.size(); ++j) {
        const float a = float(j);
        s.scales[j] = glm::mat3(glm::vec3(1.0f + 0.3f * std::sin(a), 0, 0),
                                glm::vec3(0, 1.0f - 0.3f * std::cos(1.7f * a), 0),
                                glm::vec3(0, 0, 1.0f + 0.2f * std::sin(2.3f * a)));
    }
    return s;
}

// The poses a backend is checked on: the clip's, and scaled copies for methods that take
// scale (not the seed formula's, which refuses scaled clips).
std::vector<core::Pose> posesFor(const core::SkinningBackend& backend, const core::Pose& pose) {
    if (backend.info().module->rigidJointsOnly) return {pose};
    return {pose, scaledCopy(pose)};
}

}  // namespace

class TstBackendConformance : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        qInfo("%s", qPrintable(m_context.description()));
        loadSeed("arm", std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh",
                 {std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation"});
        std::vector<std::string> clips;
        for (const auto& entry :
             std::filesystem::directory_iterator(std::string(SKIN_SHIPPED_DATA_DIR) + "/anim"))
            if (entry.path().extension() == ".animation") clips.push_back(entry.path().string());
        std::sort(clips.begin(), clips.end());
        QCOMPARE(clips.size(), size_t(7));
        loadSeed("body", std::string(SKIN_SHIPPED_DATA_DIR) + "/mesh/body.basemesh", clips);
#if SKIN_HAVE_IMPORT
        for (const char* model : kImportedModels) {
            core::Report report;
            auto scene =
                import::importScene(std::string(SKIN_ASSIMP_MODELS_DIR) + "/" + model, {}, report);
            QVERIFY2(scene && scene->character, report.text().c_str());
            QVERIFY2(!scene->clips.empty(), model);
            m_subjects.emplace(model,
                               Subject{std::move(*scene->character), std::move(scene->clips)});
        }
#endif
    }

    void everyBackendMatchesItsReference_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<QString>("subject");
        for (const core::BackendInfo& info : render::allBackends().list())
            for (const auto& [name, subject] : m_subjects)
                QTest::addRow("%s/%s", info.name.c_str(), name.c_str())
                    << QString::fromStdString(info.name) << QString::fromStdString(name);
    }

    void everyBackendMatchesItsReference() {
        QFETCH(QString, backend);
        QFETCH(QString, subject);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const Subject& s = m_subjects.at(subject.toStdString());
        auto b = render::allBackends().create(backend.toStdString());
        QVERIFY(b);
        core::Report report;
        const bool prepared = b->prepare(s.character, report);
        QCOMPARE(prepared, accepts(*b, s.character));
        if (!prepared) {
            QVERIFY2(report.hasErrors(), "a refusal says why");
            qInfo("%s refuses %s: %s", qPrintable(backend), qPrintable(subject),
                  report.firstError().c_str());
            return;
        }
        const double size = s.character.mesh.size();
        conformance::Deviation worst;
        core::Pose pose;
        int poses = 0;
        for (const core::Animation& clip : s.clips)
            for (double f : kTimes) {
                core::sample(clip, f * clip.duration(true), {}, pose);
                for (const core::Pose& p : posesFor(*b, pose)) {
                    const conformance::Deviation d = conformance::deviation(*b, s.character, p);
                    QVERIFY2(d.skinned, qPrintable(QStringLiteral("skin() failed on %1")
                                                       .arg(QString::fromStdString(clip.name()))));
                    conformance::worstOf(worst, d);
                    ++poses;
                }
            }
        qInfo(
            "%s on %s (%d vertices, %d poses, size %.3g): max |dp| %.3g (%.3g x size), max |dn| "
            "%.3g, "
            "max ||n| - 1| %.3g",
            qPrintable(backend), qPrintable(subject), s.character.mesh.vertexCount(), poses, size,
            worst.position, worst.position / size, worst.normal, worst.unitLength);
        QVERIFY2(worst.position <= 1e-5 * size, qPrintable(QString::number(worst.position / size)));
        QVERIFY2(worst.normal <= 1e-5, qPrintable(QString::number(worst.normal)));
        QVERIFY2(worst.unitLength <= 1e-5, qPrintable(QString::number(worst.unitLength)));
    }

    // GPU against CPU directly: each GPU backend and the first CPU backend of its method
    // module give the same vertices on every shipped clip.
    void gpuMatchesItsCpuTwin_data() {
        QTest::addColumn<QString>("backend");
        for (const render::GpuMethodRow& row : render::gpuMethodRows())
            QTest::newRow(row.info.name.c_str()) << QString::fromStdString(row.info.name);
    }

    void gpuMatchesItsCpuTwin() {
        QFETCH(QString, backend);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const Subject& body = m_subjects.at("body");
        const core::BackendRegistry& registry = render::allBackends();
        auto gpu = registry.create(backend.toStdString());
        std::unique_ptr<core::SkinningBackend> cpu;
        for (const core::BackendInfo& info : registry.list())
            if (!cpu && info.device == core::SkinningDevice::Cpu &&
                info.module == gpu->info().module)
                cpu = registry.create(info.name);
        QVERIFY(cpu);
        core::Report report;
        QVERIFY2(gpu->prepare(body.character, report) && cpu->prepare(body.character, report),
                 report.text().c_str());
        const size_t n = static_cast<size_t>(body.character.mesh.vertexCount());
        std::vector<glm::vec3> gp(n), gn(n), cp(n), cn(n);
        double worst = 0.0;
        core::Pose pose;
        for (const core::Animation& clip : body.clips)
            for (double f : kTimes) {
                core::sample(clip, f * clip.duration(true), {}, pose);
                for (const core::Pose& p : posesFor(*gpu, pose)) {
                    QVERIFY(gpu->skin(p, gp, gn) && cpu->skin(p, cp, cn));
                    for (size_t v = 0; v < n; ++v)
                        worst = std::max(worst, double(glm::length(gp[v] - cp[v])));
                }
            }
        qInfo("%s vs %s on every shipped clip: max |dp| %.3g x size", qPrintable(backend),
              cpu->info().name.c_str(), worst / body.character.mesh.size());
        QVERIFY(worst <= 1e-5 * body.character.mesh.size());
    }

    // Each method is accepted by some backend on the shipped body: nothing is refused
    // everywhere by mistake.
    void everyBackendAcceptsTheBody() {
        const Subject& body = m_subjects.at("body");
        for (const core::BackendInfo& info : render::allBackends().list()) {
            auto b = render::allBackends().create(info.name);
            if (render::findGpuMethodRow(info.name) &&
                render::findGpuMethodRow(info.name)->glVersion >= 43 &&
                QOpenGLContext::currentContext()->format().version() < qMakePair(4, 3))
                continue;
            core::Report report;
            QVERIFY2(b->prepare(body.character, report), report.text().c_str());
        }
    }

    void cleanupTestCase() {
        m_context.doneCurrent();
    }

private:
    void loadSeed(const std::string& name, const std::string& mesh,
                  const std::vector<std::string>& clips) {
        core::Report report;
        std::optional<core::Character> character = core::loadCharacter(mesh, report);
        QVERIFY2(character, report.text().c_str());
        Subject s{std::move(*character), {}};
        for (const std::string& file : clips) {
            auto clip = core::io::readAnimationFile(file, s.character.skeleton.jointCount(), report,
                                                    s.character.skeleton.parents());
            QVERIFY2(clip, report.text().c_str());
            s.clips.push_back(std::move(*clip));
        }
        m_subjects.emplace(name, std::move(s));
    }

    // Whether `backend` should prepare for `character`: its method's precondition, and for
    // a GPU backend the row's device limits too (render::checkGpuMethod()).
    static bool accepts(const core::SkinningBackend& backend, const core::Character& character) {
        if (const render::GpuMethodRow* row = render::findGpuMethodRow(backend.info().name))
            return render::checkGpuMethod(*row, character, nullptr);
        core::Report report;
        return backend.info().module->accepts(character, report);
    }

    render::OffscreenContext m_context;
    std::map<std::string, Subject> m_subjects;
};

SKIN_GL_TEST_MAIN(TstBackendConformance)
#include "tst_backend_conformance.moc"
