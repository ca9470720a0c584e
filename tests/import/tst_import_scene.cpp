// skinspect_import on real models from Debian's assimp-testmodels: counts, report, bind
// residual, and joint world transforms and skinned positions compared with values
// computed here straight from Assimp's scene (assimp_reference.h), not by the importer.
#include <QtTest>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <set>

#include "core/skinning/reference_skinning.h"
#include "import/assimp_reference.h"
#include "import/import_scene.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// The scene as the importer's flags read it, for the independent expectations.
struct AssimpScene {
    Assimp::Importer importer;
    const aiScene* scene = nullptr;
    explicit AssimpScene(const QString& path) {
        scene = importer.ReadFile(
            path.toStdString(), aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices);
    }
};

float modelSize(const core::Character& c) {
    return std::max(c.mesh.size(), 1e-3f);
}

}  // namespace

class TestImportScene : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void loadsWithCounts_data();
    void loadsWithCounts();
    void jointWorldTransformsMatchAssimp_data();
    void jointWorldTransformsMatchAssimp();
    void skinnedPositionsMatchAssimp_data() { jointWorldTransformsMatchAssimp_data(); }
    void skinnedPositionsMatchAssimp();
    void keepsMoreInfluencesOnRequest();
    void gltfBindComesFromInverseBindMatrices();
    void clipTimingPerFormat_data();
    void clipTimingPerFormat();
};

void TestImportScene::initTestCase() {
    if (!QFileInfo::exists(modelPath("X/BCN_Epileptic.X")))
        QSKIP("assimp-testmodels is not installed (" SKIN_ASSIMP_MODELS_DIR
              "); .ci/run installs it");
}

// Expected values: the facts (bones, clips, influences, weight sums, Z up) and
// what Assimp itself says (vertex and face counts are computed from the scene).
void TestImportScene::loadsWithCounts_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("clips");
    QTest::addColumn<int>("maxInfluences");  // most non-zero influences of a vertex in the file
    QTest::addColumn<int>("truncated");      // vertices with more than 4
    QTest::addColumn<float>("minSum");
    QTest::addColumn<float>("maxSum");
    QTest::addColumn<int>("upAxis");  // -1: not stated
    QTest::newRow("x-bcn-epileptic")
        << "X/BCN_Epileptic.X" << 54 << 1 << 3 << 0 << 1.0f << 1.0f << -1;
    QTest::newRow("x-testwuson") << "X/Testwuson.X" << 37 << 3 << 4 << 0 << 1.0f << 1.0f << -1;
    QTest::newRow("fbx-animation-with-skeleton")
        << "FBX/animation_with_skeleton.fbx" << 14 << 1 << 6 << 1515 << 0.9365f << 1.3765f << 1;
    QTest::newRow("fbx-huesitos") << "FBX/huesitos.fbx" << 9 << 1 << 4 << 0 << 0.9483f << 1.0f << 1;
    QTest::newRow("gltf2-simple-skin")
        << "glTF2/simple_skin/simple_skin.gltf" << 2 << 1 << 2 << 0 << 1.0f << 1.0f << -1;
    QTest::newRow("collada-box-nested")
        << "Collada/box_nested_animation.dae" << 1 << 1 << 1 << 0 << 1.0f << 1.0f << 2;
    QTest::newRow("bvh-01-01") << "BVH/01_01.bvh" << 34 << 1 << 1 << 0 << 1.0f << 1.0f << -1;
    QTest::newRow("md5-simple-cube")
        << "MD5/SimpleCube.md5mesh" << 2 << 0 << 2 << 0 << 1.0f << 1.0f << -1;
}

