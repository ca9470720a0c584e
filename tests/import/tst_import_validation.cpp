// What glTF-Validator flags in skins and animations, on hand-made glTF 2.0 files: each
// import warning (or error) names the mesh, joint and vertex, or the clip, node and key,
// and the import gives what the warning says it substitutes. The expectations are worked
// out by hand in the comments.
//
// The rig: node 0 "body" shows mesh "tri" with skin 0; node 1 "root" at the origin has
// child node 2 "tip" at (1, 0, 0). Vertex 0 (0, 0, 0) is on root, vertex 1 (1, 0, 0) half
// on each, vertex 2 (0, 1, 0) on tip. Inverse bind matrices: identity, translate(-1, 0, 0).
#include <QtTest>

#include <cmath>

#include "core/sampling.h"
#include "gltf_buffer.h"
#include "import/import_scene.h"

namespace {

using gltf_test::Buffer;

// What one file breaks.
struct Rig {
    std::vector<quint8> joints = {0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
    std::vector<float> weights = {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0, 1, 0, 0};
    std::vector<float> tipInverseBind = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1};
    QString skinJoints = "[1, 2]";
    QString extraNodes;    // appended to "nodes" (index 3 on)
    QStringList samplers;  // of the one animation "wave" (none: no animation)
    QStringList channels;
    std::function<void(Buffer&, Rig&)> animate;  // adds samplers and channels
};

QByteArray rigGltf(Rig rig) {
    Buffer b;
    const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
    const int joints = b.bytes(rig.joints, "VEC4", 3);
    const int weights = b.floats(rig.weights, "VEC4", 3);
    std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    ibm.insert(ibm.end(), rig.tipInverseBind.begin(), rig.tipInverseBind.end());
    const int inverseBinds = b.floats(ibm, "MAT4", 2);
    if (rig.animate) rig.animate(b, rig);
    const QString animations =
        rig.channels.isEmpty()
            ? QString()
            : QString(R"("animations": [{"name": "wave", "samplers": [%1], "channels": [%2]}],)")
                  .arg(rig.samplers.join(", "), rig.channels.join(", "));
    const QString uri =
        "data:application/octet-stream;base64," + QString::fromLatin1(b.bin.toBase64());
    return QString(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
 "nodes": [{"name": "body", "mesh": 0, "skin": 0}, {"name": "root", "children": [2]},
           {"name": "tip", "translation": [1, 0, 0]}%1],
 "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": %2, "JOINTS_0": %3, "WEIGHTS_0": %4}}]}],
 "skins": [{"joints": %5, "inverseBindMatrices": %6}], %7
 "buffers": [{"byteLength": %8, "uri": "%9"}],)")
               .arg(rig.extraNodes)
               .arg(pos)
               .arg(joints)
               .arg(weights)
               .arg(rig.skinJoints)
               .arg(inverseBinds)
               .arg(animations)
               .arg(b.bin.size())
               .arg(uri)
               .toUtf8() +
           QString(R"( "bufferViews": [%1], "accessors": [%2]})")
               .arg(b.views(), b.accessors())
               .toUtf8();
}

// A sampler over key times 0 and 1 s; returns its index.
int sampler(Buffer& b, Rig& rig, int output, const char* interpolation) {
    const int times = b.floats({0, 1}, "SCALAR", 2);
    rig.samplers << QString(R"({"input": %1, "output": %2, "interpolation": "%3"})")
                        .arg(times)
                        .arg(output)
                        .arg(interpolation);
    return int(rig.samplers.size()) - 1;
}

void channel(Rig& rig, int samplerIndex, int node, const char* path) {
    rig.channels << QString(R"({"sampler": %1, "target": {"node": %2, "path": "%3"}})")
                        .arg(samplerIndex)
                        .arg(node)
                        .arg(path);
}

struct Loaded {
    std::optional<import::ImportedScene> scene;
    core::Report report;
    QString text;  // every diagnostic, one per line
};

Loaded load(const Rig& rig) {
    QTemporaryDir dir;
    const QString path = dir.filePath("rig.gltf");
    QFile f(path);
    Loaded l;
    if (!f.open(QIODevice::WriteOnly) || f.write(rigGltf(rig)) < 0) return l;
    f.close();
    l.scene = import::importScene(path.toStdString(), {}, l.report);
    l.text = QString::fromStdString(l.report.text());
    return l;
}

