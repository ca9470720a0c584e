// buildMesh: validity rules (errors and the two fixing warnings), then the derived data
// (fan triangulation, area-weighted normals, bounds, dominant slot), then edge cases.

#include <QtTest>

#include <glm/geometric.hpp>
#include <limits>

#include "core/skeleton.h"
#include "core/skinned_mesh.h"

using namespace core;

namespace {

// A unit quad (0..3) plus a triangle (1, 4, 2); 2 influences per vertex, joints 0 and 1.
RawMesh quad() {
    RawMesh raw;
    raw.influencesPerVertex = 2;
    raw.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    raw.uvs.assign(5, glm::vec2(0.5f));
    for (int v = 0; v < 5; ++v) {
        raw.influences.push_back({0, 0.75f, {0, 0, 0}});
        raw.influences.push_back({1, 0.25f, {1, 0, 0}});
    }
    raw.faceSizes = {4, 3};
    raw.faceIndices = {0, 1, 2, 3, 1, 4, 2};
    return raw;
}

}  // namespace

class TestSkinnedMesh : public QObject {
    Q_OBJECT
private slots:
    void rejectsInvalid_data();
    void rejectsInvalid();
    void warnsAndFixes_data();
    void warnsAndFixes();
    void fanTriangulation();
    void areaWeightedNormals();
    void boundsAndDominantSlot();
    void toRawRoundTrips();
    void unknownJointCountAllowsUpToMaxJoints();
};

void TestSkinnedMesh::rejectsInvalid_data() {
    QTest::addColumn<int>("mutation");
    QTest::addColumn<int>("jointCount");
    QTest::addColumn<QString>("expected");
    QTest::newRow("influences-0") << 0 << 2 << "m: influences per vertex 0 outside 1..16";
    QTest::newRow("influences-17") << 1 << 2 << "influences per vertex 17 outside 1..16";
    QTest::newRow("uv-count") << 2 << 2 << "5 positions, 4 uvs and 10 influences do not match";
    QTest::newRow("influence-count") << 3 << 2 << "5 positions, 5 uvs and 9 influences";
    QTest::newRow("face-sizes-vs-indices")
        << 4 << 2 << "face sizes add up to 7 but there are 6 face indices";
    QTest::newRow("position-nan") << 5 << 2 << "vertex 3: a number is not finite";
    QTest::newRow("uv-inf") << 6 << 2 << "vertex 1: a number is not finite";
    QTest::newRow("weight-nan") << 7 << 2 << "vertex 2: a number is not finite";
    QTest::newRow("local-inf") << 8 << 2 << "vertex 4: a number is not finite";
    QTest::newRow("negative-weight") << 9 << 2 << "vertex 1, influence 1: negative weight";
    QTest::newRow("all-zero-weights") << 10 << 2 << "vertex 2: all weights are zero";
    QTest::newRow("joint-out-of-range")
        << 11 << 2 << "vertex 3, influence 1: joint index 2 outside 0..1";
    QTest::newRow("same-joint-twice")
        << 12 << 2 << "vertex 0, influence 1: joint 0 is already used by influence 0";
    QTest::newRow("face-2-vertices") << 13 << 2 << "face 1: 2 vertices, a face needs at least 3";
    QTest::newRow("face-index-out-of-range") << 14 << 2 << "face 1: vertex index 5 outside 0..4";
}

void TestSkinnedMesh::rejectsInvalid() {
    QFETCH(int, mutation);
    QFETCH(int, jointCount);
    QFETCH(QString, expected);
    RawMesh raw = quad();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    switch (mutation) {
        case 0:
            raw.influencesPerVertex = 0;
            break;
        case 1:
            raw.influencesPerVertex = 17;
            break;
        case 2:
            raw.uvs.pop_back();
            break;
        case 3:
            raw.influences.pop_back();
            break;
        case 4:
            raw.faceIndices.pop_back();
            break;
        case 5:
            raw.positions[3].x = nan;
            break;
        case 6:
            raw.uvs[1].y = inf;
            break;
        case 7:
            raw.influences[4].weight = nan;
            break;
        case 8:
            raw.influences[9].local.z = -inf;
            break;
        case 9:
            raw.influences[3].weight = -0.25f;
            break;
        case 10:
            raw.influences[4].weight = raw.influences[5].weight = 0.0f;
            break;
        case 11:
            raw.influences[7].joint = 2;
            break;
        case 12:
            raw.influences[1].joint = 0;
            break;
        case 13:
            raw.faceSizes = {4, 2, 1};
            break;
        case 14:
            raw.faceIndices[5] = 5;
            break;
    }
    Report report;
    QVERIFY(!buildMesh(raw, jointCount, report, "m"));
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

void TestSkinnedMesh::warnsAndFixes_data() {
    QTest::addColumn<int>("mutation");
    QTest::addColumn<QString>("expected");
    QTest::newRow("weights-sum-0.5")
        << 0 << "weights of 2 vertices did not sum to 1 and were renormalised";
    QTest::newRow("padding-out-of-range")
        << 1
        << "1 vertices have zero-weight influences with a joint outside 0..1, reset to joint 0";
    QTest::newRow("sum-within-tolerance") << 2 << "";
}

void TestSkinnedMesh::warnsAndFixes() {
    QFETCH(int, mutation);
    QFETCH(QString, expected);
    RawMesh raw = quad();
    if (mutation == 0) {
        raw.influences[0].weight = raw.influences[1].weight = 0.25f;  // vertex 0: 0.5
        raw.influences[8].weight = 0.125f;                            // vertex 4: 0.375
    } else if (mutation == 1) {
        raw.influences[5] = {7, 0.0f, {1, 2, 3}};
        raw.influences[4].weight = 1.0f;
    } else {
        raw.influences[0].weight = 0.75005f;  // sum 1.00005: inside 1e-4, left as is
    }
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 2, report);
    QVERIFY2(mesh, report.text().c_str());
    if (expected.isEmpty()) {
        QVERIFY(report.items().empty());
        QCOMPARE(mesh->influences(0)[0].weight, 0.75005f);
        return;
    }
    QCOMPARE(report.items().size(), size_t(1));
    QVERIFY2(QString::fromStdString(report.text()).contains(expected), report.text().c_str());
    if (mutation == 0) {
        QCOMPARE(mesh->influences(0)[0].weight, 0.5f);
        QCOMPARE(mesh->influences(4)[0].weight, 1.0f / 3.0f);
    } else {
        QCOMPARE(mesh->influences(2)[1].joint, 0u);
        QCOMPARE(mesh->jointCountUsed(), 1 + 1);  // joint 1 still used by other vertices
    }
}

