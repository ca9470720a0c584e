// applyAnimation() and the joint mapping: clips of one file driving another file's
// character by joint names (exact, then case- and prefix-insensitive suggestions), and what
// the rebuilt channel clips give: the source's world pose for matched joints at and between
// keys, the bind offset for unmatched ones.
#include <QtTest>

#include "bvh_figure.h"
#include "core/quaternion.h"
#include "core/sampling.h"
#include "import/apply_animation.h"
#include "import/import_scene.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// A lone .md5anim for SimpleCube.md5mesh's joints (root, joint1): joint1 slides along x.
// (Assimp's MD5 parser wants the blank lines between sections.)
const char* kMd5Anim = R"(MD5Version 10
commandline ""

numFrames 3
numJoints 2
frameRate 24
numAnimatedComponents 1

hierarchy {
	"root"	-1 0 0
	"joint1"	0 1 0
}

bounds {
	( -1 -1 -1 ) ( 1 1 1 )
	( -1 -1 -1 ) ( 1 1 1 )
	( -1 -1 -1 ) ( 1 1 1 )
}

baseframe {
	( 0 0 0 ) ( 0 0 0 )
	( 0 1 0 ) ( 0 0 0 )
}

frame 0 {
	0
}

frame 1 {
	0.5
}

frame 2 {
	1
}
)";

std::optional<import::ImportedScene> load(const QString& path) {
    core::Report report;
    return import::importScene(path.toStdString(), {}, report);
}

std::optional<import::ImportedScene> loadBvh(const QTemporaryDir& dir, const QString& name,
                                             const QStringList& joints) {
    if (!bvh_figure::write(dir.filePath(name), joints)) return std::nullopt;
    return load(dir.filePath(name));
}

std::vector<std::string> names(const QStringList& list) {
    std::vector<std::string> out;
    for (const QString& s : list) out.push_back(s.toStdString());
    return out;
}

}  // namespace

class TestApplyAnimation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    // The mapping rules (core::mapJoints), on names alone.
    void suggestionKey_data();
    void suggestionKey();
    void exactThenSuggested();
    void exactNameIsNeverTakenBySuggestion();
    void confirmationThreshold_data();
    void confirmationThreshold();
    // Applied clips.
    void prefixedSourceDrivesCharacter();
    void partialSourceNeedsConfirmation();
    void animationOnlyFileHasNoCharacter();
    void sameSkeletonReproducesClip();
    void unmatchedJointsFollowTheirParent();
    void noMatchingJointIsAnError();
};

void TestApplyAnimation::initTestCase() {
    if (!QFileInfo::exists(modelPath("BVH/01_01.bvh")))
        QSKIP("assimp-testmodels is not installed (" SKIN_ASSIMP_MODELS_DIR
              "); .ci/run installs it");
}

void TestApplyAnimation::suggestionKey_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("key");
    QTest::newRow("plain") << "Hips"
                           << "hips";
    QTest::newRow("upper-case") << "LEFTARM"
                                << "leftarm";
    QTest::newRow("mixamo-namespace") << "mixamorig:Hips"
                                      << "hips";
    QTest::newRow("nested-namespaces") << "scene:rig|Hips"
                                       << "hips";
    QTest::newRow("blender-armature") << "Armature|Spine"
                                      << "spine";
    QTest::newRow("mixamo-underscore") << "mixamorig_LeftArm"
                                       << "leftarm";
    QTest::newRow("biped-sanitised-space") << "Bip01_Spine1"
                                           << "spine1";
    QTest::newRow("biped-001") << "Bip001 Head"
                               << "head";
    QTest::newRow("prefix-alone-kept") << "Bip01"
                                       << "bip01";
    QTest::newRow("trailing-colon-kept") << "ns:"
                                         << "ns:";
    QTest::newRow("prefix-inside-kept") << "LeftBip01"
                                        << "leftbip01";
}

void TestApplyAnimation::suggestionKey() {
    QFETCH(QString, name);
    QFETCH(QString, key);
    QCOMPARE(QString::fromStdString(core::suggestionKey(name.toStdString())), key);
}

