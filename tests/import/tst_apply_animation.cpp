// applyAnimation(): clips of one file driving another file's character by joint names.
#include <QtTest>

#include "core/quaternion.h"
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

}  // namespace

class TestApplyAnimation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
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
    QCOMPARE(int(applied->matchedJoints.size()), 2);
    QVERIFY(applied->unmatchedCharacterJoints.empty());
    QVERIFY(applied->unmatchedSourceJoints.empty());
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
    QCOMPARE(int(applied->matchedJoints.size()), s->character->skeleton.jointCount());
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
    QCOMPARE(applied->unmatchedCharacterJoints, std::vector<std::string>{"LeftLeg"});
    QCOMPARE(applied->unmatchedSourceJoints, std::vector<std::string>{"SomethingElse"});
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