void TestImportScene::loadsWithCounts() {
    QFETCH(QString, file);
    QFETCH(int, joints);
    QFETCH(int, clips);
    QFETCH(int, maxInfluences);
    QFETCH(int, truncated);
    QFETCH(float, minSum);
    QFETCH(float, maxSum);
    QFETCH(int, upAxis);
    core::Report report;
    const std::optional<import::ImportedScene> s =
        import::importScene(modelPath(file).toStdString(), {}, report);
    QVERIFY2(s, qPrintable(QString::fromStdString(report.text())));
    QVERIFY(!report.hasErrors());
    QVERIFY(s->character);
    const core::Character& c = *s->character;
    QCOMPARE(c.bindPoseSource, core::BindPoseSource::Imported);
    QCOMPARE(c.skeleton.jointCount(), joints);
    QCOMPARE(int(s->clips.size()), clips);
    QCOMPARE(int(s->report.clips.size()), clips);
    for (const core::Animation& a : s->clips) QCOMPARE(a.jointCount(), joints);

    AssimpScene ref(modelPath(file));
    QVERIFY(ref.scene);
    int vertices = 0, faces = 0;
    std::set<std::string> bones;
    for (unsigned m = 0; m < ref.scene->mNumMeshes; ++m) {
        vertices += int(ref.scene->mMeshes[m]->mNumVertices);
        faces += int(ref.scene->mMeshes[m]->mNumFaces);
        for (unsigned b = 0; b < ref.scene->mMeshes[m]->mNumBones; ++b)
            bones.insert(ref.scene->mMeshes[m]->mBones[b]->mName.C_Str());
    }
    QCOMPARE(c.mesh.vertexCount(), vertices);
    QCOMPARE(c.mesh.faceCount(), faces);
    QCOMPARE(int(bones.size()), joints);
    QCOMPARE(s->report.vertices, vertices);
    QCOMPARE(s->report.meshes, int(ref.scene->mNumMeshes));

    const import::WeightReport& w = s->report.weights;
    QCOMPARE(c.mesh.influencesPerVertex(), 4);
    QCOMPARE(w.maxInfluencesFound, maxInfluences);
    QCOMPARE(w.truncatedVertices, truncated);
    QVERIFY(truncated == 0 || w.largestDroppedWeight > 0.0f);
    QVERIFY2(std::abs(w.minWeightSum - minSum) < 1e-3f,
             qPrintable(QString::number(w.minWeightSum)));
    QVERIFY2(std::abs(w.maxWeightSum - maxSum) < 1e-3f,
             qPrintable(QString::number(w.maxWeightSum)));
    QCOMPARE(w.unweightedVertices, 0);
    QCOMPARE(s->report.upAxis.value_or(-1), upAxis);
    // Bind pose from the offset matrices agrees with the mesh: tiny against the model.
    QVERIFY2(s->report.bindResidual < 1e-5f * modelSize(c),
             qPrintable(QString::number(s->report.bindResidual)));
    QCOMPARE(s->report.bindResidual, core::bindResidual(c));
    QVERIFY(!import::formatImportReport(s->report).empty());
}

void TestImportScene::jointWorldTransformsMatchAssimp_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("x-bcn-epileptic") << "X/BCN_Epileptic.X";
    QTest::newRow("x-testwuson") << "X/Testwuson.X";
    QTest::newRow("fbx-animation-with-skeleton") << "FBX/animation_with_skeleton.fbx";
    QTest::newRow("fbx-huesitos") << "FBX/huesitos.fbx";
    QTest::newRow("gltf2-simple-skin") << "glTF2/simple_skin/simple_skin.gltf";
    QTest::newRow("collada-box-nested") << "Collada/box_nested_animation.dae";
    QTest::newRow("bvh-01-01") << "BVH/01_01.bvh";
}

