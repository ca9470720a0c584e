// skinspect_import on files that must fail cleanly (unsupported, broken, malformed), on
// hand-made glTF files with bad skins (bad-inputs 33-37), and its options: cancellation,
// progress, sample rate, static meshes, supported extensions.
#include <QtTest>

#include <atomic>

#include "import/import_scene.h"
#include "test_config.h"

// Assimp 5.2.5's OpenGEX parser leaks when it fails (animation_example.ogex); the leak is
// inside libassimp, so sanitizer builds (SKIN_SANITIZE) suppress it there and only there.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libassimp.so\n";
}

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

std::optional<import::ImportedScene> load(const QString& path, core::Report& report,
                                          const import::ImportOptions& options = {}) {
    return import::importScene(path.toStdString(), options, report);
}

// A glTF 2.0 triangle skinned to two joints (node 1 root, node 2 its child), embedded
// buffer. The variants break one thing each.
struct GltfVariant {
    bool singularIbm = false;       // joint 2's inverse bind matrix is all zeros
    bool emptyJoints = false;       // "joints": []
    bool unweightedVertex = false;  // vertex 2 has weights 0 0 0 0
    bool duplicateNames = false;    // both joints named "j"
};

QByteArray gltf(const GltfVariant& v) {
    QByteArray bin;
    auto floats = [&](std::initializer_list<float> fs) {
        for (float f : fs) bin.append(reinterpret_cast<const char*>(&f), 4);
    };
    floats({0, 0, 0, 1, 0, 0, 0, 1, 0});                          // positions, 36 bytes
    bin.append(QByteArray::fromHex("000000000100000001000000"));  // joints u8 x4, 12 bytes
    floats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0});                       // weights, 48 bytes
    if (v.unweightedVertex)
        floats({0, 0, 0, 0});
    else
        floats({0, 1, 0, 0});
    floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});  // IBM joint 1 (identity), 128 bytes
    if (v.singularIbm)
        floats({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    else
        floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1});
    const QString n1 = v.duplicateNames ? "j" : "root", n2 = v.duplicateNames ? "j" : "tip";
    const QString joints = v.emptyJoints ? "[]" : "[1, 2]";
    return QString(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
 "nodes": [{"mesh": 0, "skin": 0}, {"name": "%1", "children": [2]}, {"name": "%2", "translation": [1, 0, 0]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
 "skins": [{"joints": %3, "inverseBindMatrices": 3}],
 "buffers": [{"byteLength": %4, "uri": "data:application/octet-stream;base64,%5"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 12},
                 {"buffer": 0, "byteOffset": 48, "byteLength": 48}, {"buffer": 0, "byteOffset": 96, "byteLength": 128}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"},
               {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
               {"bufferView": 3, "componentType": 5126, "count": 2, "type": "MAT4"}]})")
        .arg(n1, n2, joints)
        .arg(bin.size())
        .arg(QString::fromLatin1(bin.toBase64()))
        .toUtf8();
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& data) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write(data);
    return path;
}

}  // namespace

class TestImportErrors : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void brokenModelsFailCleanly_data();
    void brokenModelsFailCleanly();
    void malformedFilesFailCleanly_data();
    void malformedFilesFailCleanly();
    void assimpCrashShapesAreRefused_data();
    void assimpCrashShapesAreRefused();
    void inverseBindNotAffine();
    void badSkins_data();
    void badSkins();
    void cancelled();
    void progressIsReported();
    void keyRateOption();
    void staticMeshBindsRigidly();
    void halfLifeMdlIsFlagged();
    void supportedExtensions();
};

void TestImportErrors::initTestCase() {
    if (!QFileInfo::exists(modelPath("X/BCN_Epileptic.X")))
        QSKIP("assimp-testmodels is not installed (" SKIN_ASSIMP_MODELS_DIR
              "); .ci/run installs it");
}

