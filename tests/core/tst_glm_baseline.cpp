// The baseline GLM loop (cpu-lbs-glm-scalar, skinning/palette_glm_loop.h): validity first
// (GlmPaletteJob refuses bad sizes and writes nothing), then, under every SIMD target this
// machine runs (its per-target builds follow ScopedKernelTarget), agreement with the
// method's double-precision reference on Packed4 and Wide meshes: positions, unit normals,
// and unnormalised normals (their direction against the reference, their length against
// |sum_k w_k L_k n_bind| computed here in double), then a blend whose rotations cancel.

#include <QtTest>

#include "core/simd/skinning_kernels.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/palette_glm_loop.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/skinning_math.h"
#include "test_fixtures.h"

using namespace core;

namespace {

std::unique_ptr<SkinningBackend> createBaseline(const Character& c) {
    BackendRegistry registry;
    registerCpuBackends(registry);
    std::unique_ptr<SkinningBackend> b = registry.create("cpu-lbs-glm-scalar");
    Report report;
    if (!b || !b->prepare(c, report)) qFatal("cpu-lbs-glm-scalar: %s", report.text().c_str());
    return b;
}

// |sum_k w_k L_k n_bind| of vertex v in double, L_k the 3x3 part of joint k's skinning
// matrix: the length an unnormalised normal must have.
double blendedNormalLength(const Character& c, const Pose& pose, int v) {
    const glm::dvec3 nb(c.mesh.normals()[static_cast<size_t>(v)]);
    glm::dvec3 sum(0.0);
    for (const Influence& in : c.mesh.influences(v))
        sum += double(in.weight) * (skinningMatrix(c.bindPose, pose, in.joint).linear * nb);
    return glm::length(sum);
}

// Allowed error of a unit normal direction: 1e-5, widened where the blend is shorter than
// 0.1 (float round-off grows by 1 / length there; random poses produce such blends).
double allowedDirectionError(double blendLength) {
    return 1e-5 * std::max(1.0, 0.1 / blendLength);
}

struct Mismatch {
    int vertex = -1;  // -1: none
    QString what;
};

// Checks positions (and normals of `length`, unless empty) against the reference.
Mismatch compare(const Character& c, const Pose& pose, std::span<const glm::vec3> positions,
                 std::span<const glm::vec3> normals, NormalLength length) {
    std::vector<glm::dvec3> refPositions, refNormals;
    kLbsPaletteMethod.reference(c, pose, refPositions, &refNormals);
    const double size = std::max(1.0, double(c.mesh.size()));
    for (int v = 0; v < c.mesh.vertexCount(); ++v) {
        const size_t i = static_cast<size_t>(v);
        const double dp = glm::length(glm::dvec3(positions[i]) - refPositions[i]);
        if (dp > 1e-5 * size) return {v, QString("position off by %1").arg(dp)};
        if (normals.empty()) continue;
        const glm::dvec3 n(normals[i]);
        const double blend = blendedNormalLength(c, pose, v);
        if (length == NormalLength::Unnormalised) {
            const double dl = std::abs(glm::length(n) - blend);
            if (dl > 1e-5)
                return {v, QString("normal length %1, expected %2").arg(glm::length(n)).arg(blend)};
        }
        const glm::dvec3 direction = length == NormalLength::Unit ? n : glm::normalize(n);
        const double dn = glm::length(direction - refNormals[i]);
        if (dn > allowedDirectionError(blend))
            return {v, QString("normal direction off by %1").arg(dn)};
    }
    return {};
}

}  // namespace

class TestGlmBaseline : public QObject {
    Q_OBJECT

private slots:
    void jobRefusesBadSizes_data();
    void jobRefusesBadSizes();

    void followsTheForcedTarget();
    void matchesTheReferenceUnderEveryTarget_data();
    void matchesTheReferenceUnderEveryTarget();

    void cancellingRotationsKeepTheBindNormal();
};

