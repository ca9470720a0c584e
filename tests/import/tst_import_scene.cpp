// skinspect_import on real models from Debian's assimp-testmodels: counts, report, bind
// residual, and joint world transforms and skinned positions compared with values
// computed here straight from Assimp's scene (assimp_reference.h), not by the importer.
#include <QtTest>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cmath>
#include <set>

#include "core/sampling.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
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

// Every model of assimp-testmodels with bones and node animation (a sweep of the package
// with Assimp); all of them import. CSM has no mesh (an animation-only file: joints only).
const char* const kAnimatedModels[] = {
    "X/BCN_Epileptic.X",
    "X/Testwuson.X",
    "X/anim_test.x",
    "FBX/animation_with_skeleton.fbx",
    "FBX/huesitos.fbx",
    "glTF2/simple_skin/simple_skin.gltf",
    "Collada/box_nested_animation.dae",
    "BVH/01_01.bvh",
    "BVH/01_03.bvh",
    "BVH/Boxing_Toes.bvh",
    "CSM/ThomasFechten.csm",
    "SMD/WusonSMD.smd",
    "SMD/holy_grailref.smd",
    "SMD/triangle.smd",
    "MDL/MDL (HL1)/man.mdl",
    "MDL/MDL (HL1)/alpha_test.mdl",
    "MDL/MDL (HL1)/blend_additive.mdl",
    "MDL/MDL (HL1)/chrome_sphere.mdl",
    "MDL/MDL (HL1)/duplicate_bodyparts.mdl",
    "MDL/MDL (HL1)/duplicate_sequences.mdl",
    "MDL/MDL (HL1)/duplicate_submodels.mdl",
    "MDL/MDL (HL1)/sequence_transitions.mdl",
    "MDL/MDL (HL1)/unnamed_bodyparts.mdl",
    "MDL/MDL (HL1)/unnamed_bones.mdl",
    "MDL/MDL (HL1)/unnamed_sequences.mdl",
    "MDL/MDL (HL1)/duplicate_sequence_groups/duplicate_sequence_groups.mdl",
    "MDL/MDL (HL1)/unnamed_sequence_groups/unnamed_sequence_groups.mdl",
};

// The extent of the model: its bind mesh, or for animation-only files its rest joints.
double sizeOf(const import::ImportedScene& s) {
    if (s.character) return modelSize(*s.character);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : s.animationRestPose.positions)
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    return std::max(double(glm::length(hi - lo)), 1e-3);
}

// Times (ticks) to check a clip at: up to 12 key intervals spread over the clip, at their
// first key (true), halfway and a quarter of the way (false), and the last key.
std::vector<std::pair<double, bool>> sampleTimes(const aiAnimation& anim) {
    std::set<double> keys;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
        const aiNodeAnim* ch = anim.mChannels[c];
        for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) keys.insert(ch->mPositionKeys[k].mTime);
        for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) keys.insert(ch->mRotationKeys[k].mTime);
        for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) keys.insert(ch->mScalingKeys[k].mTime);
    }
    const std::vector<double> t(keys.begin(), keys.end());
    std::vector<std::pair<double, bool>> out;
    const size_t step = std::max<size_t>(1, t.size() / 12);
    for (size_t k = 0; k + 1 < t.size(); k += step)
        for (double u : {0.0, 0.5, 0.25}) out.push_back({t[k] + u * (t[k + 1] - t[k]), u == 0.0});
    out.push_back({t.back(), true});
    return out;
}

// Largest difference of any joint's world transform from Assimp's at `ticks`: the
// position, and the 3x3 part (orientation * scale) scaled by its own size.
double jointError(const aiScene& scene, const aiAnimation& anim, const core::Animation& clip,
                  const core::Pose& pose, double ticks) {
    double worst = 0.0;
    for (int j = 0; j < clip.jointCount(); ++j) {
        const std::string& name = clip.nodes()[size_t(clip.jointNodes()[size_t(j)])].name;
        const aiNode* node = testref::findNode(scene.mRootNode, name);
        if (!node) continue;  // a bone without node: it keeps its bind pose
        const glm::dmat4 w = testref::worldAt(scene.mRootNode, node, &anim, ticks);
        worst =
            std::max(worst, glm::length(glm::dvec3(pose.positions[size_t(j)]) - glm::dvec3(w[3])));
        const glm::dmat3 linear =
            glm::mat3_cast(glm::dquat(pose.orientations[size_t(j)])) * glm::dmat3(pose.scale(j));
        const double scale = std::max(1.0, glm::length(glm::dvec3(w[0])));
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, glm::length(linear[c] - glm::dvec3(w[c])) / scale);
    }
    return worst;
}

}  // namespace

class TestImportScene : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void loadsWithCounts_data();
    void loadsWithCounts();
    void clipsMatchAssimpBetweenKeys_data();
    void clipsMatchAssimpBetweenKeys();
    void scaledBindWorksOnSeedBackends_data();
    void scaledBindWorksOnSeedBackends();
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

