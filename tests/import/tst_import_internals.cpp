// The importer's internal steps on hand-built Assimp scenes: the bad inputs no file in
// assimp-testmodels has (bad-inputs 36-43: null weight arrays, vertex ids out of range,
// repeated bones, channels with no keys or aimed at absent nodes, unsorted keys,
// ticks per second 0, node loops).
#include <QtTest>

#include <assimp/scene.h>

#include <memory>

#include "core/sampling.h"

#include "import/internal/clip_builder.h"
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
    void brokenKeysAreDroppedAndNamed();
    void absurdKeyTimesAreSkippedNotAllocated_data();
    void absurdKeyTimesAreSkippedNotAllocated();
    void clipKeepsJointNodesAndAncestors();
    void channelsKeepTheirOwnKeys();
    void decompositionIsAssimps();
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
    QCOMPARE(out.weights.invalidWeightsSkipped, 4);  // id 7, NaN, two behind a null array
    QCOMPARE(out.weights.firstInvalidWeight,         // the mesh has no name: its index
             std::string("mesh 0, joint 'j', weight 2: vertex 7 is out of range (3 vertices)"));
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
    const auto built = clipFromAnimation(*anim, *nodes, joints, {}, nullptr, clip, report, "clip");
    QVERIFY2(built, report.text().c_str());
    QCOMPARE(clip.channelsSkipped, 2);
    QCOMPARE(clip.keysReordered, 1);
    QVERIFY(clip.ticksPerSecondGuessed);
    QCOMPARE(clip.ticksPerSecond, 25.0);
    QCOMPARE(clip.startTicks, 1.0);  // time 0 of the clip is its first key
    QCOMPARE(clip.endTicks, 3.0);
    QCOMPARE(clip.keyRate, 25.0f);
    QCOMPARE(built->frameCount(), 3);
    for (int f = 0; f < 3; ++f)
        QCOMPARE(built->key(f).positions[1], glm::vec3(float(f + 1), 0.0f, 0.0f));
    QVERIFY(report.hasWarnings());
}

// Keys glTF-Validator would flag: a NaN time, an all-NaN rotation, a negative scale. The
// clip keeps its good keys (a zero rotation reads as the identity); the warnings name the
// clip, node, channel and key.
void TestImportInternals::brokenKeysAreDroppedAndNamed() {
    auto scene = twoNodeScene();
    auto* anim = new aiAnimation();
    anim->mTicksPerSecond = 1.0;
    anim->mNumChannels = 1;
    anim->mChannels = new aiNodeAnim* [1] { new aiNodeAnim() };
    aiNodeAnim* ch = anim->mChannels[0];
    ch->mNodeName = "j";
    ch->mNumPositionKeys = 3;
    ch->mPositionKeys =
        new aiVectorKey[3]{{0.0, {0, 0, 0}}, {std::nan(""), {1, 0, 0}}, {2.0, {2, 0, 0}}};
    ch->mNumRotationKeys = 3;
    const float nan = std::nanf("");
    ch->mRotationKeys = new aiQuatKey[3]{{0.0, aiQuaternion(1, 0, 0, 0)},
                                         {1.0, aiQuaternion(nan, nan, nan, nan)},
                                         {2.0, aiQuaternion(0, 0, 0, 0)}};
    ch->mNumScalingKeys = 2;
    ch->mScalingKeys = new aiVectorKey[2]{{0.0, {1, 1, 1}}, {2.0, {-1, 1, 1}}};
    scene->mNumAnimations = 1;
    scene->mAnimations = new aiAnimation* [1] { anim };
    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "broken.gltf");
    QVERIFY(nodes);
    const JointSet joints = animatedNodeJoints(*scene, *nodes);
    import::ClipReport clip{.name = "kick"};
    const auto built =
        clipFromAnimation(*anim, *nodes, joints, {}, nullptr, clip, report, "broken.gltf");
    QVERIFY2(built, report.text().c_str());
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains("clip 'kick': 2 keys dropped") &&
                 text.contains("node 'j', translation key 1 (time)"),
             qPrintable(text));
    QVERIFY2(text.contains("1 scale keys are negative") && text.contains("node 'j', scale key 1"),
             qPrintable(text));
    const auto nodesOfClip = built->nodes();
    const auto j = std::find_if(nodesOfClip.begin(), nodesOfClip.end(),
                                [](const core::ClipNode& n) { return n.name == "j"; });
    QVERIFY(j != nodesOfClip.end());
    QCOMPARE(j->translation.times.size(), size_t(2));
    QCOMPARE(j->rotation.times.size(), size_t(2));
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
    const auto built =
        clipFromAnimation(*anim, *nodes, joints, {}, nullptr, clip, report, "mutated.gltf");
    QVERIFY(!built);
    QVERIFY2(QString::fromStdString(report.text()).contains("clip 'long' lasts"),
             report.text().c_str());
}

