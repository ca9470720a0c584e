// Synthetic influence counts (core/influence_spread.h): on a hand-built character the kept
// and added joints and their weights are the ones worked out by hand; on the shipped
// character, for every K, each vertex has exactly K distinct non-zero influences summing to
// 1 that include its strongest original ones, the palette form accepts it, every CPU
// backend gives back the bind positions at the bind pose, and the seed formula on the new
// local positions agrees with the palette form on the bind positions at a random pose.

#include <QtTest>

#include <memory>
#include <set>

#include "core/influence_spread.h"
#include "core/quaternion.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "test_fixtures.h"

using namespace core;

namespace {

struct Expected {
    std::uint32_t joint;
    float weight;
};

// Four joints on the X axis at x = 0, 1, 2, 3, turned about different axes; three
// vertices: v0 at x = 0.9 on joint 0 alone, v1 at x = 2.2 on joints 1, 2, 3 (0.5, 0.3, 0.2,
// one padding slot), v2 at x = 0 on joints 3 and 0 (0.25, 0.75).
Character lineCharacter() {
    Pose bind(4);
    for (int j = 0; j < 4; ++j) {
        bind.positions[size_t(j)] = glm::vec3(float(j), 0.0f, 0.0f);
        bind.orientations[size_t(j)] =
            glm::angleAxis(0.3f * float(j + 1), glm::normalize(glm::vec3(1, j, 2)));
    }
    RawMesh raw;
    raw.positions = {{0.9f, 0.0f, 0.0f}, {2.2f, 0.1f, 0.0f}, {0.0f, 0.0f, 0.3f}};
    raw.uvs.assign(3, glm::vec2(0.0f));
    raw.influences = {{0, 1.0f, {}},  {0, 0, {}},     {0, 0, {}}, {0, 0, {}},     // v0
                      {1, 0.5f, {}},  {2, 0.3f, {}},  {0, 0, {}}, {3, 0.2f, {}},  // v1
                      {3, 0.25f, {}}, {0, 0.75f, {}}, {0, 0, {}}, {0, 0, {}}};    // v2
    raw.faceSizes = {3};
    raw.faceIndices = {0, 1, 2};
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 4, report);
    std::optional<Character> c =
        buildCharacter("line", fixtures::chainSkeleton(4), std::move(*mesh), bind, report);
    if (!c) qFatal("line character: %s", report.text().c_str());
    return std::move(*c);
}

Character shipped() {
    Report report;
    std::optional<Character> c = loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    if (!c) qFatal("cannot load body.basemesh: %s", report.text().c_str());
    return std::move(*c);
}

// Every backend the conformance suite knows, plus the 4-slot variants of the benchmarks.
std::vector<std::unique_ptr<SkinningBackend>> cpuBackends() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    std::vector<std::unique_ptr<SkinningBackend>> out;
    for (const BackendInfo& info : registry.list()) out.push_back(registry.create(info.name));
    out.push_back(makeCpuLbsPaletteBackend(false));
    out.push_back(makeCpuLbsSeedBackend(false));
    return out;
}

}  // namespace

Q_DECLARE_METATYPE(std::vector<std::vector<Expected>>)

class TestInfluenceSpread : public QObject {
    Q_OBJECT
private slots:
    void handBuiltWeightsAndJoints_data();
    void handBuiltWeightsAndJoints();
    void localPositionsComeFromTheBindPose();
    void keepsEverythingElse();
    void shippedHasExactlyKInfluences_data();
    void shippedHasExactlyKInfluences();
    void everyBackendGivesBackTheBindPositions();
    void seedAndPaletteFormsAgree();
};