// Every model of assimp-testmodels with bones and node animation that the importer accepts
// (found by a sweep of the package: docs/import.md).
void TestImportScene::clipsMatchAssimpBetweenKeys_data() {
    QTest::addColumn<QString>("file");
    for (const char* f : kAnimatedModels) QTest::newRow(f) << f;
}

// At key times, halfway between keys and a quarter of the way, per clip: every joint's
// world transform (position, and orientation * scale) equals Assimp's node hierarchy with
// each channel evaluated on its own keys (assimp_reference.h), within 1e-6 x the model size;
// the deformed mesh (matrix palette, double precision and the cpu-lbs-palette backend)
// equals Assimp-convention skinning within 1e-5 x the size. All weights are kept
// (maxInfluences 16), so the blend is the file's.
void TestImportScene::clipsMatchAssimpBetweenKeys() {
    QFETCH(QString, file);
    import::ImportOptions options;
    options.maxInfluences = core::kMaxInfluences;
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), options, report);
    QVERIFY2(s, report.text().c_str());
    AssimpScene ref(modelPath(file));
    QVERIFY(ref.scene);
    const bool gltf = file.endsWith(".gltf") || file.endsWith(".glb");
    const double size = sizeOf(*s);
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    const std::unique_ptr<core::SkinningBackend> palette = registry.create("cpu-lbs-palette");
    QVERIFY(!s->character || palette->prepare(*s->character, report));
    QCOMPARE(s->clips.size(), size_t(ref.scene->mNumAnimations));
    double worstMid = 0.0, worstKey = 0.0, worstJoint = 0.0;
    for (size_t a = 0; a < s->clips.size(); ++a) {
        const aiAnimation& anim = *ref.scene->mAnimations[a];
        const double start = testref::firstKeyTicks(anim);
        QVERIFY(std::abs(s->report.clips[a].startTicks - start) <= 1e-6 * std::max(1.0, start));
        for (const auto& [ticks, onKey] : sampleTimes(anim)) {
            const double t = (ticks - start) / anim.mTicksPerSecond;
            core::Pose pose;
            core::sample(s->clips[a], t, {false}, pose);
            worstJoint =
                std::max(worstJoint, jointError(*ref.scene, anim, s->clips[a], pose, ticks) / size);
            if (!s->character) continue;
            const std::vector<glm::dvec3> expected =
                testref::skinAt(*ref.scene, &anim, ticks, gltf);
            QCOMPARE(int(expected.size()), s->character->mesh.vertexCount());
            std::vector<glm::dvec3> got;
            core::kLbsPaletteMethod.reference(*s->character, pose, got, nullptr);
            std::vector<glm::vec3> fast(expected.size());
            QVERIFY(palette->skin(pose, fast, {}));
            double error = 0.0;
            for (size_t v = 0; v < got.size(); ++v)
                error = std::max({error, glm::length(got[v] - expected[v]),
                                  glm::length(glm::dvec3(fast[v]) - expected[v])});
            (onKey ? worstKey : worstMid) = std::max(onKey ? worstKey : worstMid, error / size);
            QVERIFY2(error <= 1e-5 * size,
                     qPrintable(QString("clip %1 at %2 s: vertices off by %3 x size")
                                    .arg(a)
                                    .arg(t)
                                    .arg(error / size)));
        }
    }
    qInfo("%s: size %g; vertices off by %.2g x size between keys, %.2g at keys; joints %.2g",
          qPrintable(file), size, worstMid, worstKey, worstJoint);
    QVERIFY2(worstJoint <= 1e-6, qPrintable(QString("joints off by %1 x size").arg(worstJoint)));
}

// FBX armatures carry scale 100 in their bind matrices: the bind pose has it, a joint that
// keeps it has relative scale 1, so the seed-formula backends accept the clip and deform it
// as Assimp does, between keys too.
void TestImportScene::scaledBindWorksOnSeedBackends_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("fbx-animation-with-skeleton") << "FBX/animation_with_skeleton.fbx";
    QTest::newRow("fbx-huesitos") << "FBX/huesitos.fbx";
}