namespace {

JointSet jointsOf(const NodeTable& nodes, std::vector<int> jointNodes) {
    JointSet js;
    for (int n : jointNodes) {
        js.node.push_back(n);
        js.skeleton.names.push_back(n >= 0 ? nodes.names[size_t(n)] : "loose");
        js.skeleton.parents.push_back(-1);
        js.bind.push_back(n >= 0 ? nodes.restWorld[size_t(n)]
                                 : glm::dmat4(glm::dvec4(2, 0, 0, 0), glm::dvec4(0, 2, 0, 0),
                                              glm::dvec4(0, 0, 2, 0), glm::dvec4(5, 0, 0, 1)));
    }
    js.bindPose = poseOfWorldMatrices(js.bind);
    return js;
}

aiAnimation* animation(const char* node, std::vector<aiVectorKey> positions,
                       std::vector<aiQuatKey> rotations) {
    auto* anim = new aiAnimation();
    anim->mTicksPerSecond = 1.0;
    anim->mNumChannels = 1;
    anim->mChannels = new aiNodeAnim* [1] { new aiNodeAnim() };
    aiNodeAnim* ch = anim->mChannels[0];
    ch->mNodeName = node;
    ch->mNumPositionKeys = unsigned(positions.size());
    ch->mPositionKeys = new aiVectorKey[positions.size()];
    std::copy(positions.begin(), positions.end(), ch->mPositionKeys);
    ch->mNumRotationKeys = unsigned(rotations.size());
    ch->mRotationKeys = new aiQuatKey[rotations.size()];
    std::copy(rotations.begin(), rotations.end(), ch->mRotationKeys);
    return anim;
}

}  // namespace

// root -> a -> b (a joint) and root -> c (animated, no joint below it): the clip holds
// root, a and b; c's channel drives nothing and is pruned. A joint without node is a root
// resting at its bind world transform (translation 5, scale 2).
void TestImportInternals::clipKeepsJointNodesAndAncestors() {
    auto scene = twoNodeScene();  // root -> j
    aiNode* b = node("b", scene->mRootNode->mChildren[0], aiVector3D(0, 1, 0));
    node("c", scene->mRootNode, aiVector3D(0, 0, 3));
    (void)b;
    std::unique_ptr<aiAnimation> anim(animation("c", {{0.0, {0, 0, 3}}, {1.0, {0, 0, 4}}}, {}));
    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "prune");
    QVERIFY(nodes);
    const JointSet joints = jointsOf(*nodes, {nodes->find("b"), -1});
    import::ClipReport clip{.name = "prune"};
    const auto built = clipFromAnimation(*anim, *nodes, joints, {}, nullptr, clip, report, "prune");
    QVERIFY2(built, report.text().c_str());
    QCOMPARE(int(built->nodes().size()), 4);
    QCOMPARE(built->nodes()[0].name, std::string("root"));
    QCOMPARE(built->nodes()[1].name, std::string("j"));
    QCOMPARE(built->nodes()[2].name, std::string("b"));
    QCOMPARE(built->nodes()[2].parent, 1);
    QCOMPARE(built->nodes()[3].parent, -1);
    QCOMPARE(built->nodes()[3].rest.translation, glm::dvec3(5, 0, 0));
    QCOMPARE(built->nodes()[3].rest.scale, glm::dvec3(2, 2, 2));
    QCOMPARE(std::vector<int>(built->jointNodes().begin(), built->jointNodes().end()),
             (std::vector<int>{2, 3}));
    QCOMPARE(clip.nodes, 4);
    core::Pose pose;
    core::sample(*built, 0.5, {false}, pose);
    QCOMPARE(pose.positions[0], glm::vec3(1, 1, 0));  // rest of j (1, 0, 0) + b (0, 1, 0)
    QCOMPARE(pose.positions[1], glm::vec3(5, 0, 0));
    QVERIFY(pose.hasScale());
    QCOMPARE(pose.scales[1], glm::mat3(2.0f));
}

