// Scale reaching the skinning methods (Pose::scales, skinning_math.h), checked against 4x4
// matrices multiplied here (world * inverse(bind) applied to the bind position): every
// palette and dual quaternion CPU backend deforms a vertex weighted by one joint exactly as
// that matrix does, under uniform and non-uniform scale; linear blend of two scaled joints
// is the weighted sum of the two matrices; a bind pose that carries the same scale as the
// pose (FBX armatures at x100) deforms like a rigid one on every backend, the seed formula
// included; the seed-formula methods refuse a clip that scales a joint and name it; clip
// bounds (the camera's framing) hold the scaled mesh.

#include <QtTest>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/clip_bounds.h"
#include "core/skinning/method_module.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "test_fixtures.h"

using namespace core;

namespace {

// Two joints: joint 0 at the origin, joint 1 at (1, 0, 0), bind orientations identity.
// Vertex 0 weighs joint 1 alone, vertex 1 both joints half and half, vertex 2 joint 0 alone.
const glm::vec3 kBind[3] = {{1.5f, 0.2f, 0.1f}, {1.0f, -0.1f, 0.3f}, {0.3f, 0.1f, -0.2f}};

Character twoJoints(const Pose& bind) {
    RawMesh raw;
    raw.influencesPerVertex = 2;
    const float w1[3] = {1.0f, 0.5f, 0.0f};
    for (int v = 0; v < 3; ++v) {
        const glm::vec3 x = kBind[v];
        raw.positions.push_back(x);
        raw.uvs.push_back({0, 0});
        // Local coordinates of each influence: x in the joint's bind frame, scale included
        // (conj(q) (x - p) with the bind's own scale part applied, as the importer does).
        for (int j = 0; j < 2; ++j) {
            const glm::vec3 local = glm::inverse(glm::mat3_cast(bind.orientations[size_t(j)])) *
                                    (x - bind.positions[size_t(j)]);
            raw.influences.push_back({std::uint16_t(j), j == 1 ? w1[v] : 1.0f - w1[v], local});
        }
    }
    raw.faceSizes.push_back(3);
    raw.faceIndices = {0, 1, 2};
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 2, report);
    if (!mesh) qFatal("%s", report.text().c_str());
    std::optional<Character> c =
        buildCharacter("two", fixtures::chainSkeleton(2), std::move(*mesh), bind, report);
    if (!c) qFatal("%s", report.text().c_str());
    return std::move(*c);
}

Pose rigidBind() {
    Pose bind(2);
    bind.positions[1] = {1, 0, 0};
    return bind;
}

// Joint 1 turned 30 degrees about z, moved to (1, 0.5, 0) and scaled by `scale` in its frame.
Pose scaledPose(const glm::vec3& scale) {
    Pose pose(2);
    pose.scales.assign(2, glm::mat3(1.0f));
    pose.positions[1] = {1.0f, 0.5f, 0.0f};
    pose.orientations[1] = glm::angleAxis(float(std::numbers::pi / 6), glm::vec3(0, 0, 1));
    pose.scales[1] =
        glm::mat3(glm::vec3(scale.x, 0, 0), glm::vec3(0, scale.y, 0), glm::vec3(0, 0, scale.z));
    return pose;
}

// T(p) R S of joint j, in double.
glm::dmat4 worldMatrix(const Pose& pose, int j) {
    const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(pose.positions[size_t(j)]));
    const glm::dmat4 r = glm::dmat4(glm::mat4_cast(glm::dquat(pose.orientations[size_t(j)])));
    return t * r * glm::dmat4(glm::dmat3(pose.scale(j)));
}

glm::dvec3 expectedLbs(const Pose& bind, const Pose& pose, int v) {
    const double w1[3] = {1.0, 0.5, 0.0};
    glm::dvec4 y(0.0);
    for (int j = 0; j < 2; ++j) {
        const glm::dmat4 m = worldMatrix(pose, j) * glm::inverse(worldMatrix(bind, j));
        y += (j == 1 ? w1[v] : 1.0 - w1[v]) * (m * glm::dvec4(glm::dvec3(kBind[v]), 1.0));
    }
    return glm::dvec3(y);
}

std::vector<glm::vec3> skin(const std::string& backend, const Character& c, const Pose& pose) {
    BackendRegistry registry;
    registerCpuBackends(registry);
    std::unique_ptr<SkinningBackend> b = registry.create(backend);
    Report report;
    if (!b || !b->prepare(c, report)) qFatal("%s: %s", backend.c_str(), report.text().c_str());
    std::vector<glm::vec3> positions(3), normals(3);
    if (!b->skin(pose, positions, normals)) qFatal("%s: skin failed", backend.c_str());
    return positions;
}

double distance(const glm::vec3& a, const glm::dvec3& b) {
    return glm::length(glm::dvec3(a) - b);
}

// A clip of the two joints that scales joint 1 by `s` at its single key.
Animation scalingClip(double s) {
    RawClip raw;
    raw.name = "grow";
    raw.nodes.push_back({"j0", -1, {}, {}, {}, {}});
    ClipNode j1{"j1", 0, {}, {}, {}, {}};
    j1.rest.translation = {1, 0, 0};
    j1.rest.scale = {s, s, s};
    raw.nodes.push_back(j1);
    raw.jointNodes = {0, 1};
    Report report;
    return std::move(*buildClip(std::move(raw), report));
}

}  // namespace

