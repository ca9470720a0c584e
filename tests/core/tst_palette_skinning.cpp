// The palette form (skinning/palette_mesh.h) and the fast CPU backends on it and on the seed
// data: validity first (prepare refuses characters the palette form cannot represent, skin
// refuses bad calls), then agreement with the double-precision reference on every shipped
// animation under every SIMD target this machine runs, on odd vertex counts, 1..8
// influences, more than 256 joints and the arm fixture.

#include <QtTest>

#include <thread>

#include "core/io/animation_io.h"
#include "core/quaternion.h"
#include "core/sampling.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "test_fixtures.h"

using namespace core;

namespace {

const char* const kFastBackends[] = {"cpu-lbs-seed", "cpu-lbs-palette", "cpu-lbs-glm-scalar"};
const char* const kClips[] = {"bind_pose", "walk", "run", "wave", "jump", "idle", "twist"};

struct Errors {
    double position = 1e30;
    double normal = 1e30;  // in units of the allowed error (<= 1 passes)
};

// |sum_k w_k d_k n_bind| before renormalisation, in double. Where the joints' rotations
// nearly cancel it is short and float round-off grows by 1 / length in the unit normal;
// real characters keep it near 1, random poses on random meshes do not.
double blendedNormalLength(const Character& c, const Pose& pose, int vertex) {
    glm::dvec3 sum(0.0);
    const glm::dvec3 n(c.mesh.normals()[static_cast<size_t>(vertex)]);
    for (const Influence& in : c.mesh.influences(vertex)) {
        const glm::dquat q = glm::normalize(glm::dquat(pose.orientations[in.joint]));
        const glm::dquat b = glm::normalize(glm::dquat(c.bindPose.orientations[in.joint]));
        sum += double(in.weight) * (q * glm::conjugate(b) * n);
    }
    return glm::length(sum);
}

struct Reference {
    std::vector<glm::dvec3> positions, normals;
};

Reference reference(const Character& c, const Pose& pose) {
    Reference r;
    referenceSkinLbs(c.mesh, pose, r.positions, &c.bindPose, &r.normals);
    return r;
}

Errors compare(SkinningBackend& backend, const Character& c, const Pose& pose,
               const Reference& ref) {
    const size_t n = static_cast<size_t>(c.mesh.vertexCount());
    std::vector<glm::vec3> positions(n), normals(n);
    if (!backend.skin(pose, positions, normals)) return {};
    Errors e{0.0, 0.0};
    for (size_t v = 0; v < n; ++v) {
        e.position = std::max(e.position, glm::length(glm::dvec3(positions[v]) - ref.positions[v]));
        const double error = glm::length(glm::dvec3(normals[v]) - ref.normals[v]);
        if (error <= 1e-5) continue;
        // 1e-5, widened only for vertices whose blended normal is shorter than 0.1.
        const double allowed = 1e-5 * std::max(1.0, 0.1 / blendedNormalLength(c, pose, int(v)));
        e.normal = std::max(e.normal, error / allowed);
    }
    return e;
}

std::unique_ptr<SkinningBackend> create(const char* name, int threads = 1) {
    BackendRegistry registry;
    registerCpuBackends(registry);
    std::unique_ptr<SkinningBackend> b = registry.create(name);
    if (b) b->setThreadCount(threads);
    return b;
}

// Every fast backend, the palette one at 1 and 2 threads, prepared on one character.
struct FastBackends {
    std::vector<std::unique_ptr<SkinningBackend>> list;
    explicit FastBackends(const Character& c) {
        for (const char* name : kFastBackends)
            for (int threads : {1, 2}) {
                if (threads == 2 && std::string(name) != "cpu-lbs-palette") continue;
                list.push_back(create(name, threads));
                Report report;
                if (!list.back()->prepare(c, report)) qFatal("%s: %s", name, report.text().c_str());
            }
    }
};

// All of `backends` agree with `ref` (the reference for `pose`); `what` names the case.
void checkAll(const FastBackends& backends, const Character& c, const Pose& pose,
              const Reference& ref, const QString& what) {
    for (const std::unique_ptr<SkinningBackend>& b : backends.list) {
        const Errors e = compare(*b, c, pose, ref);
        const QString where = QString("%1, %2, %3 thread(s), target %4")
                                  .arg(what, QString::fromStdString(b->info().name))
                                  .arg(b->threadCount())
                                  .arg(QString::fromStdString(b->simdTarget()));
        // Model size, or 1 m for a mesh too small to have one (a single vertex).
        const double size = std::max(1.0, double(c.mesh.size()));
        QVERIFY2(e.position <= 1e-5 * size,
                 qPrintable(where + QString(": position error %1").arg(e.position)));
        QVERIFY2(e.normal <= 1.0,
                 qPrintable(where + QString(": normal error %1 x allowed").arg(e.normal)));
    }
}

// Prepares the fast backends on `c` and checks `pose` under every SIMD target.
void checkEveryTarget(const Character& c, const Pose& pose, const QString& what) {
    const FastBackends backends(c);
    const Reference ref = reference(c, pose);
    for (const simd::KernelTarget& target : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(target.bits);
        checkAll(backends, c, pose, ref, what);
        if (QTest::currentTestFailed()) return;
    }
}

}  // namespace

