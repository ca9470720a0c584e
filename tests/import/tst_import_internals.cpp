// The importer's internal steps on hand-built Assimp scenes: the bad inputs no file in
// assimp-testmodels has (bad-inputs 36-43: null weight arrays, vertex ids out of range,
// repeated bones, channels with no keys or aimed at absent nodes, unsorted keys,
// ticks per second 0, node loops).
#include <QtTest>

#include <assimp/scene.h>

#include <memory>

#include "import/internal/clip_sampler.h"
#include "import/internal/scene_graph.h"
#include "import/internal/skin_builder.h"

using namespace import::internal;

namespace {

aiNode* node(const char* name, aiNode* parent = nullptr, aiVector3D translation = {}) {
    auto* n = new aiNode(name);
    n->mTransformation = aiMatrix4x4(aiVector3D(1, 1, 1), aiQuaternion(), translation);
    if (parent) parent->addChildren(1, &n);
    return n;
}

aiBone* bone(const char* name, std::vector<aiVertexWeight> weights, bool nullArray = false) {
    auto* b = new aiBone();
    b->mName = name;
    b->mNumWeights = unsigned(weights.size());
    if (!nullArray) {
        b->mWeights = new aiVertexWeight[weights.size()];
        std::copy(weights.begin(), weights.end(), b->mWeights);
    }
    return b;
}

// root (the mesh's node) -> j at x = 1.
std::unique_ptr<aiScene> twoNodeScene() {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = node("root");
    node("j", scene->mRootNode, aiVector3D(1, 0, 0));
    return scene;
}

}  // namespace

class TestImportInternals : public QObject {
    Q_OBJECT
private slots:
    void nodeLoopIsAnError();
    void badWeightsAreSkippedAndCounted();
    void badChannelsAreSkippedAndCounted();
    void absurdKeyTimesAreSkippedNotAllocated_data();
    void absurdKeyTimesAreSkippedNotAllocated();
};

void TestImportInternals::nodeLoopIsAnError() {
    auto scene = twoNodeScene();
    aiNode* j = scene->mRootNode->mChildren[0];
    j->mChildren = new aiNode* [1] { scene->mRootNode };  // j -> root: a loop
    j->mNumChildren = 1;
    core::Report report;
    QVERIFY(!flattenNodes(scene->mRootNode, report, "loop"));
    QVERIFY(QString::fromStdString(report.firstError()).contains("reached twice"));
    delete[] j->mChildren;  // undo before the scene deletes its nodes
    j->mChildren = nullptr;
    j->mNumChildren = 0;
}

void TestImportInternals::badWeightsAreSkippedAndCounted() {
    auto scene = twoNodeScene();
    auto* mesh = new aiMesh();
    mesh->mNumVertices = 3;
    mesh->mVertices = new aiVector3D[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->mNumFaces = 1;
    mesh->mFaces = new aiFace[1];
    mesh->mFaces[0].mNumIndices = 3;
    mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    mesh->mNumBones = 3;
    mesh->mBones = new aiBone* [3] {
        bone("j", {{0, 1.0f}, {1, 0.5f}, {7, 1.0f}, {2, std::nanf("")}}),  // id 7 >= 3, NaN weight
            bone("j", {{1, 0.5f}}),                                        // the same bone again
            bone("root", {{0, 1.0f}, {1, 1.0f}}, true)
    };  // mWeights null
    mesh->mBones[0]->mOffsetMatrix =
        aiMatrix4x4(aiVector3D(1, 1, 1), aiQuaternion(), aiVector3D(-1, 0, 0));
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh* [1] { mesh };
    scene->mRootNode->mNumMeshes = 1;
    scene->mRootNode->mMeshes = new unsigned[1]{0};

    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "weights");
    QVERIFY(nodes);
    import::ImportReport out;
    auto build = buildSkin(
        *scene, *nodes, false, {}, [] { return false; }, out, report, "weights");
    QVERIFY2(build, report.text().c_str());
    QCOMPARE(out.weights.invalidWeightsSkipped, 4);   // id 7, NaN, two behind a null array
    QCOMPARE(out.weights.duplicateWeightsMerged, 1);  // vertex 1: j 0.5 + j 0.5
    QCOMPARE(out.weights.unweightedVertices, 1);      // vertex 2 follows the mesh node 'root'
    QCOMPARE(out.joints, 2);
    QCOMPARE(build->joints.skeleton.names, (std::vector<std::string>{"root", "j"}));
    QCOMPARE(build->joints.skeleton.parents, (std::vector<int>{-1, 0}));
    const std::optional<core::SkinnedMesh> mesh2 =
        core::buildMesh(std::move(build->mesh), 2, report, "weights");
    QVERIFY2(mesh2, report.text().c_str());
    QCOMPARE(mesh2->influences(1)[0].weight, 1.0f);
    QCOMPARE(mesh2->influences(1)[0].joint, 1u);
    QCOMPARE(mesh2->influences(1)[0].local, glm::vec3(0.0f));  // vertex 1 sits on j's bind origin
    QCOMPARE(mesh2->influences(2)[0].joint, 0u);
}