void TestGlmBaseline::jobRefusesBadSizes_data() {
    QTest::addColumn<QString>("change");
    for (const char* row :
         {"no-mesh", "short-positions", "long-positions", "short-palette", "short-normals"})
        QTest::newRow(row) << QString(row);
}

void TestGlmBaseline::jobRefusesBadSizes() {
    QFETCH(QString, change);
    std::mt19937 rng(1);
    const Character c = fixtures::consistentCharacter(rng, 10, 3, 2);
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(c, report);
    QVERIFY(mesh);
    const std::vector<glm::mat4> palette(3, glm::mat4(1.0f));
    const glm::vec3 sentinel(7.0f);
    std::vector<glm::vec3> positions(11, sentinel), normals(10, sentinel);
    GlmPaletteJob job;
    job.mesh = &*mesh;
    job.palette = palette;
    job.outPositions = std::span(positions).first(10);
    job.outNormals = normals;
    QVERIFY(job.validate());  // the unchanged job is valid: each row breaks one thing
    if (change == "no-mesh") job.mesh = nullptr;
    if (change == "short-positions") job.outPositions = std::span(positions).first(9);
    if (change == "long-positions") job.outPositions = positions;
    if (change == "short-palette") job.palette = std::span(palette).first(2);
    if (change == "short-normals") job.outNormals = std::span(normals).first(9);
    QVERIFY(!job.validate());
    QVERIFY(!job.run());
    for (const glm::vec3& p : positions) QCOMPARE(p, sentinel);
    for (const glm::vec3& n : normals) QCOMPARE(n, sentinel);
}

void TestGlmBaseline::followsTheForcedTarget() {
    std::mt19937 rng(2);
    const Character c = fixtures::consistentCharacter(rng, 5, 2, 1);
    std::unique_ptr<SkinningBackend> baseline = createBaseline(c);
    const std::vector<simd::KernelTarget> targets = simd::availableKernelTargets();
    QVERIFY(!targets.empty());
    // Unforced, it runs the best target, as the SIMD kernels do.
    QCOMPARE(QString::fromStdString(glmLoopTargetName()),
             QString::fromStdString(targets.front().name));
    for (const simd::KernelTarget& target : targets) {
        simd::ScopedKernelTarget forced(target.bits);
        QCOMPARE(QString::fromStdString(glmLoopTargetName()), QString::fromStdString(target.name));
        QCOMPARE(QString::fromStdString(baseline->simdTarget()),
                 QString::fromStdString(target.name));
    }
    QCOMPARE(QString::fromStdString(baseline->simdTarget()),
             QString::fromStdString(targets.front().name));
}

void TestGlmBaseline::matchesTheReferenceUnderEveryTarget_data() {
    QTest::addColumn<int>("influences");
    QTest::addColumn<int>("joints");
    QTest::addColumn<bool>("wide");
    QTest::newRow("packed4-1") << 1 << 12 << false;
    QTest::newRow("packed4-3") << 3 << 12 << false;
    QTest::newRow("packed4-4") << 4 << 62 << false;
    QTest::newRow("wide-5") << 5 << 12 << true;
    QTest::newRow("wide-8") << 8 << 20 << true;
    QTest::newRow("wide-300-joints") << 4 << 300 << true;
}