class TestPaletteSkinning : public QObject {
    Q_OBJECT

private:
    std::optional<Character> m_body;
    std::vector<Animation> m_clips;

private slots:
    void initTestCase();
    // --- validity ---
    void prepareRefusesLargeBindResidual_data();
    void prepareRefusesLargeBindResidual();
    void prepareRefusesMismatchedBindPose();
    void skinRefusesBadCalls_data();
    void skinRefusesBadCalls();
    void skinWritesNothingPastItsSpan();
    // --- the palette form ---
    void packedLayoutForTheShippedCharacter();
    void wideLayoutForManyInfluencesOrJoints();
    void threadCountResolves();
    // --- agreement with the reference ---
    void shippedAnimationsUnderEveryTarget();
    void oddVertexCounts();
    void influenceCounts_data();
    void influenceCounts();
    void moreThan256Joints();
    void armFixture();
    void bindPoseGivesBindShape();
};

void TestPaletteSkinning::initTestCase() {
    Report report;
    m_body = loadCharacter(std::string(SKIN_SHIPPED_DATA_DIR) + "/mesh/body.basemesh", report);
    QVERIFY2(m_body, report.text().c_str());
    for (const char* clip : kClips) {
        std::optional<Animation> a = io::readAnimationFile(
            std::string(SKIN_SHIPPED_DATA_DIR) + "/anim/" + clip + ".animation",
            m_body->skeleton.jointCount(), report);
        QVERIFY2(a, report.text().c_str());
        m_clips.push_back(std::move(*a));
    }
    QVERIFY(!simd::availableKernelTargets().empty());
}

void TestPaletteSkinning::prepareRefusesLargeBindResidual_data() {
    QTest::addColumn<QString>("backend");
    QTest::newRow("palette") << "cpu-lbs-palette";
    QTest::newRow("glm-scalar") << "cpu-lbs-glm-scalar";
}

void TestPaletteSkinning::prepareRefusesLargeBindResidual() {
    // Moving one bind joint makes its influences' local positions disagree with the bind
    // positions: bind matrices can no longer reproduce the seed formula.
    QFETCH(QString, backend);
    Character arm = fixtures::loadArm();
    arm.bindPose.positions[1] += glm::vec3(0.0f, 0.05f, 0.0f);
    std::unique_ptr<SkinningBackend> b = create(qPrintable(backend));
    Report report;
    QVERIFY(!b->prepare(arm, report));
    QVERIFY(report.hasErrors());
    QVERIFY2(QString::fromStdString(report.firstError()).contains("bind residual"),
             report.text().c_str());
    QVERIFY(perInfluenceBindResidual(arm.mesh, arm.bindPose) > 0.04);
    // The seed backends do not need the bind positions and still prepare.
    Report seedReport;
    QVERIFY(create("cpu-lbs-seed")->prepare(arm, seedReport));
}

void TestPaletteSkinning::prepareRefusesMismatchedBindPose() {
    Character arm = fixtures::loadArm();
    arm.bindPose.resize(2);
    for (const char* name : kFastBackends) {
        Report report;
        QVERIFY2(!create(name)->prepare(arm, report), name);
        QVERIFY(report.hasErrors());
    }
}

void TestPaletteSkinning::skinRefusesBadCalls_data() {
    QTest::addColumn<QString>("backend");
    QTest::addColumn<QString>("case_");
    for (const char* name : kFastBackends)
        for (const char* c : {"not-prepared", "pose-too-small", "positions-too-small",
                              "positions-too-large", "normals-wrong-size"})
            QTest::newRow(qPrintable(QString("%1/%2").arg(name, c))) << name << c;
}