void TestImportInternals::badChannelsAreSkippedAndCounted() {
    auto scene = twoNodeScene();
    auto* anim = new aiAnimation();
    anim->mTicksPerSecond = 0.0;  // unknown (bad-inputs 39)
    anim->mDuration = 3.0;
    anim->mNumChannels = 3;
    anim->mChannels = new aiNodeAnim*[3];
    for (unsigned c = 0; c < 3; ++c) anim->mChannels[c] = new aiNodeAnim();
    anim->mChannels[0]->mNodeName = "missing";  // absent node (41)
    anim->mChannels[0]->mNumPositionKeys = 1;
    anim->mChannels[0]->mPositionKeys = new aiVectorKey[1]{{0.0, {5, 5, 5}}};
    anim->mChannels[1]->mNodeName = "root";  // no keys at all (38)
    anim->mChannels[2]->mNodeName = "j";     // keys out of order (42)
    anim->mChannels[2]->mNumPositionKeys = 3;
    anim->mChannels[2]->mPositionKeys =
        new aiVectorKey[3]{{2.0, {2, 0, 0}}, {1.0, {1, 0, 0}}, {3.0, {3, 0, 0}}};
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { anim };

    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "clip");
    QVERIFY(nodes);
    const JointSet joints = animatedNodeJoints(*scene, *nodes);
    QCOMPARE(joints.skeleton.names, (std::vector<std::string>{"root", "j"}));
    import::ClipReport clip{.name = "clip c"};  // constructed: GCC 12 -Wrestrict misfires on assign
    const auto built = sampleClip(
        *anim, *nodes, joints, {}, [] { return false; }, clip, report, "clip");
    QVERIFY2(built, report.text().c_str());
    QCOMPARE(clip.channelsSkipped, 2);
    QCOMPARE(clip.keysReordered, 1);
    QVERIFY(clip.ticksPerSecondGuessed);
    QCOMPARE(clip.ticksPerSecond, 25.0);
    QCOMPARE(clip.startTicks, 1.0);  // time 0 of the clip is its first key
    QCOMPARE(clip.endTicks, 3.0);
    QCOMPARE(clip.sampleRate, 25.0f);
    QCOMPARE(built->frameCount(), 3);
    for (int f = 0; f < 3; ++f)
        QCOMPARE(built->key(f).positions[1], glm::vec3(float(f + 1), 0.0f, 0.0f));
    QVERIFY(report.hasWarnings());
}

// A key time of 1e30 ticks (a mutated file) once overflowed the frame count's integer
// conversion and asked for 9.2e18 poses: the clip is skipped with a warning instead.
void TestImportInternals::absurdKeyTimesAreSkippedNotAllocated_data() {
    QTest::addColumn<double>("time");
    QTest::addColumn<double>("ticksPerSecond");
    QTest::newRow("1e30-ticks") << 1e30 << 25.0;
    QTest::newRow("max-double") << 1.7e308 << 1.0;
    QTest::newRow("tiny-ticks-per-second") << 10.0 << 1e-300;
}

void TestImportInternals::absurdKeyTimesAreSkippedNotAllocated() {
    QFETCH(double, time);
    QFETCH(double, ticksPerSecond);
    auto scene = twoNodeScene();
    auto* anim = new aiAnimation();
    anim->mTicksPerSecond = ticksPerSecond;
    anim->mDuration = time;
    anim->mNumChannels = 1;
    anim->mChannels = new aiNodeAnim* [1] { new aiNodeAnim() };
    anim->mChannels[0]->mNodeName = "j";
    anim->mChannels[0]->mNumPositionKeys = 2;
    anim->mChannels[0]->mPositionKeys = new aiVectorKey[2]{{0.0, {1, 0, 0}}, {time, {2, 0, 0}}};
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { anim };
    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "clip");
    QVERIFY(nodes);
    const JointSet joints = animatedNodeJoints(*scene, *nodes);
    import::ClipReport clip{.name = "long"};
    const auto built = sampleClip(
        *anim, *nodes, joints, {}, [] { return false; }, clip, report, "mutated.gltf");
    QVERIFY(!built);
    QVERIFY2(QString::fromStdString(report.text()).contains("clip 'long' lasts"), report.text().c_str());
}

QTEST_APPLESS_MAIN(TestImportInternals)
#include "tst_import_internals.moc"