int jointNamed(const core::Character& c, const char* name) {
    for (int j = 0; j < c.skeleton.jointCount(); ++j)
        if (c.skeleton.name(j) == name) return j;
    return -1;
}

// The influences of vertex `v` as (joint, weight) pairs, zero weights left out.
std::vector<std::pair<int, float>> influencesOf(const core::Character& c, int v) {
    std::vector<std::pair<int, float>> out;
    const int k = c.mesh.influencesPerVertex();
    for (int s = 0; s < k; ++s) {
        const core::Influence& in = c.mesh.influences()[size_t(v * k + s)];
        if (in.weight > 0.0f) out.emplace_back(int(in.joint), in.weight);
    }
    return out;
}

core::Pose poseAt(const core::Animation& clip, double t) {
    core::Pose p;
    core::sample(clip, t, {false}, p);
    return p;
}

}  // namespace

class TestImportValidation : public QObject {
    Q_OBJECT
private slots:
    void wellFormedRigHasNoWarning();
    void singularInverseBindIsNamed();
    void invalidWeightsAreNamed_data();
    void invalidWeightsAreNamed();
    void jointOutsideTheSceneIsNamed();
    void jointIndexPastTheNodesIsRefused();
    void nonUnitRotationKeysAreNamed();
    void nonUnitRotationsReadFromTheFileAreNamed();
    void nonFiniteRotationsReadFromTheFileAreDropped();
    void cubicSplineWithoutTangentsIsReadAsLinear();
};

void TestImportValidation::wellFormedRigHasNoWarning() {
    const Loaded l = load({});
    QVERIFY2(l.scene && l.scene->character, qPrintable(l.text));
    QVERIFY2(!l.report.hasWarnings() && !l.report.hasErrors(), qPrintable(l.text));
}

// Tip's inverse bind matrix is all zeros: its bind is its node's rest transform, the world
// translation (1, 0, 0).
void TestImportValidation::singularInverseBindIsNamed() {
    Rig rig;
    rig.tipInverseBind.assign(16, 0.0f);
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->character, qPrintable(l.text));
    QVERIFY2(l.text.contains(
                 "rig.gltf: warning: 1 bones had a singular or non-finite offset (inverse bind) "
                 "matrix; first: joint 'tip' of mesh 'tri' (determinant 0): its "
                 "node's rest transform is the bind pose"),
             qPrintable(l.text));
    QCOMPARE(l.scene->report.firstSingularOffset,
             std::string("joint 'tip' of mesh 'tri' (determinant 0)"));
    const core::Character& c = *l.scene->character;
    const int tip = jointNamed(c, "tip");
    QVERIFY(tip >= 0);
    QCOMPARE(c.bindPose.positions[size_t(tip)], glm::vec3(1, 0, 0));
}

// Weights glTF-Validator rejects. Assimp 5.2.5 drops each of them without a word; the import
// names the first and renormalises the rest of the vertex.
void TestImportValidation::invalidWeightsAreNamed_data() {
    QTest::addColumn<int>("slot");  // index into Rig::joints / Rig::weights
    QTest::addColumn<int>("joint");
    QTest::addColumn<float>("weight");
    QTest::addColumn<QString>("message");
    QTest::addColumn<int>("vertex");
    QTest::addColumn<QString>("keeps");  // the one joint the vertex keeps, weight 1
    // Vertex 1, slot 1: joint index 5 of a skin with 2 joints; vertex 1 keeps root (0.5 -> 1).
    QTest::newRow("joint-index-out-of-range")
        << 5 << 5 << 0.5f
        << "1 invalid weights and 0 faces with out-of-range indices skipped; first: mesh 'tri', "
           "primitive 0, vertex 1, JOINTS_0 slot 1: joint 5 is not one of the skin's 2 joints "
           "(weight 0.5)"
        << 1 << "root";
    // Vertex 2, slot 0 (joint root): weight -0.25; vertex 2 keeps tip (1 -> 1).
    QTest::newRow("negative-weight")
        << 8 << 0 << -0.25f
        << "first: mesh 'tri', primitive 0, vertex 2, WEIGHTS_0 slot 0 (joint 0): weight -0.25 "
           "is negative"
        << 2 << "tip";
    // Vertex 1, slot 0 (joint root): NaN; vertex 1 keeps tip (0.5 -> 1).
    QTest::newRow("nan-weight") << 4 << 0 << std::nanf("")
                                << "first: mesh 'tri', primitive 0, vertex 1, WEIGHTS_0 slot 0 "
                                   "(joint 0): weight nan is not finite"
                                << 1 << "tip";
}