void TestApplyAnimation::exactThenSuggested() {
    const auto character = names({"Hips", "spine", "LeftArm", "Tail"});
    const auto source = names({"Hips", "mixamorig:Hips", "SPINE", "Armature|LeftArm", "Extra"});
    const core::JointMapping m = core::mapJoints(character, {true, true, true, false}, source);
    QCOMPARE(m.sourceOf, (std::vector<int>{0, 2, 3, -1}));
    QCOMPARE(m.pairs[0].match, core::JointMatch::Exact);
    QCOMPARE(m.pairs[1].match, core::JointMatch::Suggested);
    QCOMPARE(m.pairs[2].match, core::JointMatch::Suggested);
    QCOMPARE(m.pairs[3].match, core::JointMatch::None);
    QCOMPARE(m.pairs[2].sourceName, std::string("Armature|LeftArm"));
    QCOMPARE(m.unmatchedSource, names({"mixamorig:Hips", "Extra"}));
    QCOMPARE(m.matchedCount, 3);
    QCOMPARE(m.exactCount, 1);
    QCOMPARE(m.animatedCount, 3);  // Tail has no vertex: it does not count
    QCOMPARE(m.matchedAnimatedCount, 3);
    QCOMPARE(m.matchedFraction, 1.0);
    QVERIFY(!m.needsConfirmation);
}

// "Hips" (joint 1) has the source joint by its exact name, even though joint 0 "hips"
// comes first and would suggest it: exact matches are made for every joint before any
// suggestion.
void TestApplyAnimation::exactNameIsNeverTakenBySuggestion() {
    const core::JointMapping m =
        core::mapJoints(names({"hips", "Hips"}), {true, true}, names({"Hips"}));
    QCOMPARE(m.sourceOf, (std::vector<int>{-1, 0}));
    QCOMPARE(m.pairs[1].match, core::JointMatch::Exact);
    QVERIFY(m.unmatchedSource.empty());
}

void TestApplyAnimation::confirmationThreshold_data() {
    QTest::addColumn<QStringList>("source");
    QTest::addColumn<double>("fraction");
    QTest::addColumn<bool>("needsConfirmation");
    // The character: a, b, c, d animated; e, f not (no vertex weighs them).
    QTest::newRow("all") << QStringList{"a", "b", "c", "d"} << 1.0 << false;
    QTest::newRow("exactly-half") << QStringList{"A", "mixamorig:b"} << 0.5 << false;
    QTest::newRow("one-of-four") << QStringList{"a"} << 0.25 << true;
    QTest::newRow("only-unanimated") << QStringList{"e", "f"} << 0.0 << true;
    QTest::newRow("nothing") << QStringList{"x"} << 0.0 << true;
}

void TestApplyAnimation::confirmationThreshold() {
    QFETCH(QStringList, source);
    QFETCH(double, fraction);
    QFETCH(bool, needsConfirmation);
    const core::JointMapping m =
        core::mapJoints(names({"a", "b", "c", "d", "e", "f"}),
                        {true, true, true, true, false, false}, names(source));
    QCOMPARE(m.matchedFraction, fraction);
    QCOMPARE(m.needsConfirmation, needsConfirmation);
}

