// Dual quaternion skinning (core/skinning/dqs.h), checked against cases computed by hand or
// by geometry, not by the code under test: a single influence is rigid (= linear blend); a
// cylinder twisted by 180 degrees keeps its radius (linear blend collapses it to the axis);
// a blend of pure translations is the weighted translation; q and -q are the same joint;
// normals stay unit length; the degenerate-blend fallback is linear blend and is counted;
// and the SIMD kernel agrees with the scalar vertex code under every Highway target, on
// both layouts, over any vertex range, and with the shipped clips at 1 and 2 threads.

#include <QtTest>
#include <cmath>
#include <numbers>
#include <random>

#include "core/io/animation_io.h"
#include "core/quaternion.h"
#include "core/sampling.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/dqs.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

constexpr int kRings = 41;     // along x in [0, 2]
constexpr int kSegments = 24;  // around the axis
constexpr float kRadius = 0.1f;

// A cylinder of radius kRadius along +x from 0 to 2 on two joints (joint 0 at the origin,
// joint 1 at x = 1, bind orientations identity); the weight of joint 1 ramps linearly from
// 0 at x = 0.5 to 1 at x = 1.5.
Character twoJointCylinder() {
    RawMesh raw;
    raw.influencesPerVertex = 2;
    const glm::vec3 joint1(1, 0, 0);
    for (int r = 0; r < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const float x = 2.0f * float(r) / float(kRings - 1);
            const float a = 2.0f * std::numbers::pi_v<float> * float(s) / float(kSegments);
            const glm::vec3 p(x, kRadius * std::cos(a), kRadius * std::sin(a));
            const float w1 = std::clamp(x - 0.5f, 0.0f, 1.0f);
            raw.positions.push_back(p);
            raw.uvs.push_back({0, 0});
            raw.influences.push_back({0, 1.0f - w1, p});
            raw.influences.push_back({1, w1, p - joint1});
        }
    for (int r = 0; r + 1 < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const auto at = [](int ring, int seg) {
                return std::uint32_t(ring * kSegments + seg % kSegments);
            };
            raw.faceSizes.push_back(4);
            raw.faceIndices.insert(raw.faceIndices.end(),
                                   {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
        }
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 2, report);
    Pose bind(2);
    bind.positions[1] = joint1;
    return std::move(
        *buildCharacter("cylinder", fixtures::chainSkeleton(2), std::move(*mesh), bind, report));
}

// Joint 1 twisted by `degrees` about the cylinder's axis (+x), in place.
Pose twisted(float degrees) {
    Pose pose(2);
    pose.positions[1] = glm::vec3(1, 0, 0);
    pose.orientations[1] = glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0));
    return pose;
}

struct Skinned {
    std::vector<glm::vec3> positions, normals;
};

Skinned skinWith(std::unique_ptr<SkinningBackend> backend, const Character& c, const Pose& pose) {
    Report report;
    if (!backend->prepare(c, report)) qFatal("%s", report.text().c_str());
    Skinned out{std::vector<glm::vec3>(size_t(c.mesh.vertexCount())),
                std::vector<glm::vec3>(size_t(c.mesh.vertexCount()))};
    if (!backend->skin(pose, out.positions, out.normals)) qFatal("skin() failed");
    return out;
}

// Smallest and largest distance to the x axis over the ring of vertices at x = 1 (weights
// 0.5 / 0.5).
std::pair<double, double> midRingRadius(const Skinned& s) {
    const int ring = (kRings - 1) / 2;
    double lo = 1e30, hi = 0.0;
    for (int k = 0; k < kSegments; ++k) {
        const glm::vec3 p = s.positions[size_t(ring * kSegments + k)];
        const double r = std::hypot(double(p.y), double(p.z));
        lo = std::min(lo, r);
        hi = std::max(hi, r);
    }
    return {lo, hi};
}

// A dual-quaternion kernel input over a PaletteMesh built by hand (for the fallback case).
struct HandMesh {
    PaletteMesh mesh;
    simd::AlignedVector<float> dq;
};

}  // namespace

class TestDqs : public QObject {
    Q_OBJECT
private slots:
    void refusesResidualTheFormCannotHold();
    void singleInfluenceIsRigid();
    void twistKeepsTheRadius();
    void translationsBlendLinearly();
    void antipodalJointsAgree();
    void normalsStayUnit();
    void degenerateBlendFallsBackAndIsCounted();
    void shippedClipsOnEveryTargetAndThreadCount();
    void kernelMatchesScalarOnEveryTarget_data();
    void kernelMatchesScalarOnEveryTarget();
};