void TestSkinnedMesh::fanTriangulation() {
    RawMesh raw = quad();
    raw.positions.push_back({3, 0, 0});
    raw.uvs.push_back({0, 0});
    raw.influences.insert(raw.influences.end(), {{0, 1, {}}, {1, 0, {}}});
    raw.faceSizes.push_back(5);
    raw.faceIndices.insert(raw.faceIndices.end(), {5, 4, 2, 3, 0});
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 2, report);
    QVERIFY(mesh);
    QCOMPARE(mesh->faceCount(), 3);
    QCOMPARE(mesh->triangleCount(), 2 + 1 + 3);
    const std::vector<std::uint32_t> expected{0, 1, 2, 0, 2, 3, 1, 4, 2, 5, 4, 2, 5, 2, 3, 5, 3, 0};
    QVERIFY(std::equal(expected.begin(), expected.end(), mesh->triangles().begin(),
                       mesh->triangles().end()));
    const std::vector<std::uint32_t> offsets{0, 4, 7, 12};
    QVERIFY(std::equal(offsets.begin(), offsets.end(), mesh->faceOffsets().begin(),
                       mesh->faceOffsets().end()));
}

void TestSkinnedMesh::areaWeightedNormals() {
    // Vertex 0 is shared by a big triangle in the XY plane (area 8, normal +Z) and a small
    // one in the XZ plane (area 0.5, normal +Y): its normal is (0, 0.5, 8) normalised, the
    // faces weighted by area. Vertex 5 is in no face: +Y.
    RawMesh raw;
    raw.influencesPerVertex = 1;
    raw.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 1}, {1, 0, 0}, {9, 9, 9}};
    raw.uvs.assign(6, glm::vec2(0));
    raw.influences.assign(6, Influence{0, 1.0f, {}});
    raw.faceSizes = {3, 3};
    raw.faceIndices = {0, 1, 2, 0, 3, 4};
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 1, report);
    QVERIFY(mesh);
    const glm::vec3 n0 = mesh->normals()[0];
    const glm::vec3 expected = glm::normalize(glm::vec3(0, 1, 16));
    QVERIFY(glm::length(n0 - expected) < 1e-6f);
    QVERIFY(glm::length(mesh->normals()[1] - glm::vec3(0, 0, 1)) < 1e-6f);
    QCOMPARE(mesh->normals()[5], glm::vec3(0, 1, 0));
    for (const glm::vec3& n : mesh->normals()) QVERIFY(std::abs(glm::length(n) - 1.0f) < 1e-6f);
}

void TestSkinnedMesh::boundsAndDominantSlot() {
    RawMesh raw = quad();
    raw.influences[2].weight = raw.influences[3].weight = 0.5f;  // vertex 1: a tie
    raw.influences[4].weight = 0.1f;
    raw.influences[5].weight = 0.9f;
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 2, report);
    QVERIFY(mesh);
    QCOMPARE(mesh->boundsMin(), glm::vec3(0, 0, 0));
    QCOMPARE(mesh->boundsMax(), glm::vec3(2, 1, 0));
    QCOMPARE(mesh->size(), std::sqrt(5.0f));
    QCOMPARE(mesh->dominantSlot(0), 0);
    QCOMPARE(mesh->dominantSlot(1), 0);  // first on ties
    QCOMPARE(mesh->dominantSlot(2), 1);
    QCOMPARE(mesh->influences(2).size(), size_t(2));
    QCOMPARE(mesh->jointCountUsed(), 2);
    QCOMPARE(mesh->vertexCount(), 5);
}

void TestSkinnedMesh::toRawRoundTrips() {
    const RawMesh raw = quad();
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 2, report);
    QVERIFY(mesh && report.items().empty());
    const RawMesh back = mesh->toRaw();
    QVERIFY(back.positions == raw.positions && back.uvs == raw.uvs);
    QVERIFY(back.influences == raw.influences);
    QVERIFY(back.faceSizes == raw.faceSizes && back.faceIndices == raw.faceIndices);
    QCOMPARE(back.influencesPerVertex, 2);
}

void TestSkinnedMesh::unknownJointCountAllowsUpToMaxJoints() {
    RawMesh raw = quad();
    raw.influences[1].joint = kMaxJoints - 1;
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(raw, 0, report);
    QVERIFY2(mesh, report.text().c_str());
    QCOMPARE(mesh->jointCountUsed(), kMaxJoints);
    raw.influences[1].joint = kMaxJoints;
    QVERIFY(!buildMesh(raw, 0, report));
    QVERIFY(QString::fromStdString(report.text()).contains("joint index 65535 outside 0..65534"));
}

QTEST_APPLESS_MAIN(TestSkinnedMesh)
#include "tst_skinned_mesh.moc"