void TestImportScene::scaledBindWorksOnSeedBackends() {
    QFETCH(QString, file);
    import::ImportOptions options;
    options.maxInfluences = core::kMaxInfluences;
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), options, report);
    QVERIFY(s && s->character && !s->clips.empty());
    const core::Character& c = *s->character;
    QVERIFY(c.bindPose.hasScale());
    QVERIFY(s->clips[0].hasScale());
    QVERIFY2(core::acceptsClip(core::kLbsSeedMethod, c, s->clips[0], report),
             report.text().c_str());
    AssimpScene ref(modelPath(file));
    const aiAnimation& anim = *ref.scene->mAnimations[0];
    const double size = modelSize(c);
    for (const auto& [ticks, onKey] : sampleTimes(anim)) {
        core::Pose pose;
        core::sample(s->clips[0], (ticks - testref::firstKeyTicks(anim)) / anim.mTicksPerSecond,
                     {false}, pose);
        const std::vector<glm::dvec3> expected = testref::skinAt(*ref.scene, &anim, ticks, false);
        std::vector<glm::dvec3> got;
        core::referenceSkinLbs(c.mesh, pose, got);
        double error = 0.0;
        for (size_t v = 0; v < got.size(); ++v)
            error = std::max(error, glm::length(got[v] - expected[v]));
        QVERIFY2(error <= 1e-5 * size,
                 qPrintable(QString("%1 x size at tick %2").arg(error / size).arg(ticks)));
    }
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
    const std::vector<glm::dvec3> expected =
        testref::skinAt(*ref.scene, ref.scene->mAnimations[0], 0.0, false);
    QVERIFY(!expected.empty());
    std::vector<glm::dvec3> got;
    core::referenceSkinLbs(s->character->mesh, s->clips[0].key(0), got);
    for (size_t v = 0; v < got.size(); ++v)
        QVERIFY(glm::length(got[v] - expected[v]) < 1e-4 * s->character->mesh.size());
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

// Ticks per second as Assimp gives them per format, the chosen key rate, and the key count:
// the distinct key times of the file (computed here from Assimp's channels), not a grid.
void TestImportScene::clipTimingPerFormat_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("clip");
    QTest::addColumn<double>("ticksPerSecond");
    QTest::addColumn<double>("startTicks");
    QTest::addColumn<double>("seconds");
    QTest::addColumn<float>("rate");
    QTest::newRow("x-4800") << "X/Testwuson.X" << 0 << 4800.0 << 0.0 << 4640 / 4800.0 << 30.0f;
    QTest::newRow("x-bind-single-key") << "X/Testwuson.X" << 2 << 4800.0 << 0.0 << 0.0 << 30.0f;
    QTest::newRow("fbx-file-rate") << "FBX/huesitos.fbx" << 0 << 25.0 << 0.0 << 39 / 25.0 << 25.0f;
    QTest::newRow("gltf-ms") << "glTF2/simple_skin/simple_skin.gltf" << 0 << 1000.0 << 0.0 << 5.5
                             << 24.0f;
    QTest::newRow("collada-late-start")
        << "Collada/box_nested_animation.dae" << 0 << 1000.0 << 41.6666 << 1.625 << 24.0f;
    QTest::newRow("bvh-frame-time")
        << "BVH/01_01.bvh" << 0 << 120.0 << 0.0 << 2751 / 120.0 << 120.0f;
}

void TestImportScene::clipTimingPerFormat() {
    QFETCH(QString, file);
    QFETCH(int, clip);
    QFETCH(double, ticksPerSecond);
    QFETCH(double, startTicks);
    QFETCH(double, seconds);
    QFETCH(float, rate);
    core::Report report;
    const auto s = import::importScene(modelPath(file).toStdString(), {}, report);
    QVERIFY(s);
    const import::ClipReport& c = s->report.clips[size_t(clip)];
    QVERIFY2(std::abs(c.ticksPerSecond - ticksPerSecond) < 1e-5 * ticksPerSecond,
             qPrintable(QString::number(c.ticksPerSecond)));
    QVERIFY(!c.ticksPerSecondGuessed);
    QVERIFY(std::abs(c.startTicks - startTicks) < 1e-3);
    QVERIFY(std::abs(c.durationSeconds - seconds) < 1e-3);
    QCOMPARE(c.keyRate, rate);
    QCOMPARE(s->clips[size_t(clip)].keyRate(), rate);
    QVERIFY(std::abs(s->clips[size_t(clip)].duration(false) - seconds) < 1e-3);
    // Key times: Assimp's, shifted to start at 0, each channel with more than one key.
    AssimpScene ref(modelPath(file));
    const aiAnimation& anim = *ref.scene->mAnimations[clip];
    std::set<double> times{0.0};
    auto add = [&](const auto* keys, unsigned n) {
        for (unsigned k = 0; n > 1 && k < n; ++k)
            times.insert((keys[k].mTime - c.startTicks) / ticksPerSecond);
    };
    for (unsigned ch = 0; ch < anim.mNumChannels; ++ch) {
        add(anim.mChannels[ch]->mPositionKeys, anim.mChannels[ch]->mNumPositionKeys);
        add(anim.mChannels[ch]->mRotationKeys, anim.mChannels[ch]->mNumRotationKeys);
        add(anim.mChannels[ch]->mScalingKeys, anim.mChannels[ch]->mNumScalingKeys);
    }
    const std::vector<double> sorted(times.begin(), times.end());
    const int distinct = int(std::count_if(sorted.begin(), sorted.end(), [&](double t) {
        return t == sorted.front() ||
               t - *(std::lower_bound(sorted.begin(), sorted.end(), t) - 1) > 1e-9;
    }));
    QCOMPARE(c.keyCount, distinct);
    QCOMPARE(s->clips[size_t(clip)].frameCount(), distinct);
    QCOMPARE(c.scaledNodes, 0);
}

QTEST_APPLESS_MAIN(TestImportScene)
#include "tst_import_scene.moc"