void TestImportValidation::invalidWeightsAreNamed() {
    QFETCH(int, slot);
    QFETCH(int, joint);
    QFETCH(float, weight);
    QFETCH(QString, message);
    QFETCH(int, vertex);
    QFETCH(QString, keeps);
    Rig rig;
    rig.joints[size_t(slot)] = quint8(joint);
    rig.weights[size_t(slot)] = weight;
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->character, qPrintable(l.text));
    QVERIFY2(l.text.contains("rig.gltf: warning: ") && l.text.contains(message),
             qPrintable(l.text));
    QCOMPARE(l.scene->report.weights.invalidWeightsSkipped, 1);
    const core::Character& c = *l.scene->character;
    const auto in = influencesOf(c, vertex);
    QCOMPARE(in.size(), size_t(1));
    QCOMPARE(in[0].first, jointNamed(c, qPrintable(keeps)));
    QCOMPARE(in[0].second, 1.0f);
}

// The skin's second joint is node 3 "loose", which no scene holds: Assimp keeps a bone of
// that name that names no node of its hierarchy; it becomes a root at its bind transform
// (inverse of translate(-1, 0, 0): at (1, 0, 0)).
void TestImportValidation::jointOutsideTheSceneIsNamed() {
    Rig rig;
    rig.skinJoints = "[1, 3]";
    rig.extraNodes = R"(, {"name": "loose"})";
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->character, qPrintable(l.text));
    QVERIFY2(
        l.text.contains("rig.gltf: warning: 1 bones name no node; first: joint 'loose' of mesh "
                        "'tri': kept as roots that stay in the bind pose"),
        qPrintable(l.text));
    QCOMPARE(l.scene->report.firstBoneWithoutNode, std::string("joint 'loose' of mesh 'tri'"));
    const core::Character& c = *l.scene->character;
    const int loose = jointNamed(c, "loose");
    QVERIFY(loose >= 0);
    QCOMPARE(c.skeleton.parent(loose), -1);
    QCOMPARE(c.bindPose.positions[size_t(loose)], glm::vec3(1, 0, 0));
}

// A skin joint that indexes no node (7 of 3): refused, the error names the index.
void TestImportValidation::jointIndexPastTheNodesIsRefused() {
    Rig rig;
    rig.skinJoints = "[1, 7]";
    const Loaded l = load(rig);
    QVERIFY(!l.scene);
    const QString error = QString::fromStdString(l.report.firstError());
    QVERIFY2(error.startsWith("rig.gltf: ") &&
                 error.contains("skin 0, joint 1: node 7 does not exist (the file has 3 nodes)"),
             qPrintable(error));
}

// A LINEAR float rotation of tip from the identity to (0, 0, 0, 0.5) (x, y, z, w): length
// 0.5, normalised to the identity; Assimp's keys are used. Plus a normalised SHORT rotation
// of root (Assimp reads it wrong, the file's sampler replaces it): not warned about.
void TestImportValidation::nonUnitRotationKeysAreNamed() {
    Rig rig;
    rig.animate = [](Buffer& b, Rig& r) {
        const int tipRotation = b.floats({0, 0, 0, 1, 0, 0, 0, 0.5f}, "VEC4", 2);
        channel(r, sampler(b, r, tipRotation, "LINEAR"), 2, "rotation");
        const int rootRotation = b.shorts({0, 0, 0, 32767, 0, 0, 23170, 23170}, "VEC4", 2);
        channel(r, sampler(b, r, rootRotation, "LINEAR"), 1, "rotation");
    };
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->clips.size() == 1, qPrintable(l.text));
    QVERIFY2(l.text.contains(
                 "rig.gltf: warning: clip 'wave': 1 rotation keys are not unit (length 0.5); "
                 "normalised; first: node 'tip', rotation key 1"),
             qPrintable(l.text));
    QVERIFY2(!l.text.contains("keys dropped"), qPrintable(l.text));
    QCOMPARE(l.scene->report.clips[0].nonUnitRotationKeys, 1);
    const core::Character& c = *l.scene->character;
    const core::Pose end = poseAt(l.scene->clips[0], 1.0);
    // root turned 90 degrees about z; tip keeps its parent's orientation (identity local).
    const glm::quat root = end.orientations[size_t(jointNamed(c, "root"))];
    const glm::quat tip = end.orientations[size_t(jointNamed(c, "tip"))];
    QVERIFY(std::abs(glm::angle(root) - float(M_PI / 2)) < 1e-4f);
    QVERIFY(std::abs(glm::dot(root, tip)) > 1.0f - 1e-5f);
}