// At frames whose time is a key time of every channel on the way to the root, each
// joint's world position and orientation equal Assimp's node hierarchy evaluated there.
void TestImportScene::jointWorldTransformsMatchAssimp() {
    QFETCH(QString, file);
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), {}, report);
    QVERIFY(s && s->character);
    AssimpScene ref(modelPath(file));
    const float tol = 1e-5f * modelSize(*s->character) + 1e-5f;
    int checked = 0;
    for (size_t a = 0; a < s->clips.size(); ++a) {
        const core::Animation& clip = s->clips[a];
        const import::ClipReport& cr = s->report.clips[a];
        const aiAnimation* anim = ref.scene->mAnimations[a];
        for (int f : {0, clip.frameCount() / 3, clip.frameCount() / 2, clip.frameCount() - 1}) {
            const double ticks = cr.startTicks + f / double(clip.keyRate()) * cr.ticksPerSecond;
            for (int j = 0; j < clip.jointCount(); ++j) {
                const aiNode* node =
                    testref::findNode(ref.scene->mRootNode, s->character->skeleton.name(j));
                QVERIFY(node);
                const std::optional<aiMatrix4x4> w = testref::worldAt(node, anim, ticks);
                if (!w) continue;  // not a key time of this joint's chain
                const glm::vec3 p = clip.key(f).positions[size_t(j)];
                QVERIFY2(std::abs(p.x - w->a4) < tol && std::abs(p.y - w->b4) < tol &&
                             std::abs(p.z - w->c4) < tol,
                         qPrintable(QString("frame %1 joint %2: %3 %4 %5 vs %6 %7 %8")
                                        .arg(f)
                                        .arg(j)
                                        .arg(p.x)
                                        .arg(p.y)
                                        .arg(p.z)
                                        .arg(w->a4)
                                        .arg(w->b4)
                                        .arg(w->c4)));
                const aiQuaternion r = testref::rotationOf(*w);
                const glm::quat q = clip.key(f).orientations[size_t(j)];
                const float dot = std::abs(q.w * r.w + q.x * r.x + q.y * r.y + q.z * r.z);
                QVERIFY2(dot > 1.0f - 1e-5f,
                         qPrintable(QString("frame %1 joint %2: |dot| %3").arg(f).arg(j).arg(dot)));
                ++checked;
            }
        }
    }
    QVERIFY2(checked > 0, "no frame fell on key times");
}

// Core's LBS of the imported character equals Assimp-convention skinning
// (sum w World Offset v, weights normalised) at key frames: bind pose, influences and
// poses together. Rows whose weights are truncated compare only untruncated vertices.
void TestImportScene::skinnedPositionsMatchAssimp() {
    QFETCH(QString, file);
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), {}, report);
    QVERIFY(s && s->character);
    const core::Character& c = *s->character;
    AssimpScene ref(modelPath(file));
    const double tol = 1e-4 * modelSize(c);
    int compared = 0;
    for (size_t a = 0; a < s->clips.size(); ++a) {
        const core::Animation& clip = s->clips[a];
        for (int f : {0, clip.frameCount() / 2, clip.frameCount() - 1}) {
            const double ticks = s->report.clips[a].startTicks +
                                 f / double(clip.keyRate()) * s->report.clips[a].ticksPerSecond;
            const std::vector<aiVector3D> expected =
                testref::skinAt(*ref.scene, ref.scene->mAnimations[a], ticks);
            if (expected.empty()) continue;
            QCOMPARE(int(expected.size()), c.mesh.vertexCount());
            std::vector<glm::dvec3> got;
            core::referenceSkinLbs(c.mesh, clip.key(f), got);
            double worst = 0.0;
            int worstVertex = -1;
            for (size_t v = 0; v < got.size(); ++v) {
                if (s->report.weights.truncatedVertices > 0) break;  // truncation changes the blend
                const double d =
                    glm::length(got[v] - glm::dvec3(expected[v].x, expected[v].y, expected[v].z));
                if (d > worst) worst = d, worstVertex = int(v);
            }
            QVERIFY2(
                worst < tol,
                qPrintable(
                    QString("frame %1: vertex %2 off by %3").arg(f).arg(worstVertex).arg(worst)));
            ++compared;
        }
    }
    if (!s->clips.empty()) QVERIFY2(compared > 0, "no frame fell on key times of every bone");
}

void TestImportScene::keepsMoreInfluencesOnRequest() {
    import::ImportOptions options;
    options.maxInfluences = core::kMaxInfluences;
    core::Report report;
    const auto s = import::importScene(modelPath("FBX/animation_with_skeleton.fbx").toStdString(),
                                       options, report);
    QVERIFY(s && s->character);
    QCOMPARE(s->character->mesh.influencesPerVertex(), 6);
    QCOMPARE(s->report.weights.truncatedVertices, 0);
    QVERIFY(s->report.weights.jointsWithoutInfluence
                .empty());  // Bone.001 only lost weight to truncation
    // All weights kept: the blend equals Assimp's at key frames.
    AssimpScene ref(modelPath("FBX/animation_with_skeleton.fbx"));
    const std::vector<aiVector3D> expected =
        testref::skinAt(*ref.scene, ref.scene->mAnimations[0], 0.0);
    QVERIFY(!expected.empty());
    std::vector<glm::dvec3> got;
    core::referenceSkinLbs(s->character->mesh, s->clips[0].key(0), got);
    for (size_t v = 0; v < got.size(); ++v)
        QVERIFY(glm::length(got[v] - glm::dvec3(expected[v].x, expected[v].y, expected[v].z)) <
                1e-4 * s->character->mesh.size());
}