// Positions keyed at 0 and 1 s, rotations at 0 and 2 s: each channel blends between its own
// keys. At 0.5 s the position is halfway and the rotation a quarter of the way (22.5 of
// 90 degrees about z); at 1.5 s the position holds its last key.
void TestImportInternals::channelsKeepTheirOwnKeys() {
    auto scene = twoNodeScene();
    const aiQuaternion quarter(aiVector3D(0, 0, 1), float(M_PI / 2));
    std::unique_ptr<aiAnimation> anim(animation("j", {{0.0, {1, 0, 0}}, {1.0, {3, 0, 0}}},
                                                {{0.0, aiQuaternion()}, {2.0, quarter}}));
    core::Report report;
    const auto nodes = flattenNodes(scene->mRootNode, report, "own");
    QVERIFY(nodes);
    const JointSet joints = jointsOf(*nodes, {nodes->find("j")});
    import::ClipReport clip{.name = "own"};
    const auto built = clipFromAnimation(*anim, *nodes, joints, {}, nullptr, clip, report, "own");
    QVERIFY2(built, report.text().c_str());
    QCOMPARE(built->frameCount(), 3);  // key times 0, 1, 2
    core::Pose pose;
    core::sample(*built, 0.5, {false}, pose);
    QVERIFY(glm::length(pose.positions[0] - glm::vec3(2, 0, 0)) < 1e-6f);
    const glm::quat expected = glm::angleAxis(float(M_PI / 8), glm::vec3(0, 0, 1));
    QVERIFY2(std::abs(glm::dot(pose.orientations[0], expected)) > 1.0f - 1e-6f,
             qPrintable(QString::number(glm::angle(pose.orientations[0]))));
    core::sample(*built, 1.5, {false}, pose);
    QVERIFY(glm::length(pose.positions[0] - glm::vec3(3, 0, 0)) < 1e-6f);
}

// The rest split as Assimp splits it, mirrored matrices included (all scales negated).
void TestImportInternals::decompositionIsAssimps() {
    for (const aiVector3D scale :
         {aiVector3D(1, 2, 3), aiVector3D(-1, 2, 3), aiVector3D(2, 2, -0.5f)}) {
        const aiMatrix4x4 m(scale, aiQuaternion(aiVector3D(1, 2, 3).Normalize(), 0.7f),
                            aiVector3D(4, 5, 6));
        aiVector3D s, p;
        aiQuaternion r;
        m.Decompose(s, r, p);
        const core::LocalTransform l = decomposeTransform(toGlm(m));
        QVERIFY(glm::length(l.translation - glm::dvec3(p.x, p.y, p.z)) < 1e-6);
        QVERIFY(glm::length(l.scale - glm::dvec3(s.x, s.y, s.z)) < 1e-5);
        // Assimp 5.2.5's float quaternion comes out 2% short of unit length here: its direction
        // counts.
        QVERIFY(std::abs(glm::dot(l.rotation, glm::normalize(glm::dquat(r.w, r.x, r.y, r.z)))) >
                1 - 1e-6);
    }
}

QTEST_APPLESS_MAIN(TestImportInternals)
#include "tst_import_internals.moc"