// A Mixamo-style file ("mixamorig:Hips", ...) on a figure named plainly: every joint is a
// suggestion, and each character joint moves exactly as its source joint, at the keys and
// between them (the clip keeps the source's channels: nothing was resampled).
void TestApplyAnimation::prefixedSourceDrivesCharacter() {
    QTemporaryDir dir;
    const auto figure = loadBvh(dir, "figure.bvh", bvh_figure::kNames);
    const auto motion = loadBvh(dir, "motion.bvh", bvh_figure::prefixed("mixamorig:"));
    QVERIFY(figure && figure->character && motion);
    core::Report report;
    const auto applied = import::applyAnimation(*motion, *figure->character, report, "motion.bvh");
    QVERIFY2(applied, report.text().c_str());
    const core::JointMapping& m = applied->mapping;
    QCOMPARE(m.exactCount, 0);
    // The five named joints. Assimp adds an end-site joint "EndSite_<parent>" per chain:
    // "EndSite_mixamorig:Head" strips to "Head", which "mixamorig:Head" took first, so the
    // figure's "EndSite_Head" stays unmatched (5 of 7 animated joints: no question).
    QCOMPARE(motion->skeleton().jointCount(), 7);
    QCOMPARE(m.matchedCount, 5);
    QCOMPARE(m.animatedCount, 7);
    QVERIFY(!m.needsConfirmation);
    QVERIFY(QString::fromStdString(report.text()).contains("mixamorig:Hips -> Hips"));
    const core::Animation& source = motion->clips[0];
    const core::Animation& clip = applied->clips[0];
    QCOMPARE(clip.frameCount(), source.frameCount());
    const core::SampleOptions once{false, core::Interpolation::Slerp,
                                   core::InterpolationSpace::Local};
    for (double t : {0.0, 0.1, 0.15, 0.2375, 0.3}) {
        core::Pose a, b;
        core::sample(source, t, once, a);
        core::sample(clip, t, once, b);
        for (const core::JointPair& p : m.pairs) {
            if (p.sourceJoint < 0) continue;
            QCOMPARE(b.positions[size_t(p.characterJoint)], a.positions[size_t(p.sourceJoint)]);
            QCOMPARE(b.orientations[size_t(p.characterJoint)],
                     a.orientations[size_t(p.sourceJoint)]);
        }
    }
}

// A file that names only the root and two joints of the figure's five: fewer than half of
// the animated joints match. The mapping says so (the app asks, the CLI wants
// --allow-partial); applied anyway, the unmatched joints hold their bind offsets.
void TestApplyAnimation::partialSourceNeedsConfirmation() {
    QTemporaryDir dir;
    const auto figure = loadBvh(dir, "figure.bvh", bvh_figure::kNames);
    const auto motion = loadBvh(dir, "other.bvh", {"HIPS", "Tail", "Tail2", "Wing", "Wing2"});
    QVERIFY(figure && figure->character && motion);
    const core::JointMapping m = import::mapAnimationJoints(*motion, *figure->character);
    QVERIFY(m.animatedCount >= 5);
    QCOMPARE(m.matchedCount, 1);
    QVERIFY(m.needsConfirmation);
    QVERIFY(m.matchedFraction < 0.5);
    core::Report report;
    const auto applied = import::applyAnimation(motion->skeleton(), motion->clips,
                                                *figure->character, m, report, "other.bvh");
    QVERIFY(applied);
    const core::Skeleton& skeleton = figure->character->skeleton;
    const core::Pose& bind = figure->character->bindPose;
    const int hips = skeleton.findJoint("Hips"), spine = skeleton.findJoint("Spine");
    QVERIFY(hips >= 0 && spine >= 0 && skeleton.parent(spine) == hips);
    for (double t : {0.1, 0.25}) {
        core::Pose p;
        core::sample(applied->clips[0], t, {}, p);
        // Spine keeps its bind transform relative to Hips: the relative rotation of Hips
        // (posed * bind^-1) carries the bind offset along.
        const glm::quat rel =
            p.orientations[size_t(hips)] * glm::conjugate(bind.orientations[size_t(hips)]);
        const glm::vec3 expected =
            p.positions[size_t(hips)] +
            core::applyRotation(rel, bind.positions[size_t(spine)] - bind.positions[size_t(hips)]);
        QVERIFY(glm::length(p.positions[size_t(spine)] - expected) < 1e-4f);
        QVERIFY(std::abs(glm::dot(p.orientations[size_t(spine)],
                                  rel * bind.orientations[size_t(spine)])) > 1.0f - 1e-5f);
    }
}

