// The SIMD kernels themselves (core/simd/skinning_kernels.h), under every target compiled
// and supported here: each range call writes exactly its own vertices (the contract that
// lets threads split a mesh), results agree with the double-precision reference whatever
// the range boundaries, and the dispatcher reports the target it runs.

#include <QtTest>

#include "core/quaternion.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "test_fixtures.h"

using namespace core;

namespace {

constexpr float kSentinel = -12345.0f;

struct Outputs {
    std::vector<float> positions, normals;
    explicit Outputs(size_t n) : positions(3 * n, kSentinel), normals(3 * n, kSentinel) {}
};

// Max distance to the reference over vertices [begin, end) (positions, normals), and
// whether every float outside the range still holds the sentinel.
struct Check {
    double position = 0, normal = 0;
    bool outsideUntouched = true;
};

Check check(const Character& c, const Pose& pose, const Outputs& out, size_t begin, size_t end) {
    std::vector<glm::dvec3> rp, rn;
    referenceSkinLbs(c.mesh, pose, rp, &c.bindPose, &rn);
    Check r;
    for (size_t v = 0; v < rp.size(); ++v) {
        const bool inside = v >= begin && v < end;
        for (int i = 0; i < 3; ++i) {
            const float p = out.positions[3 * v + size_t(i)], n = out.normals[3 * v + size_t(i)];
            if (!inside && (p != kSentinel || n != kSentinel)) r.outsideUntouched = false;
            if (inside) {
                r.position = std::max(r.position, std::fabs(double(p) - rp[v][i]));
                r.normal = std::max(r.normal, std::fabs(double(n) - rn[v][i]));
            }
        }
    }
    return r;
}

}  // namespace

class TestSimdKernels : public QObject {
    Q_OBJECT
private slots:
    void targetsAreListedAndForced();
    void paletteRangesWriteOnlyTheirVertices_data();
    void paletteRangesWriteOnlyTheirVertices();
    void seedRangesWriteOnlyTheirVertices();
    void emptyRangeWritesNothing();
};

void TestSimdKernels::targetsAreListedAndForced() {
    const std::vector<simd::KernelTarget> targets = simd::availableKernelTargets();
    QVERIFY(!targets.empty());
    // The scalar fallback is always compiled and always runs.
    QCOMPARE(QString::fromStdString(targets.back().name), QString("SCALAR"));
    QCOMPARE(simd::dispatchedTargetName(), targets.front().name);  // the best one by default
    for (const simd::KernelTarget& t : targets) {
        simd::ScopedKernelTarget forced(t.bits);
        QCOMPARE(simd::dispatchedTargetName(), t.name);
        QCOMPARE(simd::availableKernelTargets().size(), size_t(1));
    }
    QCOMPARE(simd::availableKernelTargets().size(), targets.size());  // restored
}

void TestSimdKernels::paletteRangesWriteOnlyTheirVertices_data() {
    QTest::addColumn<int>("influences");
    QTest::addColumn<int>("joints");
    QTest::newRow("packed") << 4 << 20;
    QTest::newRow("wide-influences") << 6 << 20;
    QTest::newRow("wide-joints") << 2 << 270;
}