// Files of the package that Assimp 5.2.5 cannot read, or reads wrongly: an error naming
// the cause, no scene.
void TestImportErrors::brokenModelsFailCleanly_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("message");
    QTest::newRow("iqm-loses-skin") << "IQM/mrfixit.iqm"
                                    << "IQM files without their skeleton";
    QTest::newRow("ogex-animation") << "OpenGEX/animation_example.ogex"
                                    << "Not enough values";
    QTest::newRow("ogex-camera") << "OpenGEX/camera.ogex"
                                 << "Validation failed";
    QTest::newRow("ogex-collada") << "OpenGEX/collada.ogex"
                                  << "Validation failed";
    QTest::newRow("ogex-empty-camera") << "OpenGEX/empty_camera.ogex"
                                       << "Validation failed";
    QTest::newRow("ogex-light") << "OpenGEX/light_issue1262.ogex"
                                << "Validation failed";
    // invalid/OutOfMemory.off is left out on purpose: Assimp 5.2.5 takes ~50 s and ~16 GB
    // before it rejects this 309-byte file (see docs/import.md, out-of-process import).
    QTest::newRow("mdl-sequence-file") << "MDL/MDL (HL1)/man01.mdl"
                                       << "MDL sequence file";
    QTest::newRow("mdl-texture-file") << "MDL/MDL (HL1)/manT.mdl"
                                      << "neither a mesh nor an animation";
    for (const char* f : {"empty.3ds", "empty.ase", "empty.lwo", "empty.md5mesh", "empty.obj",
                          "empty.off", "empty.ply", "empty.raw", "empty.smd", "empty.x",
                          "emptyIrrMesh.xml", "malformed.obj", "readme.txt"})
        QTest::newRow(qPrintable(QString("invalid-") + f))
            << QString("invalid/") + f << "Assimp cannot read it";
}

void TestImportErrors::brokenModelsFailCleanly() {
    QFETCH(QString, file);
    QFETCH(QString, message);
    core::Report report;
    QVERIFY(!load(modelPath(file), report));
    QVERIFY(report.hasErrors());
    const QString error = QString::fromStdString(report.firstError());
    QVERIFY2(error.contains(message), qPrintable(error));
    QVERIFY2(error.startsWith(QFileInfo(file).fileName()), qPrintable(error));
}

// Malformed bytes written here: never a crash, never a scene.
void TestImportErrors::malformedFilesFailCleanly_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("data");
    QFile f(modelPath("glTF2/simple_skin/simple_skin.gltf"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray full = f.readAll();
    QTest::newRow("gltf-truncated-half") << "half.gltf" << full.left(full.size() / 2);
    QTest::newRow("gltf-truncated-end") << "end.gltf" << full.left(full.size() - 3);
    QTest::newRow("gltf-empty-object") << "empty.gltf" << QByteArray("{}");
    QTest::newRow("gltf-not-json") << "text.gltf" << QByteArray("this is not json");
    static const char kFbxGarbage[] =
        "Kaydara FBX Binary  \0\x1a\0garbage";  // binary magic, then junk
    QTest::newRow("fbx-garbage") << "garbage.fbx"
                                 << QByteArray(kFbxGarbage, sizeof kFbxGarbage - 1);
    QTest::newRow("x-bad-header") << "bad.x"
                                  << QByteArray("xof 0303txt 0032\nFrame { Mesh { 3; 1.0;");
    QTest::newRow("bvh-truncated")
        << "cut.bvh" << QByteArray("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6");
    QTest::newRow("empty-file") << "nothing.dae" << QByteArray();
}

void TestImportErrors::malformedFilesFailCleanly() {
    QFETCH(QString, name);
    QFETCH(QByteArray, data);
    QTemporaryDir dir;
    const QString path = writeFile(dir, name, data);
    core::Report report;
    QVERIFY(!load(path, report));
    QVERIFY(report.hasErrors());
    QVERIFY(!report.firstError().empty());
    core::Report missing;
    QVERIFY(!load(dir.filePath("absent.gltf"), missing));
    QVERIFY(QString::fromStdString(missing.firstError()).contains("cannot open"));
    core::Report directory;
    QVERIFY(!load(dir.path(), directory));
    QVERIFY(directory.hasErrors());
}

// Files of tests/data/bad/import/ (found by fuzz_import_gltf) whose shape Assimp 5.2.5
// crashes on: refused before Assimp reads them, with an error naming the node and skin.
void TestImportErrors::assimpCrashShapesAreRefused_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("message");
    QTest::newRow("skin-without-inverse-binds")
        << "fuzz_skin_without_inverse_binds.gltf"
        << "fuzz_skin_without_inverse_binds.gltf: node 0 'body': skin 0 has no "
           "inverseBindMatrices, which Assimp 5.2.5 crashes on (assimp#3465); not imported";
    // The same with the member's name broken by a byte that is not UTF-8 ("inverseBind\xdf
    // atrices"): Assimp's JSON parser reads such files, so the check must too.
    QTest::newRow("ill-formed-utf8")
        << "fuzz_skin_ill_formed_utf8.gltf"
        << "fuzz_skin_ill_formed_utf8.gltf: node 0 'body': skin 0 has no "
           "inverseBindMatrices, which Assimp 5.2.5 crashes on (assimp#3465); not imported";
    // WEIGHTS_0 and WEIGHTS_1 but only JOINTS_0 on the skinned quad.
    QTest::newRow("weights-without-joints")
        << "fuzz_weights_without_joints.gltf"
        << "fuzz_weights_without_joints.gltf: mesh 0 'quad', primitive 0 has 2 WEIGHTS_n sets "
           "and 1 JOINTS_n, which Assimp 5.2.5 crashes on in a skinned mesh; not imported";
    // 32 bytes of OpenGEX text in a .gltf: Assimp's glTF importer declines it, its OpenGEX
    // importer takes it by content and reads past the end of the buffer (ASan in libFuzzer's
    // replay; a hang in the fuzzing run).
    QTest::newRow("not-gltf-opengex-text")
        << "fuzz_not_gltf_opengex.gltf"
        << "fuzz_not_gltf_opengex.gltf: not a glTF 2.0 file (the JSON cannot be parsed); not "
           "imported";
}