class TestScaledSkinning : public QObject {
    Q_OBJECT
private slots:
    void oneJointVerticesFollowTheMatrix_data();
    void oneJointVerticesFollowTheMatrix();
    void linearBlendOfScaledJoints();
    void bindScaleEqualToPoseScaleIsRigid();
    void seedFormulaRefusesScaledClips();
    void clipBoundsHoldTheScaledMesh();
};

void TestScaledSkinning::oneJointVerticesFollowTheMatrix_data() {
    QTest::addColumn<QString>("backend");
    QTest::addColumn<glm::vec3>("scale");
    for (const char* b : {"cpu-lbs-palette", "cpu-lbs-glm-scalar", "cpu-dqs"}) {
        QTest::addRow("%s uniform", b) << QString(b) << glm::vec3(2.0f);
        QTest::addRow("%s non-uniform", b) << QString(b) << glm::vec3(2.0f, 0.5f, 1.5f);
    }
}

void TestScaledSkinning::oneJointVerticesFollowTheMatrix() {
    QFETCH(QString, backend);
    QFETCH(glm::vec3, scale);
    const Character c = twoJoints(rigidBind());
    const Pose pose = scaledPose(scale);
    const std::vector<glm::vec3> y = skin(backend.toStdString(), c, pose);
    for (int v : {0, 2}) {
        const double d = distance(y[size_t(v)], expectedLbs(c.bindPose, pose, v));
        QVERIFY2(d < 1e-5, qPrintable(QStringLiteral("vertex %1: %2").arg(v).arg(d)));
    }
}

void TestScaledSkinning::linearBlendOfScaledJoints() {
    const Character c = twoJoints(rigidBind());
    const Pose pose = scaledPose({2.0f, 0.5f, 1.5f});
    for (const char* b : {"cpu-lbs-palette", "cpu-lbs-glm-scalar"}) {
        const double d = distance(skin(b, c, pose)[1], expectedLbs(c.bindPose, pose, 1));
        QVERIFY2(d < 1e-5, qPrintable(QStringLiteral("%1: %2").arg(b).arg(d)));
    }
}

void TestScaledSkinning::bindScaleEqualToPoseScaleIsRigid() {
    // Bind and pose both at x100 (the bind's scale kept in the local coordinates): every
    // backend gives what the rigid pose gives with a rigid bind.
    Pose bind = rigidBind();
    bind.scales.assign(2, glm::mat3(100.0f));
    Pose pose = scaledPose(glm::vec3(100.0f));
    pose.scales[0] = glm::mat3(100.0f);
    const Character scaled = twoJoints(bind);
    Pose rigid = pose;
    rigid.scales.clear();
    const Character plain = twoJoints(rigidBind());
    for (const char* b : {"cpu-lbs-seed", "cpu-rigid", "cpu-lbs-palette", "cpu-dqs"}) {
        const std::vector<glm::vec3> want = skin(b, plain, rigid), got = skin(b, scaled, pose);
        for (int v = 0; v < 3; ++v)
            QVERIFY2(glm::length(want[size_t(v)] - got[size_t(v)]) < 1e-5f,
                     qPrintable(QStringLiteral("%1 vertex %2").arg(b).arg(v)));
    }
}

void TestScaledSkinning::seedFormulaRefusesScaledClips() {
    const Character c = twoJoints(rigidBind());
    const Animation grows = scalingClip(1.5), same = scalingClip(1.0 + 1e-8);
    std::optional<ScaledJoint> found = findScaledJoint(c, grows);
    QVERIFY(found);
    QCOMPARE(found->joint, 1);
    QVERIFY(std::abs(found->largest - 0.5) < 1e-6);
    QVERIFY(!findScaledJoint(c, same));
    Report report;
    QVERIFY(!acceptsClip(kLbsSeedMethod, c, grows, report));
    QVERIFY2(QString::fromStdString(report.firstError()).contains("'j1'"),
             report.firstError().c_str());
    QVERIFY(acceptsClip(kLbsSeedMethod, c, same, report));
    BackendRegistry registry;
    registerCpuBackends(registry);
    QVERIFY(acceptsClip(*registry.find("cpu-lbs-palette")->module, c, grows, report));
    QVERIFY(acceptsClip(*registry.find("cpu-dqs")->module, c, grows, report));
}

// The camera frames a clip by its bounds: with joint 1 scaled by 2 about (1, 0, 0), vertex 0
// (1.5, 0.2, 0.1) goes to (2, 0.4, 0.2), which the seed formula (ignoring scale) misses.
void TestScaledSkinning::clipBoundsHoldTheScaledMesh() {
    const Character c = twoJoints(rigidBind());
    const Bounds b = clipBounds(c, scalingClip(2.0));
    QVERIFY2(std::abs(b.max.x - 2.0f) < 1e-5f && std::abs(b.max.y - 0.4f) < 1e-5f,
             qPrintable(QStringLiteral("max %1 %2").arg(b.max.x).arg(b.max.y)));
}

QTEST_APPLESS_MAIN(TestScaledSkinning)
#include "tst_scaled_skinning.moc"
