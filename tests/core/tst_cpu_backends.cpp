// CPU backends through the registry: listing, creation, prepare/skin contract, and
// agreement with the double-precision reference on the arm fixture and on random data.

#include <QtTest>

#include "core/benchmark_runner.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "test_fixtures.h"

using namespace core;

namespace {

core::Character randomCharacter(std::mt19937& rng, int vertices, int joints) {
    RawSkeleton raw;
    for (int j = 0; j < joints; ++j) {
        raw.names.push_back("j" + std::to_string(j));
        raw.parents.push_back(j - 1);
    }
    Report report;
    std::optional<Skeleton> skeleton = buildSkeleton(raw, report);
    std::optional<Character> c = buildCharacter("random", std::move(*skeleton),
                                                fixtures::randomMesh(rng, vertices, joints, 4),
                                                fixtures::randomPose(rng, joints), report);
    return std::move(*c);
}

std::unique_ptr<SkinningBackend> cpuBackend(const char* name) {
    BackendRegistry registry;
    registerCpuBackends(registry);
    return registry.create(name);
}

// max |backend - reference| for positions and max angle-ish error for normals.
std::pair<double, double> compareWithReference(SkinningBackend& backend, const Character& c,
                                               const Pose& pose) {
    const size_t n = static_cast<size_t>(c.mesh.vertexCount());
    std::vector<glm::vec3> positions(n), normals(n);
    if (!backend.skin(pose, positions, normals)) return {1e30, 1e30};
    std::vector<glm::dvec3> refPositions, refNormals;
    referenceSkinLbs(c.mesh, pose, refPositions, &c.bindPose, &refNormals);
    double dp = 0.0, dn = 0.0;
    for (size_t v = 0; v < n; ++v) {
        dp = std::max(dp, glm::length(glm::dvec3(positions[v]) - refPositions[v]));
        dn = std::max(dn, glm::length(glm::dvec3(normals[v]) - refNormals[v]));
    }
    return {dp, dn};
}

}  // namespace

class TestCpuBackends : public QObject {
    Q_OBJECT
private slots:
    void registryListsCpuBackends();
    void unknownNameGivesNull();
    void skinRefusesBadCalls_data();
    void skinRefusesBadCalls();
    void seedMatchesReferenceOnArm();
    void seedMatchesReferenceOnRandomData();
    void rigidEqualsSeedWhereOneJointRules();
    void bindPoseGivesBindShape();
};

void TestCpuBackends::registryListsCpuBackends() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    const std::vector<BackendInfo> list = registry.list();
    const char* const expected[] = {"cpu-rigid",       "cpu-lbs-seed",       "cpu-lbs-seed-scalar",
                                    "cpu-lbs-palette", "cpu-lbs-glm-scalar", "cpu-dqs"};
    QCOMPARE(list.size(), std::size(expected));
    for (size_t i = 0; i < list.size(); ++i) {
        QCOMPARE(QString::fromStdString(list[i].name), QString(expected[i]));
        QVERIFY(list[i].device == SkinningDevice::Cpu);
        QVERIFY(!list[i].label.empty() && !list[i].description.empty());
        QVERIFY(list[i].method() == (i == 0   ? SkinningMethod::Rigid
                                     : i == 5 ? SkinningMethod::DualQuaternion
                                              : SkinningMethod::LinearBlend));
    }
    QCOMPARE(QString(kBaselineBackend), QString(expected[4]));
    QVERIFY(registry.find("cpu-lbs-seed") != nullptr);
    std::unique_ptr<SkinningBackend> b = registry.create("cpu-lbs-seed");
    QVERIFY(b);
    QCOMPARE(QString::fromStdString(b->info().name), QString("cpu-lbs-seed"));
}

void TestCpuBackends::unknownNameGivesNull() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    QVERIFY(registry.find("gpu-lbs-seed") == nullptr);
    QVERIFY(registry.create("nope") == nullptr);
}

void TestCpuBackends::skinRefusesBadCalls_data() {
    QTest::addColumn<QString>("case_");
    QTest::newRow("not-prepared") << "not-prepared";
    QTest::newRow("pose-too-small") << "pose-too-small";
    QTest::newRow("positions-too-small") << "positions-too-small";
    QTest::newRow("normals-wrong-size") << "normals-wrong-size";
}