void TestPaletteSkinning::skinRefusesBadCalls() {
    QFETCH(QString, backend);
    QFETCH(QString, case_);
    const Character arm = fixtures::loadArm();
    std::unique_ptr<SkinningBackend> b = create(qPrintable(backend));
    Report report;
    if (case_ != "not-prepared") QVERIFY(b->prepare(arm, report));
    const size_t n = static_cast<size_t>(arm.mesh.vertexCount());
    Pose pose = arm.bindPose;
    std::vector<glm::vec3> positions(n, glm::vec3(42)), normals(n, glm::vec3(42));
    if (case_ == "pose-too-small") pose.resize(2);
    if (case_ == "positions-too-small") positions.resize(n - 1);
    if (case_ == "positions-too-large") positions.resize(n + 1, glm::vec3(42));
    if (case_ == "normals-wrong-size") normals.resize(3);
    QVERIFY(!b->skin(pose, positions, normals));
    QCOMPARE(positions[0], glm::vec3(42));  // nothing written
    QCOMPARE(normals[0], glm::vec3(42));
    if (case_ == "not-prepared" || case_ == "pose-too-small")
        QVERIFY(!b->deformInPlace(pose, true));
}

void TestPaletteSkinning::skinWritesNothingPastItsSpan() {
    // Outputs are sub-spans of larger buffers: the kernels' last vertex of a range must not
    // spill its 4th lane into the guard (or, with threads, into another range).
    std::mt19937 rng(7);
    const Character c = fixtures::consistentCharacter(rng, 8192 + 13, 9, 4);
    const size_t n = static_cast<size_t>(c.mesh.vertexCount());
    const Pose pose = fixtures::randomPose(rng, 9);
    for (const char* name : kFastBackends) {
        std::unique_ptr<SkinningBackend> b = create(name, 2);
        Report report;
        QVERIFY(b->prepare(c, report));
        std::vector<glm::vec3> positions(n + 4, glm::vec3(-7)), normals(n + 4, glm::vec3(-7));
        QVERIFY(b->skin(pose, std::span(positions).first(n), std::span(normals).first(n)));
        for (size_t g = n; g < n + 4; ++g) {
            QCOMPARE(positions[g], glm::vec3(-7));
            QCOMPARE(normals[g], glm::vec3(-7));
        }
    }
}

void TestPaletteSkinning::packedLayoutForTheShippedCharacter() {
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(*m_body, report);
    QVERIFY2(mesh, report.text().c_str());
    QVERIFY(mesh->layout == PaletteLayout::Packed4);
    QCOMPARE(mesh->vertexCount, 24327);
    QCOMPARE(mesh->jointCount, 62);
    QCOMPARE(mesh->packed.size(), size_t(24327));
    QVERIFY(mesh->bindResidual < 1e-6);
    // 32-byte vertex + 12-byte position written; with normals 12 more read and written.
    QCOMPARE(mesh->bytesPerVertex(false), size_t(44));
    QCOMPARE(mesh->bytesPerVertex(true), size_t(68));
    std::unique_ptr<SkinningBackend> b = create("cpu-lbs-palette");
    QVERIFY(b->prepare(*m_body, report));
    QCOMPARE(b->bytesPerVertex(false), size_t(44));
    QCOMPARE(b->bytesPerVertex(true), size_t(68));
    // Weights copied as they are, zero slots padded on joint 0.
    const std::span<const Influence> vertexSlots = m_body->mesh.influences(0);
    float sum = 0.0f;
    for (float w : mesh->packed[0].weights) sum += w;
    QVERIFY(std::fabs(sum - 1.0f) < 1e-5f);
    int k = 0;
    for (const Influence& in : vertexSlots) {
        if (in.weight == 0.0f) continue;
        QCOMPARE(int(mesh->packed[0].joints[k]), int(in.joint));
        QCOMPARE(mesh->packed[0].weights[k], in.weight);
        ++k;
    }
}

void TestPaletteSkinning::wideLayoutForManyInfluencesOrJoints() {
    std::mt19937 rng(11);
    Report report;
    std::optional<PaletteMesh> six =
        buildPaletteMesh(fixtures::consistentCharacter(rng, 50, 12, 6), report);
    QVERIFY(six && six->layout == PaletteLayout::Wide && six->slotCount == 6);
    QCOMPARE(six->bytesPerVertex(false), size_t(12 + 6 * (2 + 4) + 12));
    std::optional<PaletteMesh> many =
        buildPaletteMesh(fixtures::consistentCharacter(rng, 50, 300, 4), report);
    QVERIFY(many && many->layout == PaletteLayout::Wide && many->slotCount == 4);
}

void TestPaletteSkinning::threadCountResolves() {
    std::unique_ptr<SkinningBackend> b = create("cpu-lbs-palette");
    QCOMPARE(b->threadCount(), 1);
    b->setThreadCount(2);
    QCOMPARE(b->threadCount(), 2);
    b->setThreadCount(0);
    QCOMPARE(b->threadCount(), int(std::max(1u, std::thread::hardware_concurrency())));
    b->setThreadCount(1);
    QCOMPARE(b->threadCount(), 1);
    std::unique_ptr<SkinningBackend> glm = create("cpu-lbs-glm-scalar");
    glm->setThreadCount(2);
    QCOMPARE(glm->threadCount(), 1);  // single-threaded by design
    // Compiled per target like the SIMD kernels, it runs the same one (tst_glm_baseline).
    QCOMPARE(QString::fromStdString(glm->simdTarget()),
             QString::fromStdString(simd::dispatchedTargetName()));
}