void TestDqs::refusesResidualTheFormCannotHold() {
    Character arm = fixtures::loadArm();
    arm.bindPose.positions[1] += glm::vec3(0.0f, 0.05f, 0.0f);  // locals now disagree
    Report report;
    QVERIFY(!makeCpuDqsBackend()->prepare(arm, report));
    QVERIFY2(QString::fromStdString(report.firstError())
                 .contains("dual quaternion skinning: per-influence bind residual"),
             report.text().c_str());
}

void TestDqs::singleInfluenceIsRigid() {
    // Every vertex on one joint: DQS and LBS both give that joint's rigid transform, which
    // is p_j + q_j x (the seed formula with one weight).
    std::mt19937 rng(5);
    const Character c = fixtures::consistentCharacter(rng, 257, 9, 1);
    const Pose pose = fixtures::randomPose(rng, 9);
    const Skinned dqs = skinWith(makeCpuDqsBackend(), c, pose);
    std::vector<glm::dvec3> lbs, lbsNormals;
    referenceSkinLbs(c.mesh, pose, lbs, &c.bindPose, &lbsNormals);
    for (size_t v = 0; v < lbs.size(); ++v) {
        QVERIFY(glm::length(glm::dvec3(dqs.positions[v]) - lbs[v]) <= 1e-5 * c.mesh.size());
        QVERIFY(glm::length(glm::dvec3(dqs.normals[v]) - lbsNormals[v]) <= 1e-5);
    }
}

void TestDqs::twistKeepsTheRadius() {
    const Character c = twoJointCylinder();
    const Pose pose = twisted(180.0f);
    const auto [dqLo, dqHi] = midRingRadius(skinWith(makeCpuDqsBackend(), c, pose));
    const auto [lbsLo, lbsHi] = midRingRadius(skinWith(makeCpuLbsPaletteBackend(), c, pose));
    qInfo("mid-ring radius at 180 deg: DQS %.6f..%.6f, LBS %.6f..%.6f (rest %.3f)", dqLo, dqHi,
          lbsLo, lbsHi, double(kRadius));
    QVERIFY(std::abs(dqLo - kRadius) <= 0.01 * kRadius &&
            std::abs(dqHi - kRadius) <= 0.01 * kRadius);
    QVERIFY(lbsHi <= 1e-5);  // the candy wrapper: every vertex of the ring on the axis
    // And in between: DQS turns the ring by half the twist, keeping the radius.
    const Skinned quarter = skinWith(makeCpuDqsBackend(), c, twisted(90.0f));
    const int ring = (kRings - 1) / 2;
    const glm::vec3 p = quarter.positions[size_t(ring * kSegments)];  // bind (1, r, 0)
    QVERIFY(glm::length(p - glm::vec3(1.0f, kRadius * std::cos(glm::radians(45.0f)),
                                      kRadius * std::sin(glm::radians(45.0f)))) <= 1e-6f);
}

void TestDqs::translationsBlendLinearly() {
    // Pure translations (every orientation the bind's): y = b + sum_k w_k t_jk.
    std::mt19937 rng(8);
    const Character c = fixtures::consistentCharacter(rng, 300, 6, 3);
    Pose pose = c.bindPose;
    std::vector<glm::vec3> shift(6);
    for (int j = 0; j < 6; ++j) {
        shift[size_t(j)] = fixtures::randomVec(rng, 0.7f);
        pose.positions[size_t(j)] += shift[size_t(j)];
    }
    const Skinned dqs = skinWith(makeCpuDqsBackend(), c, pose);
    for (int v = 0; v < c.mesh.vertexCount(); ++v) {
        glm::dvec3 expected(c.mesh.positions()[size_t(v)]);
        for (const Influence& in : c.mesh.influences(v))
            expected += double(in.weight) * glm::dvec3(shift[in.joint]);
        QVERIFY(glm::length(glm::dvec3(dqs.positions[size_t(v)]) - expected) <=
                1e-5 * c.mesh.size());
        QVERIFY(glm::length(dqs.normals[size_t(v)] - c.mesh.normals()[size_t(v)]) <=
                1e-5f);  // no rotation
    }
}