void TestCpuBackends::skinRefusesBadCalls() {
    QFETCH(QString, case_);
    const Character arm = fixtures::loadArm();
    std::unique_ptr<SkinningBackend> b = makeCpuLbsSeedBackend();
    Report report;
    if (case_ != "not-prepared") QVERIFY(b->prepare(arm, report));
    const size_t n = static_cast<size_t>(arm.mesh.vertexCount());
    Pose pose = arm.bindPose;
    std::vector<glm::vec3> positions(n, glm::vec3(42)), normals(n);
    if (case_ == "pose-too-small") pose.resize(2);
    if (case_ == "positions-too-small") positions.resize(n - 1, glm::vec3(42));
    if (case_ == "normals-wrong-size") normals.resize(3);
    QVERIFY(!b->skin(pose, positions, normals));
    QCOMPARE(positions[0], glm::vec3(42));  // nothing written
}

void TestCpuBackends::seedMatchesReferenceOnArm() {
    const Character arm = fixtures::loadArm();
    Report report;
    std::optional<Animation> bend =
        io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation", 3, report);
    QVERIFY2(bend, report.text().c_str());
    for (const char* name : {"cpu-lbs-seed", "cpu-lbs-seed-scalar"}) {
        std::unique_ptr<SkinningBackend> b = cpuBackend(name);
        QVERIFY(b->prepare(arm, report));
        Pose pose;
        for (double t : {0.0, 0.11, 0.2, 0.37}) {
            sample(*bend, t, {}, pose);
            const auto [dp, dn] = compareWithReference(*b, arm, pose);
            QVERIFY2(dp <= 1e-5 * arm.mesh.size(),
                     qPrintable(QString("position error %1").arg(dp)));
            QVERIFY2(dn <= 1e-5, qPrintable(QString("normal error %1").arg(dn)));
        }
    }
}

void TestCpuBackends::seedMatchesReferenceOnRandomData() {
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 5; ++trial) {
        const Character c = randomCharacter(rng, 500, 12);
        const Pose pose = fixtures::randomPose(rng, 12);
        for (const char* name : {"cpu-lbs-seed", "cpu-lbs-seed-scalar"}) {
            std::unique_ptr<SkinningBackend> b = cpuBackend(name);
            Report report;
            QVERIFY(b->prepare(c, report));
            const auto [dp, dn] = compareWithReference(*b, c, pose);
            QVERIFY2(dp <= 1e-5 * c.mesh.size(), qPrintable(QString("position error %1").arg(dp)));
            QVERIFY2(dn <= 1e-5, qPrintable(QString("normal error %1").arg(dn)));
        }
    }
}

void TestCpuBackends::rigidEqualsSeedWhereOneJointRules() {
    // Arm vertices with a single non-zero weight deform identically under both methods;
    // blended vertices differ once the elbow bends.
    const Character arm = fixtures::loadArm();
    Report report;
    auto rigid = makeCpuRigidBackend();
    auto seed = makeCpuLbsSeedBackend();
    QVERIFY(rigid->prepare(arm, report) && seed->prepare(arm, report));
    Pose pose = arm.bindPose;
    pose.orientations[1] =
        glm::angleAxis(glm::radians(60.0f), glm::vec3(0, 0, 1)) * pose.orientations[1];
    const size_t n = static_cast<size_t>(arm.mesh.vertexCount());
    std::vector<glm::vec3> pr(n), ps(n);
    QVERIFY(rigid->skin(pose, pr, {}) && seed->skin(pose, ps, {}));
    int single = 0, blendedDiffer = 0;
    for (size_t v = 0; v < n; ++v) {
        int nonZero = 0;
        for (const Influence& in : arm.mesh.influences(static_cast<int>(v)))
            nonZero += in.weight > 0;
        if (nonZero == 1) {
            ++single;
            QVERIFY(glm::length(pr[v] - ps[v]) < 1e-6f);
        } else if (glm::length(pr[v] - ps[v]) > 1e-3f) {
            ++blendedDiffer;
        }
    }
    QVERIFY(single > 0);
    QVERIFY(blendedDiffer > 0);
}

void TestCpuBackends::bindPoseGivesBindShape() {
    const Character arm = fixtures::loadArm();
    Report report;
    auto b = makeCpuLbsSeedBackend();
    QVERIFY(b->prepare(arm, report));
    const size_t n = static_cast<size_t>(arm.mesh.vertexCount());
    std::vector<glm::vec3> p(n), nrm(n);
    QVERIFY(b->skin(arm.bindPose, p, nrm));
    for (size_t v = 0; v < n; ++v) {
        QVERIFY(glm::length(p[v] - arm.mesh.positions()[v]) < 1e-5f);
        QVERIFY(glm::length(nrm[v] - arm.mesh.normals()[v]) < 1e-5f);
    }
}

QTEST_APPLESS_MAIN(TestCpuBackends)
#include "tst_cpu_backends.moc"
