// Vertex derivations (core/analysis/vertex_derivation.h), checked against sums computed by
// hand on a 2-joint character (j0 at the origin, j1 bound at (1, 0, 0), bind orientations
// identity; the vertex at (1.5, 0, 0) with weights 1/4 on j0 and 3/4 on j1) posed with j1
// turned 90 degrees about +z in place; against every method module's reference() on the
// shipped character at a walk key and between keys (vertices with 1 to 4 influences); and
// a dual quaternion case where the pose stores j1's rotation as a quaternion of negative
// dot with j0's (a 270 degree turn, the same rotation as -90): the j0 term is flipped and
// the position equals the -90 degree pose's.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "core/analysis/vertex_derivation.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/dqs.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

const double kH = std::sqrt(0.5);  // cos 45 = sin 45

Character twoJoints() {
    RawMesh raw;
    raw.influencesPerVertex = 2;
    const glm::vec3 joint1(1, 0, 0);
    for (const glm::vec3 p : {glm::vec3(1.5f, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
        raw.positions.push_back(p);
        raw.uvs.push_back({0, 0});
        raw.influences.push_back({0, 0.25f, p});
        raw.influences.push_back({1, 0.75f, p - joint1});
    }
    raw.faceSizes = {3};
    raw.faceIndices = {0, 1, 2};
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 2, report);
    Pose bind(2);
    bind.positions[1] = joint1;
    std::optional<Character> c =
        buildCharacter("two", fixtures::chainSkeleton(2), std::move(*mesh), bind, report);
    if (!c) qFatal("character: %s", report.text().c_str());
    return std::move(*c);
}

// j1 at its bind position turned `degrees` about +z.
Pose turned(float degrees) {
    Pose pose(2);
    pose.positions[1] = {1, 0, 0};
    pose.orientations[1] = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
    return pose;
}

const MethodModule* const kModules[] = {&kRigidMethod, &kLbsSeedMethod, &kLbsPaletteMethod,
                                        &kDqsMethod};

}  // namespace

class TestVertexDerivation : public QObject {
    Q_OBJECT
private slots:
    void termsFollowTheMesh();
    void linearBlendSumsByHand();
    void rigidTakesTheDominantJoint();
    void dualQuaternionByHand();
    void dualQuaternionFlipsAnAntipodalInfluence();
    void matchesEveryReferenceOnShippedCharacter();
};

void TestVertexDerivation::termsFollowTheMesh() {
    const Character c = twoJoints();
    const VertexDerivation d = deriveVertex(c, turned(90), kLbsSeedMethod, 0);
    QCOMPARE(d.vertex, 0);
    QCOMPARE(std::string(d.methodId), std::string("lbs-seed"));
    QCOMPARE(d.family, SkinningMethod::LinearBlend);
    QCOMPARE(d.bindPosition, glm::dvec3(1.5, 0, 0));
    QCOMPARE(d.terms.size(), size_t(2));
    QCOMPARE(d.terms[0].slot, 0);
    QCOMPARE(d.terms[1].joint, 1);
    QCOMPARE(d.terms[1].weight, 0.75);
    QCOMPARE(d.terms[1].local, glm::dvec3(0.5, 0, 0));
}

void TestVertexDerivation::linearBlendSumsByHand() {
    const Character c = twoJoints();
    // 1/4 (0 + (1.5, 0, 0)) + 3/4 ((1, 0, 0) + Rz90 (0.5, 0, 0)) = (0.375, 0, 0) + (0.75, 0.375,
    // 0).
    for (const MethodModule* m : {&kLbsSeedMethod, &kLbsPaletteMethod}) {
        const VertexDerivation d = deriveVertex(c, turned(90), *m, 0);
        QVERIFY(glm::length(d.terms[0].contribution - glm::dvec3(0.375, 0, 0)) < 1e-7);
        QVERIFY(glm::length(d.terms[1].contribution - glm::dvec3(0.75, 0.375, 0)) < 1e-7);
        QVERIFY2(glm::length(d.position - glm::dvec3(1.125, 0.375, 0)) < 1e-7, m->id);
    }
}

void TestVertexDerivation::rigidTakesTheDominantJoint() {
    const Character c = twoJoints();
    const VertexDerivation d = deriveVertex(c, turned(90), kRigidMethod, 0);
    QCOMPARE(d.terms.size(), size_t(1));
    QCOMPARE(d.terms[0].joint, 1);                                    // weight 3/4
    QVERIFY(glm::length(d.position - glm::dvec3(1, 0.5, 0)) < 1e-7);  // (1,0,0) + Rz90 (0.5,0,0)
    QCOMPARE(d.terms[0].contribution, d.position);
}