// A STEP float rotation (the importer reads it from the file): key 1 is (0, 0, 0, 2).
void TestImportValidation::nonUnitRotationsReadFromTheFileAreNamed() {
    Rig rig;
    rig.animate = [](Buffer& b, Rig& r) {
        const int tipRotation = b.floats({0, 0, 0, 1, 0, 0, 0, 2}, "VEC4", 2);
        channel(r, sampler(b, r, tipRotation, "STEP"), 2, "rotation");
    };
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->clips.size() == 1, qPrintable(l.text));
    QCOMPARE(l.scene->report.clips[0].channelsReadFromFile, 1);
    QVERIFY2(
        l.text.contains("rig.gltf: warning: clip 'wave': 1 rotation keys are not unit (length 2); "
                        "normalised; first: node 'tip', rotation key 1"),
        qPrintable(l.text));
    QVERIFY2(!l.text.contains("non-unit rotation keys were normalised"), qPrintable(l.text));
}

// A STEP rotation whose key 1 is NaN, read from the file: key 1 is dropped (named), the
// channel keeps key 0 (the identity) and its STEP interpolation.
void TestImportValidation::nonFiniteRotationsReadFromTheFileAreDropped() {
    Rig rig;
    rig.animate = [](Buffer& b, Rig& r) {
        const float nan = std::nanf("");
        const int tipRotation = b.floats({0, 0, 0, 1, nan, 0, 0, 1}, "VEC4", 2);
        channel(r, sampler(b, r, tipRotation, "STEP"), 2, "rotation");
    };
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->clips.size() == 1, qPrintable(l.text));
    QVERIFY2(
        l.text.contains("rig.gltf: warning: clip 'wave': 1 keys dropped (not finite); first: node "
                        "'tip', rotation key 1 (value)"),
        qPrintable(l.text));
    QVERIFY2(!l.text.contains("cannot be read from the file"), qPrintable(l.text));
    QCOMPARE(l.scene->report.clips[0].channelsReadFromFile, 1);
    QCOMPARE(l.scene->report.clips[0].keysDropped, 1);
}

// A CUBICSPLINE translation of root with 2 values for 2 keys (6 needed): no tangents.
// Assimp 5.2.5 reads values 1 and 4 (past the end); the importer reads the two values as
// LINEAR keys instead, (2, 0, 0) at 0 s and (0, 0, 0) at 1 s: x = 1 at 0.5 s.
void TestImportValidation::cubicSplineWithoutTangentsIsReadAsLinear() {
    Rig rig;
    rig.animate = [](Buffer& b, Rig& r) {
        const int rootTranslation = b.floats({2, 0, 0, 0, 0, 0}, "VEC3", 2);
        channel(r, sampler(b, r, rootTranslation, "CUBICSPLINE"), 1, "translation");
    };
    const Loaded l = load(rig);
    QVERIFY2(l.scene && l.scene->clips.size() == 1, qPrintable(l.text));
    QVERIFY2(l.text.contains("rig.gltf: warning: animation 0 'wave', channel 0 (node 'root', "
                             "translation): CUBICSPLINE output has 2 values for 2 keys (6 "
                             "needed: no tangents); read as LINEAR"),
             qPrintable(l.text));
    const core::Character& c = *l.scene->character;
    const int root = jointNamed(c, "root");
    QCOMPARE(l.scene->report.clips[0].cubicSplineChannels, 0);
    QVERIFY(glm::length(poseAt(l.scene->clips[0], 0.0).positions[size_t(root)] -
                        glm::vec3(2, 0, 0)) < 1e-6f);
    QVERIFY(glm::length(poseAt(l.scene->clips[0], 0.5).positions[size_t(root)] -
                        glm::vec3(1, 0, 0)) < 1e-6f);
}

QTEST_APPLESS_MAIN(TestImportValidation)
#include "tst_import_validation.moc"