// A lone .md5anim: Assimp marks the scene incomplete and adds boxes; the import gives
// the animated joints and the clip, no character. Applied to the mesh file's character.
void TestApplyAnimation::animationOnlyFileHasNoCharacter() {
    QTemporaryDir dir;
    QFile f(dir.filePath("walk.md5anim"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(kMd5Anim);
    f.close();
    const auto anim = load(f.fileName());
    QVERIFY(anim);
    QVERIFY(!anim->character);
    QCOMPARE(anim->skeleton().jointCount(), 2);
    QCOMPARE(anim->animationRestPose.jointCount(), 2);
    QCOMPARE(int(anim->clips.size()), 1);
    QCOMPARE(anim->clips[0].frameCount(), 3);
    QCOMPARE(anim->clips[0].keyRate(), 24.0f);

    const auto cube = load(modelPath("MD5/SimpleCube.md5mesh"));
    QVERIFY(cube && cube->character);
    core::Report report;
    const auto applied = import::applyAnimation(*anim, *cube->character, report, "walk.md5anim");
    QVERIFY2(applied, report.text().c_str());
    QCOMPARE(applied->mapping.exactCount, 2);
    QVERIFY(applied->mapping.unmatchedSource.empty());
    QCOMPARE(applied->clips[0].jointCount(), cube->character->skeleton.jointCount());
}

// BVH applied to its own stick figure: every joint matches and the clip is unchanged.
void TestApplyAnimation::sameSkeletonReproducesClip() {
    const auto s = load(modelPath("BVH/01_01.bvh"));
    QVERIFY(s && s->character);
    core::Report report;
    const auto applied = import::applyAnimation(*s, *s->character, report);
    QVERIFY(applied);
    QVERIFY(!report.hasWarnings());
    QCOMPARE(applied->mapping.exactCount, s->character->skeleton.jointCount());
    for (int f : {0, 100, s->clips[0].frameCount() - 1})
        QCOMPARE(applied->clips[0].key(f), s->clips[0].key(f));
}

// A character joint that the animation lacks keeps its bind offset to its parent.
void TestApplyAnimation::unmatchedJointsFollowTheirParent() {
    const auto s = load(modelPath("BVH/01_01.bvh"));
    QVERIFY(s && s->character);
    // The source without "LeftLeg": rebuild the skeleton with that joint renamed.
    core::RawSkeleton raw = s->character->skeleton.toRaw();
    const int leg = s->character->skeleton.findJoint("LeftLeg");
    QVERIFY(leg > 0);
    raw.names[size_t(leg)] = "SomethingElse";
    core::Report report;
    const std::optional<core::Skeleton> renamed = core::buildSkeleton(raw, report);
    QVERIFY(renamed);
    const auto applied = import::applyAnimation(*renamed, s->clips, *s->character, report);
    QVERIFY(applied);
    QCOMPARE(applied->mapping.sourceOf[size_t(leg)], -1);
    QCOMPARE(applied->mapping.matchedCount, s->character->skeleton.jointCount() - 1);
    QCOMPARE(applied->mapping.unmatchedSource, std::vector<std::string>{"SomethingElse"});
    QVERIFY(report.hasWarnings());
    const core::Pose& bind = s->character->bindPose;
    const int parent = s->character->skeleton.parent(leg);
    for (int f : {0, 500}) {
        const core::Pose& p = applied->clips[0].key(f);
        const glm::quat rel =
            p.orientations[size_t(parent)] * glm::conjugate(bind.orientations[size_t(parent)]);
        const glm::vec3 expected =
            p.positions[size_t(parent)] +
            core::applyRotation(rel, bind.positions[size_t(leg)] - bind.positions[size_t(parent)]);
        QVERIFY(glm::length(p.positions[size_t(leg)] - expected) < 1e-4f);
        const int foot = s->character->skeleton.findJoint("LeftFoot");  // matched again below
        QCOMPARE(p.positions[size_t(foot)], s->clips[0].key(f).positions[size_t(foot)]);
    }
}

void TestApplyAnimation::noMatchingJointIsAnError() {
    const auto bvh = load(modelPath("BVH/01_01.bvh"));
    const auto gltf = load(modelPath("glTF2/simple_skin/simple_skin.gltf"));
    QVERIFY(bvh && gltf && gltf->character);
    core::Report report;
    QVERIFY(!import::applyAnimation(*bvh, *gltf->character, report, "01_01.bvh"));
    QVERIFY(QString::fromStdString(report.firstError()).contains("no joint name"));
}

QTEST_APPLESS_MAIN(TestApplyAnimation)
#include "tst_apply_animation.moc"