void TestSimdKernels::paletteRangesWriteOnlyTheirVertices() {
    QFETCH(int, influences);
    QFETCH(int, joints);
    std::mt19937 rng(21);
    const Character c = fixtures::consistentCharacter(rng, 61, joints, influences);
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(c, report);
    QVERIFY2(mesh, report.text().c_str());
    const Pose pose = fixtures::randomPose(rng, joints);
    simd::AlignedVector<float> matrices(size_t(joints) * kMatrixFloats);
    QVERIFY(computePaletteJointData(c.bindPose, pose, matrices));
    const size_t n = size_t(mesh->vertexCount);
    const std::pair<size_t, size_t> ranges[] = {{0, n},  {0, 1},  {3, 4}, {1, 6},
                                                {5, 22}, {7, 60}, {13, n}};
    for (const simd::KernelTarget& t : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(t.bits);
        for (const auto& [begin, end] : ranges) {
            Outputs out(n);
            simd::PaletteKernelArgs args;
            args.layout = mesh->layout;
            args.packed = mesh->packed.data();
            args.positions = mesh->positions.data();
            args.joints = mesh->joints.data();
            args.weights = mesh->weights.data();
            args.slotCount = mesh->slotCount;
            args.matrices = matrices.data();
            args.bindNormals = mesh->normals.data();
            args.outPositions = out.positions.data();
            args.outNormals = out.normals.data();
            simd::skinPaletteRange(args, begin, end);
            const Check r = check(c, pose, out, begin, end);
            const QString where =
                QString("%1 [%2, %3)").arg(QString::fromStdString(t.name)).arg(begin).arg(end);
            QVERIFY2(r.outsideUntouched, qPrintable(where + ": wrote outside its range"));
            QVERIFY2(r.position <= 1e-5 * c.mesh.size(),
                     qPrintable(where + QString(": %1").arg(r.position)));
            QVERIFY2(r.normal <= 1e-5, qPrintable(where + QString(": normal %1").arg(r.normal)));
        }
    }
}

void TestSimdKernels::seedRangesWriteOnlyTheirVertices() {
    std::mt19937 rng(33);
    const Character c = fixtures::consistentCharacter(rng, 37, 10, 3);
    const Pose pose = fixtures::randomPose(rng, 10);
    simd::AlignedVector<float> jointMatrices(10 * kMatrixFloats),
        normalMatrices(10 * kMatrixFloats);
    for (size_t j = 0; j < 10; ++j) {
        writeRigidMatrix(pose.orientations[j], pose.positions[j],
                         &jointMatrices[j * kMatrixFloats]);
        writeRigidMatrix(pose.orientations[j] * glm::conjugate(c.bindPose.orientations[j]),
                         glm::vec3(0), &normalMatrices[j * kMatrixFloats]);
    }
    const size_t n = 37;
    simd::AlignedVector<float> bindNormals(3 * n + kNormalPadding, 0.0f);
    for (size_t v = 0; v < n; ++v)
        for (int i = 0; i < 3; ++i) bindNormals[3 * v + size_t(i)] = c.mesh.normals()[v][i];
    for (const simd::KernelTarget& t : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(t.bits);
        for (const auto& [begin, end] :
             {std::pair<size_t, size_t>{0, n}, {2, 3}, {4, 9}, {9, 37}}) {
            Outputs out(n);
            simd::SeedKernelArgs args;
            args.influences = c.mesh.influences().data();
            args.slotCount = c.mesh.influencesPerVertex();
            args.jointMatrices = jointMatrices.data();
            args.normalMatrices = normalMatrices.data();
            args.bindNormals = bindNormals.data();
            args.outPositions = out.positions.data();
            args.outNormals = out.normals.data();
            simd::skinSeedRange(args, begin, end);
            const Check r = check(c, pose, out, begin, end);
            const QString where =
                QString("%1 [%2, %3)").arg(QString::fromStdString(t.name)).arg(begin).arg(end);
            QVERIFY2(r.outsideUntouched, qPrintable(where + ": wrote outside its range"));
            QVERIFY2(r.position <= 1e-5 * c.mesh.size(),
                     qPrintable(where + QString(": %1").arg(r.position)));
            QVERIFY2(r.normal <= 1e-5, qPrintable(where + QString(": normal %1").arg(r.normal)));
        }
    }
}

void TestSimdKernels::emptyRangeWritesNothing() {
    simd::PaletteKernelArgs args;  // all null: an empty range must not touch anything
    simd::skinPaletteRange(args, 5, 5);
    simd::skinPaletteRange(args, 7, 3);
    simd::SeedKernelArgs seed;
    simd::skinSeedRange(seed, 0, 0);
}

QTEST_APPLESS_MAIN(TestSimdKernels)
#include "tst_simd_kernels.moc"