void TestPaletteSkinning::shippedAnimationsUnderEveryTarget() {
    const std::vector<simd::KernelTarget> targets = simd::availableKernelTargets();
    QStringList names;
    for (const simd::KernelTarget& t : targets) names << QString::fromStdString(t.name);
    qInfo("SIMD targets here: %s", qPrintable(names.join(", ")));
    const FastBackends backends(*m_body);
    // Every clip a few times: a raw key (nearest, quaternions as stored) and two slerped times.
    struct Case {
        Pose pose;
        Reference ref;
        QString what;
    };
    std::vector<Case> cases;
    for (const Animation& clip : m_clips) {
        const double period = clip.frameCount() / double(clip.keyRate());
        for (double f : {0.0, 0.37, 0.81}) {
            SampleOptions options;
            if (f == 0.0) options.interpolation = Interpolation::Nearest;
            Pose pose;
            sample(clip, f * period, options, pose);
            Reference ref = reference(*m_body, pose);
            cases.push_back({std::move(pose), std::move(ref),
                             QString("%1 at %2").arg(QString::fromStdString(clip.name())).arg(f)});
        }
    }
    for (const simd::KernelTarget& target : targets) {
        simd::ScopedKernelTarget forced(target.bits);
        QCOMPARE(QString::fromStdString(backends.list[1]->simdTarget()),
                 QString::fromStdString(target.name));
        for (const Case& c : cases) {
            checkAll(backends, *m_body, c.pose, c.ref, c.what);
            if (QTest::currentTestFailed()) return;
        }
    }
}

void TestPaletteSkinning::oddVertexCounts() {
    std::mt19937 rng(3);
    for (int vertices : {1, 2, 3, 5, 7, 15, 17, 33, 101}) {
        const Character c = fixtures::consistentCharacter(rng, vertices, 5, std::min(vertices, 3));
        checkEveryTarget(c, fixtures::randomPose(rng, 5), QString("%1 vertices").arg(vertices));
        if (QTest::currentTestFailed()) return;
    }
}

void TestPaletteSkinning::influenceCounts_data() {
    QTest::addColumn<int>("influences");
    for (int k : {1, 2, 3, 4, 5, 6, 8}) QTest::newRow(qPrintable(QString::number(k))) << k;
}

void TestPaletteSkinning::influenceCounts() {
    QFETCH(int, influences);
    std::mt19937 rng(100 + influences);
    // Enough vertices for two thread ranges (kMinVerticesPerThread), and an odd count.
    const Character c = fixtures::consistentCharacter(rng, 8192 + 3, 12, influences);
    checkEveryTarget(c, fixtures::randomPose(rng, 12), QString("%1 influences").arg(influences));
}

void TestPaletteSkinning::moreThan256Joints() {
    std::mt19937 rng(5);
    const Character c = fixtures::consistentCharacter(rng, 2000 + 1, 300, 4);
    checkEveryTarget(c, fixtures::randomPose(rng, 300), "300 joints");
}

void TestPaletteSkinning::armFixture() {
    const Character arm = fixtures::loadArm();
    Report report;
    std::optional<Animation> bend =
        io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation", 3, report);
    QVERIFY2(bend, report.text().c_str());
    Pose pose;
    for (double t : {0.0, 0.11, 0.2, 0.37}) {
        sample(*bend, t, {}, pose);
        checkEveryTarget(arm, pose, QString("arm at %1").arg(t));
        if (QTest::currentTestFailed()) return;
    }
}

void TestPaletteSkinning::bindPoseGivesBindShape() {
    const size_t n = static_cast<size_t>(m_body->mesh.vertexCount());
    for (const char* name : kFastBackends) {
        std::unique_ptr<SkinningBackend> b = create(name, 2);
        Report report;
        QVERIFY(b->prepare(*m_body, report));
        std::vector<glm::vec3> p(n), nrm(n);
        QVERIFY(b->skin(m_body->bindPose, p, nrm));
        QVERIFY(b->deformInPlace(m_body->bindPose, true));
        QVERIFY(b->deformInPlace(m_body->bindPose, false));
        for (size_t v = 0; v < n; ++v) {
            QVERIFY2(glm::length(p[v] - m_body->mesh.positions()[v]) < 1e-5f, name);
            QVERIFY2(glm::length(nrm[v] - m_body->mesh.normals()[v]) < 1e-5f, name);
        }
    }
}

QTEST_APPLESS_MAIN(TestPaletteSkinning)
#include "tst_palette_skinning.moc"