void TestGlmBaseline::matchesTheReferenceUnderEveryTarget() {
    QFETCH(int, influences);
    QFETCH(int, joints);
    QFETCH(bool, wide);
    std::mt19937 rng(static_cast<unsigned>(10 * influences + joints));
    const Character c = fixtures::consistentCharacter(rng, 1001, joints, influences);  // odd count
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(c, report);
    QVERIFY(mesh);
    QCOMPARE(mesh->layout, wide ? PaletteLayout::Wide : PaletteLayout::Packed4);
    std::unique_ptr<SkinningBackend> baseline = createBaseline(c);
    const Pose pose = fixtures::randomPose(rng, joints);
    const size_t n = static_cast<size_t>(c.mesh.vertexCount());
    for (const simd::KernelTarget& target : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(target.bits);
        for (NormalLength length : {NormalLength::Unit, NormalLength::Unnormalised}) {
            std::vector<glm::vec3> positions(n), normals(n);
            QVERIFY(baseline->skin(pose, positions, normals, length));
            const Mismatch m = compare(c, pose, positions, normals, length);
            QVERIFY2(m.vertex < 0, qPrintable(QString("target %1, %2 normals, vertex %3: %4")
                                                  .arg(QString::fromStdString(target.name),
                                                       QString::fromLatin1(toString(length)))
                                                  .arg(m.vertex)
                                                  .arg(m.what)));
        }
        std::vector<glm::vec3> positions(n);
        QVERIFY(baseline->skin(pose, positions, {}));
        const Mismatch m = compare(c, pose, positions, {}, NormalLength::Unit);
        QVERIFY2(m.vertex < 0, qPrintable(QString("target %1, positions only, vertex %2: %3")
                                              .arg(QString::fromStdString(target.name))
                                              .arg(m.vertex)
                                              .arg(m.what)));
    }
}

void TestGlmBaseline::cancellingRotationsKeepTheBindNormal() {
    // Two joints at the origin and at +Y; isolated vertices (normal +Y, skinned_mesh.h) half
    // on each. Joint 1 turned 180 degrees about X maps +Y to -Y exactly, so the blended
    // normal is exactly 0: unit normals fall back to the bind normal, unnormalised ones are 0.
    core::RawMesh raw;
    raw.influencesPerVertex = 2;
    const glm::vec3 jointPositions[2] = {glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)};
    for (int v = 0; v < 3; ++v) {
        const glm::vec3 p(0.25f * float(v), 0.5f, -0.5f);
        raw.positions.push_back(p);
        raw.uvs.push_back({0.0f, 0.0f});
        for (std::uint32_t j = 0; j < 2; ++j)
            raw.influences.push_back({j, 0.5f, p - jointPositions[j]});
    }
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 2, report);
    QVERIFY2(mesh, report.text().c_str());
    Pose bind(2);
    bind.positions = {jointPositions[0], jointPositions[1]};
    std::optional<Character> c =
        buildCharacter("halves", fixtures::chainSkeleton(2), std::move(*mesh), bind, report);
    QVERIFY2(c, report.text().c_str());
    QCOMPARE(c->mesh.normals()[0], glm::vec3(0.0f, 1.0f, 0.0f));
    Pose pose = bind;
    pose.orientations[1] = glm::quat(0.0f, 1.0f, 0.0f, 0.0f);  // w x y z: 180 degrees about X
    std::unique_ptr<SkinningBackend> baseline = createBaseline(*c);
    for (const simd::KernelTarget& target : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(target.bits);
        std::vector<glm::vec3> positions(3), normals(3);
        QVERIFY(baseline->skin(pose, positions, normals, NormalLength::Unit));
        for (const glm::vec3& n : normals) QCOMPARE(n, glm::vec3(0.0f, 1.0f, 0.0f));
        QVERIFY(baseline->skin(pose, positions, normals, NormalLength::Unnormalised));
        for (const glm::vec3& n : normals) QCOMPARE(n, glm::vec3(0.0f));
        // Positions: (p + R_x(180) (p - j1) + j1) / 2 with j1 = (0, 1, 0) and
        // p = (x, 1/2, -1/2): ((x, 1/2, -1/2) + (x, 3/2, 1/2)) / 2 = (x, 1, 0).
        for (int v = 0; v < 3; ++v)
            QVERIFY(glm::length(positions[size_t(v)] - glm::vec3(0.25f * float(v), 1.0f, 0.0f)) <
                    1e-6f);
    }
}

QTEST_APPLESS_MAIN(TestGlmBaseline)
#include "tst_glm_baseline.moc"