void TestVertexDerivation::dualQuaternionByHand() {
    const Character c = twoJoints();
    const VertexDerivation d = deriveVertex(c, turned(90), kDqsMethod, 0);
    QCOMPARE(d.terms.size(), size_t(2));
    // j0: identity. j1: r = (cos45, 0, 0, sin45), t = (1, 0, 0) - Rz90 (1, 0, 0) = (1, -1, 0),
    // dual 1/2 (0, t) r = 1/2 (0, c t + t x (0, 0, s)) = (0, 0, -sqrt(1/2), 0) (w x y z).
    QVERIFY(glm::length(d.terms[0].dualReal - glm::dquat(1, 0, 0, 0)) < 1e-7);
    QVERIFY(glm::length(d.terms[1].dualReal - glm::dquat(kH, 0, 0, kH)) < 1e-7);
    QVERIFY(glm::length(d.terms[1].dualDual - glm::dquat(0, 0, -kH, 0)) < 1e-7);
    QVERIFY(!d.terms[0].flipped && !d.terms[1].flipped);
    // Blend: real (1/4 + 3/4 c, 0, 0, 3/4 s), dual (0, 0, -3/4 s, 0); |real|^2 = 5/8 + 3/8 cos45.
    const glm::dquat real(0.25 + 0.75 * kH, 0, 0, 0.75 * kH), dual(0, 0, -0.75 * kH, 0);
    QVERIFY(glm::length(d.blendReal - real) < 1e-7);
    QVERIFY(glm::length(d.blendDual - dual) < 1e-7);
    const double n = std::sqrt(0.625 + 0.375 * kH);
    QVERIFY(glm::length(d.normalizedReal - real / n) < 1e-7);
    // Position: the normalised blend (r, d) = (real, dual) / n turns the bind position by
    // 2 atan2(r_z, r_w) about z, then translates by t = 2 (r_w d_v - d_w r_v + r_v x d_v)
    // (d_w = 0 here).
    const double rw = real.w / n, rz = real.z / n, dy = dual.y / n;
    const glm::dvec3 t =
        2.0 * (rw * glm::dvec3(0, dy, 0) + glm::cross(glm::dvec3(0, 0, rz), glm::dvec3(0, dy, 0)));
    const double a = 2.0 * std::atan2(rz, rw);
    const glm::dvec3 want = glm::dvec3(1.5 * std::cos(a), 1.5 * std::sin(a), 0) + t;
    QVERIFY2(glm::length(d.position - want) < 1e-7, qPrintable(QString::number(a)));
    QVERIFY(!d.fallback);
}

void TestVertexDerivation::dualQuaternionFlipsAnAntipodalInfluence() {
    const Character c = twoJoints();
    // 270 degrees about z: w = cos 135 < 0, so r_j1 . r_j0 < 0 against the identity.
    const Pose flippedPose = turned(270);
    const VertexDerivation d = deriveVertex(c, flippedPose, kDqsMethod, 0);
    QVERIFY(glm::dot(d.terms[0].dualReal, d.terms[1].dualReal) < 0.0);
    QVERIFY(d.terms[0].flipped);  // j0 against the pivot j1 (the larger weight)
    QVERIFY(!d.terms[1].flipped);
    // The same rotation as -90 degrees, whose quaternion is not antipodal: same position.
    const VertexDerivation plain = deriveVertex(c, turned(-90), kDqsMethod, 0);
    QVERIFY(!plain.terms[0].flipped && !plain.terms[1].flipped);
    QVERIFY(glm::length(d.position - plain.position) < 1e-6);
    std::vector<glm::dvec3> ref;
    kDqsMethod.reference(c, flippedPose, ref, nullptr);
    QVERIFY(glm::length(d.position - ref[0]) < 1e-12);
    // Negating a joint's stored quaternion changes nothing either.
    Pose negated = turned(-90);
    negated.orientations[0] = -negated.orientations[0];
    const VertexDerivation n = deriveVertex(c, negated, kDqsMethod, 0);
    QVERIFY(n.terms[0].flipped);
    QVERIFY(glm::length(n.position - plain.position) < 1e-6);
}

void TestVertexDerivation::matchesEveryReferenceOnShippedCharacter() {
    Report report;
    std::optional<Character> body =
        loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(body, report.text().c_str());
    std::optional<Animation> clip =
        io::readAnimationFile(SKIN_SHIPPED_DATA_DIR "/anim/walk.animation",
                              body->skeleton.jointCount(), report, body->skeleton.parents());
    QVERIFY2(clip, report.text().c_str());
    // Vertices: the first ones with 1, 2, 3 and 4 non-zero influences, and a few spread out.
    std::vector<int> vertices;
    for (int want = 1; want <= 4; ++want)
        for (int v = 0, found = 0; v < body->mesh.vertexCount() && found < 3; ++v) {
            int n = 0;
            for (const Influence& in : body->mesh.influences(v)) n += in.weight != 0.0f;
            if (n == want) {
                vertices.push_back(v);
                ++found;
            }
        }
    for (int v = 0; v < body->mesh.vertexCount(); v += body->mesh.vertexCount() / 7)
        vertices.push_back(v);
    int fourInfluences = 0;
    for (int v : vertices)
        fourInfluences += deriveVertex(*body, body->bindPose, kLbsSeedMethod, v).terms.size() == 4;
    QVERIFY(fourInfluences >= 3);
    for (double t : {clip->keyTime(12), 0.5 * (clip->keyTime(12) + clip->keyTime(13))}) {
        Pose pose;
        sample(*clip, t, {}, pose);
        for (const MethodModule* m : kModules) {
            QVERIFY2(m->accepts(*body, report), m->id);
            std::vector<glm::dvec3> ref;
            m->reference(*body, pose, ref, nullptr);
            for (int v : vertices) {
                const VertexDerivation d = deriveVertex(*body, pose, *m, v);
                const QString where = QString("%1 vertex %2 t %3").arg(m->id).arg(v).arg(t);
                QVERIFY2(glm::length(d.position - ref[size_t(v)]) < 1e-12, qPrintable(where));
                if (m->family == SkinningMethod::DualQuaternion) continue;
                glm::dvec3 sum(0.0);
                for (const InfluenceTerm& term : d.terms) sum += term.contribution;
                QVERIFY2(glm::length(sum - d.position) < 1e-12, qPrintable(where));
            }
        }
    }
}

QTEST_APPLESS_MAIN(TestVertexDerivation)
#include "tst_vertex_derivation.moc"