void TestInfluenceSpread::handBuiltWeightsAndJoints_data() {
    QTest::addColumn<int>("k");
    QTest::addColumn<std::vector<std::vector<Expected>>>("expected");
    const float third = 0.2f / 3.0f;
    // Nearest to v0 (x = 0.9): joints 1 (0.1), 2 (1.1), 3 (2.1); to v2 (0, 0, 0.3): 1, 2.
    QTest::newRow("1: the largest only")
        << 1 << std::vector<std::vector<Expected>>{{{0, 1.0f}}, {{1, 1.0f}}, {{0, 1.0f}}};
    QTest::newRow("2: truncate v1, pad v0")
        << 2
        << std::vector<std::vector<Expected>>{
               {{0, 0.8f}, {1, 0.2f}}, {{1, 0.625f}, {2, 0.375f}}, {{0, 0.75f}, {3, 0.25f}}};
    QTest::newRow("3") << 3
                       << std::vector<std::vector<Expected>>{{{0, 0.8f}, {1, 0.1f}, {2, 0.1f}},
                                                             {{1, 0.5f}, {2, 0.3f}, {3, 0.2f}},
                                                             {{0, 0.6f}, {3, 0.2f}, {1, 0.2f}}};
    QTest::newRow("4: every joint")
        << 4
        << std::vector<std::vector<Expected>>{{{0, 0.8f}, {1, third}, {2, third}, {3, third}},
                                              {{1, 0.4f}, {2, 0.24f}, {3, 0.16f}, {0, 0.2f}},
                                              {{0, 0.6f}, {3, 0.2f}, {1, 0.1f}, {2, 0.1f}}};
}

void TestInfluenceSpread::handBuiltWeightsAndJoints() {
    QFETCH(int, k);
    QFETCH(std::vector<std::vector<Expected>>, expected);
    const Character spread = withInfluenceCount(lineCharacter(), k);
    QCOMPARE(spread.mesh.influencesPerVertex(), k);
    for (int v = 0; v < 3; ++v) {
        const std::span<const Influence> got = spread.mesh.influences(v);
        const std::vector<Expected>& want = expected[size_t(v)];
        QCOMPARE(got.size(), want.size());
        for (size_t s = 0; s < want.size(); ++s) {
            QCOMPARE(got[s].joint, want[s].joint);
            QVERIFY2(std::abs(got[s].weight - want[s].weight) < 1e-6f,
                     qPrintable(QString("vertex %1 slot %2: %3").arg(v).arg(s).arg(got[s].weight)));
        }
    }
}

void TestInfluenceSpread::localPositionsComeFromTheBindPose() {
    const Character line = lineCharacter();
    const Character spread = withInfluenceCount(line, 4);
    for (int v = 0; v < 3; ++v) {
        const glm::vec3 b = line.mesh.positions()[size_t(v)];
        for (const Influence& in : spread.mesh.influences(v)) {
            // Back to world with the bind pose, in float: the bind position.
            const glm::vec3 world = line.bindPose.positions[in.joint] +
                                    applyRotation(line.bindPose.orientations[in.joint], in.local);
            QVERIFY2(glm::length(world - b) < 1e-5f,
                     qPrintable(QString("vertex %1 joint %2").arg(v).arg(in.joint)));
        }
    }
    QVERIFY(perInfluenceBindResidual(spread.mesh, spread.bindPose) < 1e-6);
}

void TestInfluenceSpread::keepsEverythingElse() {
    const Character body = shipped();
    const Character spread = withInfluenceCount(body, 3);
    QCOMPARE(spread.name, body.name);
    QCOMPARE(spread.mesh.vertexCount(), body.mesh.vertexCount());
    QVERIFY(std::ranges::equal(spread.mesh.positions(), body.mesh.positions()));
    QVERIFY(std::ranges::equal(spread.mesh.uvs(), body.mesh.uvs()));
    QVERIFY(std::ranges::equal(spread.mesh.faceIndices(), body.mesh.faceIndices()));
    QVERIFY(std::ranges::equal(spread.skeleton.names(), body.skeleton.names()));
    QVERIFY(spread.bindPose == body.bindPose);
    QCOMPARE(spread.bindPoseSource, body.bindPoseSource);
}

void TestInfluenceSpread::shippedHasExactlyKInfluences_data() {
    QTest::addColumn<int>("k");
    for (int k = 1; k <= kMaxSyntheticInfluences; ++k)
        QTest::newRow(qPrintable(QString::number(k))) << k;
}