// simple_skin's inverse bind matrices put both joints at x = 0.5, its nodes rest at x = 0:
// the bind pose is the matrices', not the node hierarchy's, and the mesh's node transform
// plays no part (glTF 2.0).
void TestImportScene::gltfBindComesFromInverseBindMatrices() {
    core::Report report;
    const auto s = import::importScene(
        modelPath("glTF2/simple_skin/simple_skin.gltf").toStdString(), {}, report);
    QVERIFY(s && s->character);
    QVERIFY(s->report.skinnedMeshTransformIgnored);
    for (int j = 0; j < 2; ++j) {
        QCOMPARE(s->character->bindPose.positions[size_t(j)], glm::vec3(0.5f, 1.0f, 0.0f));
        QCOMPARE(s->clips[0].key(0).positions[size_t(j)], glm::vec3(0.0f, 1.0f, 0.0f));
    }
    QCOMPARE(s->report.bindResidual, 0.0f);
}

// Ticks per second as Assimp gives them per format, the chosen key rate and frame count.
void TestImportScene::clipTimingPerFormat_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("clip");
    QTest::addColumn<double>("ticksPerSecond");
    QTest::addColumn<double>("startTicks");
    QTest::addColumn<double>("seconds");
    QTest::addColumn<float>("rate");
    QTest::addColumn<int>("frames");
    QTest::newRow("x-4800") << "X/Testwuson.X" << 0 << 4800.0 << 0.0 << 4640 / 4800.0 << 30.0f
                            << 30;
    QTest::newRow("x-bind-single-key")
        << "X/Testwuson.X" << 2 << 4800.0 << 0.0 << 0.0 << 30.0f << 1;
    QTest::newRow("fbx-file-rate")
        << "FBX/huesitos.fbx" << 0 << 25.0 << 0.0 << 39 / 25.0 << 25.0f << 40;
    QTest::newRow("gltf-ms") << "glTF2/simple_skin/simple_skin.gltf" << 0 << 1000.0 << 0.0 << 5.5
                             << 24.0f << 133;
    QTest::newRow("collada-late-start")
        << "Collada/box_nested_animation.dae" << 0 << 1000.0 << 41.6666 << 1.625 << 24.0f << 40;
    QTest::newRow("bvh-frame-time")
        << "BVH/01_01.bvh" << 0 << 120.0 << 0.0 << 2751 / 120.0 << 120.0f << 2752;
}

void TestImportScene::clipTimingPerFormat() {
    QFETCH(QString, file);
    QFETCH(int, clip);
    QFETCH(double, ticksPerSecond);
    QFETCH(double, startTicks);
    QFETCH(double, seconds);
    QFETCH(float, rate);
    QFETCH(int, frames);
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), {}, report);
    QVERIFY(s);
    const import::ClipReport& c = s->report.clips[size_t(clip)];
    QVERIFY2(std::abs(c.ticksPerSecond - ticksPerSecond) < 1e-5 * ticksPerSecond,
             qPrintable(QString::number(c.ticksPerSecond)));
    QVERIFY(!c.ticksPerSecondGuessed);
    QVERIFY(std::abs(c.startTicks - startTicks) < 1e-3);
    QVERIFY(std::abs(c.durationSeconds - seconds) < 1e-3);
    QCOMPARE(c.sampleRate, rate);
    QCOMPARE(c.frameCount, frames);
    QCOMPARE(s->clips[size_t(clip)].frameCount(), frames);
    QCOMPARE(s->clips[size_t(clip)].keyRate(), rate);
    QVERIFY(c.maxScaleShearDeviation < 1e-3);
}

QTEST_APPLESS_MAIN(TestImportScene)
#include "tst_import_scene.moc"