void TestDqs::antipodalJointsAgree() {
    std::mt19937 rng(13);
    const Character c = fixtures::consistentCharacter(rng, 300, 7, 4);
    Pose pose = fixtures::randomPose(rng, 7);
    const Skinned a = skinWith(makeCpuDqsBackend(), c, pose);
    for (int j : {0, 3, 5})
        pose.orientations[size_t(j)] = -pose.orientations[size_t(j)];  // same rotations
    const Skinned b = skinWith(makeCpuDqsBackend(), c, pose);
    for (size_t v = 0; v < a.positions.size(); ++v) {
        QVERIFY(glm::length(a.positions[v] - b.positions[v]) <= 1e-5f * c.mesh.size());
        QVERIFY(glm::length(a.normals[v] - b.normals[v]) <= 1e-5f);
    }
}

void TestDqs::normalsStayUnit() {
    std::mt19937 rng(21);
    const Character c = fixtures::consistentCharacter(rng, 500, 12, 4);
    for (int trial = 0; trial < 4; ++trial) {
        const Skinned s = skinWith(makeCpuDqsBackend(), c, fixtures::randomPose(rng, 12));
        for (const glm::vec3& n : s.normals) QVERIFY(std::abs(glm::length(n) - 1.0f) <= 1e-5f);
    }
}

void TestDqs::degenerateBlendFallsBackAndIsCounted() {
    // Weights far from summing to 1 (built by hand: meshes renormalise theirs) make the
    // blended real part tiny: the vertex is then skinned by linear blend, and counted.
    const Character c = twoJointCylinder();
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(c, report);
    QVERIFY(mesh);
    const Pose pose = twisted(60.0f);
    simd::AlignedVector<float> dq(2 * kDqsJointFloats);
    QVERIFY(computeDqsJointData(c.bindPose, pose, dq));
    const size_t n = size_t(mesh->vertexCount);
    const size_t odd = 5 * kSegments + 3;
    for (int k = 0; k < kPackedSlots; ++k) mesh->packed[odd].weights[k] *= 1e-5f;
    std::vector<float> out(3 * n), outNormals(3 * n);
    std::atomic<std::size_t> fallbacks{0};
    simd::DqsKernelArgs args;
    args.packed = mesh->packed.data();
    args.dualQuaternions = dq.data();
    args.bindNormals = mesh->normals.data();
    args.outPositions = out.data();
    args.outNormals = outNormals.data();
    args.fallbacks = &fallbacks;
    simd::skinDqsRange(args, 0, n);
    QCOMPARE(fallbacks.load(), std::size_t(1));
    // Linear blend with those weights: sum_k w_k S_jk b (tiny), computed from the poses.
    const PaletteVertex& pv = mesh->packed[odd];
    glm::dvec3 expected(0.0);
    for (int k = 0; k < kPackedSlots; ++k) {
        const int j = pv.joints[k];
        const glm::dvec3 b(pv.position[0], pv.position[1], pv.position[2]);
        const glm::dvec3 local = b - glm::dvec3(c.bindPose.positions[size_t(j)]);
        const glm::dquat q(pose.orientations[size_t(j)]);
        expected += double(pv.weights[k]) * (glm::dvec3(pose.positions[size_t(j)]) + q * local);
    }
    const glm::dvec3 got(out[3 * odd], out[3 * odd + 1], out[3 * odd + 2]);
    QVERIFY2(glm::length(got - expected) <= 1e-9,
             qPrintable(QString::number(glm::length(got - expected))));
    // Through the backend the count is what lastFallbackCount() reports: 0 on a real mesh.
    auto backend = makeCpuDqsBackend();
    QVERIFY(backend->prepare(c, report));
    QVERIFY(backend->deformInPlace(pose, true));
    QCOMPARE(backend->lastFallbackCount(), std::size_t(0));
}