void TestInfluenceSpread::shippedHasExactlyKInfluences() {
    QFETCH(int, k);
    const Character body = shipped();
    const Character spread = withInfluenceCount(body, k);
    QCOMPARE(spread.mesh.influencesPerVertex(), k);
    for (int v = 0; v < body.mesh.vertexCount(); ++v) {
        const std::span<const Influence> got = spread.mesh.influences(v);
        double sum = 0;
        std::set<std::uint32_t> joints;
        for (const Influence& in : got) {
            QVERIFY(in.weight > 0.0f);
            sum += in.weight;
            joints.insert(in.joint);
        }
        QCOMPARE(joints.size(), size_t(k));
        QVERIFY2(std::abs(sum - 1.0) < 1e-5, qPrintable(QString("vertex %1: %2").arg(v).arg(sum)));
        // The original's strongest min(m, k) joints are kept (the largest weight first).
        std::vector<Influence> original;
        for (const Influence& in : body.mesh.influences(v))
            if (in.weight > 0.0f) original.push_back(in);
        std::stable_sort(
            original.begin(), original.end(),
            [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
        for (size_t i = 0; i < std::min(original.size(), size_t(k)); ++i)
            QCOMPARE(got[i].joint, original[i].joint);
    }
    Report report;
    QVERIFY2(acceptsBindPositionForm(spread, "test", report), report.text().c_str());
    const std::unique_ptr<SkinningBackend> palette = makeCpuLbsPaletteBackend();
    QVERIFY2(palette->prepare(spread, report), report.text().c_str());
}

void TestInfluenceSpread::everyBackendGivesBackTheBindPositions() {
    const Character body = shipped();
    for (const int k : {1, 4, 8}) {
        const Character spread = withInfluenceCount(body, k);
        const std::size_t n = size_t(spread.mesh.vertexCount());
        const float tolerance = 1e-5f * spread.mesh.size();
        for (const std::unique_ptr<SkinningBackend>& backend : cpuBackends()) {
            Report report;
            QVERIFY2(
                backend->prepare(spread, report),
                qPrintable(QString::fromStdString(backend->info().name + ": " + report.text())));
            std::vector<glm::vec3> positions(n), normals(n);
            QVERIFY(backend->skin(spread.bindPose, positions, normals));
            float worst = 0;
            for (size_t v = 0; v < n; ++v)
                worst = std::max(worst, glm::length(positions[v] - body.mesh.positions()[v]));
            QVERIFY2(worst <= tolerance,
                     qPrintable(QString("%1, k %2: %3 m")
                                    .arg(QString::fromStdString(backend->info().name))
                                    .arg(k)
                                    .arg(worst)));
        }
    }
}

void TestInfluenceSpread::seedAndPaletteFormsAgree() {
    // The seed formula reads the new local positions, the palette form the bind positions:
    // equal only if the locals are right.
    const Character spread = withInfluenceCount(shipped(), 6);
    std::mt19937 rng(11);
    const Pose pose = fixtures::randomPose(rng, spread.skeleton.jointCount());
    BackendRegistry registry;
    registerCpuBackends(registry);
    const std::unique_ptr<SkinningBackend> seed = registry.create("cpu-lbs-seed-scalar");
    const std::unique_ptr<SkinningBackend> palette = registry.create("cpu-lbs-palette");
    Report report;
    QVERIFY(seed->prepare(spread, report));
    QVERIFY(palette->prepare(spread, report));
    const std::size_t n = size_t(spread.mesh.vertexCount());
    std::vector<glm::vec3> ps(n), ns(n), pp(n), np(n);
    QVERIFY(seed->skin(pose, ps, ns));
    QVERIFY(palette->skin(pose, pp, np));
    float worst = 0;
    for (size_t v = 0; v < n; ++v) worst = std::max(worst, glm::length(ps[v] - pp[v]));
    QVERIFY2(worst < 1e-4f * spread.mesh.size(), qPrintable(QString::number(worst)));
}

QTEST_APPLESS_MAIN(TestInfluenceSpread)
#include "tst_influence_spread.moc"