void TestImportErrors::assimpCrashShapesAreRefused() {
    QFETCH(QString, file);
    QFETCH(QString, message);
    core::Report report;
    QVERIFY(!load(QStringLiteral(SKIN_TEST_DATA_DIR "/bad/import/") + file, report));
    QCOMPARE(QString::fromStdString(report.firstError()), message);
}

// fuzz_import_gltf: joint 'hip' (node 1) has an inverse bind matrix whose last row is
// 0 0 0 0. Its 3x3 part is the identity, but the matrix has no inverse: like a singular one
// it is replaced by the node's rest transform (the origin), so the bind pose stays finite.
void TestImportErrors::inverseBindNotAffine() {
    core::Report report;
    const auto s =
        load(QStringLiteral(SKIN_TEST_DATA_DIR "/bad/import/fuzz_inverse_bind_last_row_zero.gltf"),
             report);
    QVERIFY2(s && s->character, report.text().c_str());
    QCOMPARE(s->report.singularOffsets, 1);
    QVERIFY2(QString::fromStdString(report.text())
                 .contains("first: joint 'hip' of mesh 'meshes[0]' (last row 0 0 0 0, not 0 0 0 "
                           "1): its node's rest transform is the bind pose"),
             report.text().c_str());
    const core::Pose& bind = s->character->bindPose;
    const int hip = s->character->skeleton.findJoint("hip");
    QVERIFY(hip >= 0);
    QCOMPARE(bind.positions[size_t(hip)], glm::vec3(0.0f));
    QCOMPARE(bind.orientations[size_t(hip)], glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
}

// Skins that are wrong in one way: a clean error or a complete, valid character with the
// problem counted; never a crash.
void TestImportErrors::badSkins_data() {
    QTest::addColumn<int>("variant");
    QTest::addColumn<bool>("loads");
    QTest::newRow("well-formed") << 0 << true;
    QTest::newRow("singular-inverse-bind") << 1 << true;  // bad-inputs 33: our determinant check
    QTest::newRow("empty-joints") << 2 << false;          // 34: Assimp leaves mBones non-null
    QTest::newRow("unweighted-vertex") << 3 << true;
    QTest::newRow("duplicate-joint-names") << 4 << false;  // 35: validation catches it
}

void TestImportErrors::badSkins() {
    QFETCH(int, variant);
    QFETCH(bool, loads);
    GltfVariant v;
    v.singularIbm = variant == 1;
    v.emptyJoints = variant == 2;
    v.unweightedVertex = variant == 3;
    v.duplicateNames = variant == 4;
    QTemporaryDir dir;
    core::Report report;
    const auto s = load(writeFile(dir, "skin.gltf", gltf(v)), report);
    QVERIFY2(s || report.hasErrors(), "neither a scene nor an error");
    QCOMPARE(bool(s), loads);
    if (!s) {  // Assimp's validation rejects it
        QVERIFY2(QString::fromStdString(report.firstError()).contains("Validation failed"),
                 report.text().c_str());
        return;
    }
    QVERIFY2(!report.hasErrors(), report.text().c_str());
    QVERIFY(s->character);
    const core::Character& c = *s->character;
    QCOMPARE(c.mesh.vertexCount(), 3);
    QCOMPARE(c.mesh.faceCount(), 1);
    switch (variant) {
        case 0:
            QCOMPARE(c.skeleton.jointCount(), 2);
            QCOMPARE(c.skeleton.parent(1), 0);
            QVERIFY(s->report.bindResidual < 1e-6f);
            QVERIFY(s->report.skinnedMeshTransformIgnored);
            break;
        case 1:  // the tip's bind falls back to its node transform
            QCOMPARE(s->report.singularOffsets, 1);
            QVERIFY(report.hasWarnings());
            break;
        case 3:
            QCOMPARE(s->report.weights.unweightedVertices, 1);
            QCOMPARE(s->report.nodeJoints, 1);
            break;
    }
}

void TestImportErrors::cancelled() {
    std::atomic<bool> flag{true};
    import::ImportOptions options;
    options.cancel = &flag;
    core::Report report;
    QVERIFY(!load(modelPath("X/Testwuson.X"), report, options));
    QCOMPARE(report.firstError(), std::string("Testwuson.X: import cancelled"));

    import::ImportOptions byCallback;
    int calls = 0;
    byCallback.progress = [&](float f) {
        ++calls;
        return f < 0.6f;
    };  // cancel after the parse
    core::Report report2;
    QVERIFY(!load(modelPath("X/Testwuson.X"), report2, byCallback));
    QVERIFY(QString::fromStdString(report2.firstError()).contains("cancelled"));
    QVERIFY(calls > 0);
}

void TestImportErrors::progressIsReported() {
    std::vector<float> seen;
    import::ImportOptions options;
    options.progress = [&](float f) {
        seen.push_back(f);
        return true;
    };
    core::Report report;
    QVERIFY(load(modelPath("X/Testwuson.X"), report, options));
    QVERIFY(!seen.empty());
    for (float f : seen) QVERIFY(f >= 0.0f && f <= 1.0f);
    QCOMPARE(seen.back(), 1.0f);
}

// The key-rate option sets the timeline step and the export grid only: the clip keeps the
// file's 30 keys (0.9667 s at 30/s), and exporting it resamples at 60/s (59 poses).
void TestImportErrors::keyRateOption() {
    import::ImportOptions options;
    options.keyRate = 60.0f;
    core::Report report;
    const auto s = load(modelPath("X/Testwuson.X"), report, options);
    QVERIFY(s);
    QCOMPARE(s->clips[0].keyRate(), 60.0f);
    QCOMPARE(s->clips[0].frameCount(), 30);
    QCOMPARE(s->clips[0].toRaw().keys.size(), size_t(59));
    QVERIFY(!s->report.clips[0].keyRateFromKeys);
    const auto plain = load(modelPath("X/Testwuson.X"), report);
    QVERIFY(plain);
    QCOMPARE(plain->clips[0].toRawClip().nodes.size(), s->clips[0].toRawClip().nodes.size());
    QVERIFY(plain->clips[0].key(7) == s->clips[0].key(7));  // the same channels
}

// A model without bones opens: its mesh follows its node (one joint per mesh node).
void TestImportErrors::staticMeshBindsRigidly() {
    core::Report report;
    const auto s = load(modelPath("FBX/box.fbx"), report);
    QVERIFY2(s && s->character, report.text().c_str());
    QCOMPARE(s->report.bones, 0);
    QVERIFY(s->report.rigidMeshes >= 1);
    QCOMPARE(s->character->skeleton.jointCount(), s->report.nodeJoints);
    QVERIFY(s->report.bindResidual < 1e-5f * std::max(1.0f, s->character->mesh.size()));
}

void TestImportErrors::halfLifeMdlIsFlagged() {
    core::Report report;
    const auto s = load(modelPath("MDL/MDL (HL1)/man.mdl"), report);
    QVERIFY(s && s->character);
    QVERIFY(!s->report.formatNotes.empty());
    QVERIFY(QString::fromStdString(s->report.formatNotes[0]).contains("durations"));
    QVERIFY(report.hasWarnings());
    for (const import::ClipReport& c : s->report.clips) QVERIFY(c.endTicks < c.fileDurationTicks);
}

void TestImportErrors::supportedExtensions() {
    const std::vector<std::string> exts = import::supportedExtensions();
    for (const char* e : {"gltf", "glb", "fbx", "dae", "x", "md5mesh", "bvh", "smd", "b3d", "obj"})
        QVERIFY2(std::binary_search(exts.begin(), exts.end(), e), e);
    QVERIFY(std::is_sorted(exts.begin(), exts.end()));
    QVERIFY(import::isSupportedFile("model.GLTF"));
    QVERIFY(!import::isSupportedFile("notes.docx"));
}

QTEST_APPLESS_MAIN(TestImportErrors)
#include "tst_import_errors.moc"