void TestDqs::shippedClipsOnEveryTargetAndThreadCount() {
    Report report;
    std::optional<Character> body =
        loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(body, report.text().c_str());
    const double size = body->mesh.size();
    for (const char* name : {"walk", "run", "wave", "jump", "idle", "twist"}) {
        const std::string file = std::string(SKIN_SHIPPED_DATA_DIR "/anim/") + name + ".animation";
        std::optional<Animation> clip =
            io::readAnimationFile(file, body->skeleton.jointCount(), report);
        QVERIFY2(clip, report.text().c_str());
        Pose pose;
        sample(*clip, 0.37 * clip->duration(true), {}, pose);
        std::vector<glm::dvec3> rp, rn;
        kDqsMethod.reference(*body, pose, rp, &rn);
        for (const simd::KernelTarget& t : simd::availableKernelTargets()) {
            simd::ScopedKernelTarget forced(t.bits);
            for (int threads : {1, 2}) {
                auto b = makeCpuDqsBackend();
                b->setThreadCount(threads);
                const Skinned s = skinWith(std::move(b), *body, pose);
                double dp = 0.0, dn = 0.0;
                for (size_t v = 0; v < rp.size(); ++v) {
                    dp = std::max(dp, glm::length(glm::dvec3(s.positions[v]) - rp[v]));
                    dn = std::max(dn, glm::length(glm::dvec3(s.normals[v]) - rn[v]));
                }
                const QString where = QString("%1, %2, %3 thread(s)")
                                          .arg(name, QString::fromStdString(t.name))
                                          .arg(threads);
                QVERIFY2(dp <= 1e-5 * size,
                         qPrintable(where + QString(": %1 x size").arg(dp / size)));
                QVERIFY2(dn <= 1e-5, qPrintable(where + QString(": normal %1").arg(dn)));
            }
        }
    }
}

void TestDqs::kernelMatchesScalarOnEveryTarget_data() {
    QTest::addColumn<int>("influences");
    QTest::addColumn<int>("joints");
    QTest::newRow("packed-4") << 4 << 20;
    QTest::newRow("packed-2") << 2 << 20;
    QTest::newRow("wide-7-influences") << 7 << 20;
    QTest::newRow("wide-300-joints") << 4 << 300;
}

void TestDqs::kernelMatchesScalarOnEveryTarget() {
    QFETCH(int, influences);
    QFETCH(int, joints);
    std::mt19937 rng(34);
    const Character c = fixtures::consistentCharacter(rng, 61, joints, influences);
    Report report;
    std::optional<PaletteMesh> mesh = buildPaletteMesh(c, report);
    QVERIFY(mesh);
    QCOMPARE(mesh->layout,
             influences <= 4 && joints <= 256 ? PaletteLayout::Packed4 : PaletteLayout::Wide);
    const Pose pose = fixtures::randomPose(rng, joints);
    simd::AlignedVector<float> dq(size_t(joints) * kDqsJointFloats);
    QVERIFY(computeDqsJointData(c.bindPose, pose, dq));
    const size_t n = size_t(mesh->vertexCount);
    auto argsFor = [&](std::vector<float>& p, std::vector<float>& nrm) {
        simd::DqsKernelArgs a;
        a.layout = mesh->layout;
        a.packed = mesh->packed.data();
        a.positions = mesh->positions.data();
        a.joints = mesh->joints.data();
        a.weights = mesh->weights.data();
        a.slotCount = mesh->slotCount;
        a.dualQuaternions = dq.data();
        a.bindNormals = mesh->normals.data();
        a.outPositions = p.data();
        a.outNormals = nrm.data();
        return a;
    };
    std::vector<float> scalarP(3 * n), scalarN(3 * n);
    const simd::DqsKernelArgs scalarArgs = argsFor(scalarP, scalarN);
    for (size_t v = 0; v < n; ++v) simd::skinDqsVertex(scalarArgs, v);
    const float kSentinel = 12345.0f;
    const std::pair<size_t, size_t> ranges[] = {{0, n},  {0, 1},  {3, 4}, {1, 6},
                                                {5, 22}, {7, 60}, {13, n}};
    for (const simd::KernelTarget& t : simd::availableKernelTargets()) {
        simd::ScopedKernelTarget forced(t.bits);
        for (const auto& [begin, end] : ranges) {
            std::vector<float> p(3 * n, kSentinel), nrm(3 * n, kSentinel);
            simd::skinDqsRange(argsFor(p, nrm), begin, end);
            const QString where =
                QString("%1 [%2, %3)").arg(QString::fromStdString(t.name)).arg(begin).arg(end);
            for (size_t i = 0; i < 3 * n; ++i) {
                const bool inside = i >= 3 * begin && i < 3 * end;
                if (!inside) {
                    QVERIFY2(p[i] == kSentinel && nrm[i] == kSentinel,
                             qPrintable(where + ": wrote outside its range"));
                    continue;
                }
                QVERIFY2(std::abs(p[i] - scalarP[i]) <= 1e-6f * c.mesh.size(), qPrintable(where));
                QVERIFY2(std::abs(nrm[i] - scalarN[i]) <= 1e-6f, qPrintable(where));
            }
        }
    }
}

QTEST_APPLESS_MAIN(TestDqs)
#include "tst_dqs.moc"
