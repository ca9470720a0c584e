// Character assembly and loading: skeleton beside the mesh, flat fallback, joint-range and
// animation-fit errors, bind residual.

#include <QtTest>

#include <QTemporaryDir>
#include <filesystem>
#include <fstream>

#include "core/animation.h"
#include "core/io/animation_io.h"
#include "core/skinning/method_module.h"
#include "test_fixtures.h"

using namespace core;

class TestCharacter : public QObject {
    Q_OBJECT
private slots:
    void skeletonPathIsBesideMesh();
    void loadsSkeletonBesideMesh();
    void flatWithoutSkeleton();
    void meshJointOutsideSkeletonIsAnError();
    void bindPoseOfWrongSizeIsAnError();
    void animationJointCountMustMatch();
    void bindResidualMeasuresDisagreement();
    void messagesNameTheFile();
};

void TestCharacter::skeletonPathIsBesideMesh() {
    QCOMPARE(QString::fromStdString(skeletonPathFor("data/mesh/body.basemesh").string()),
             QString("data/mesh/body.skeleton"));
}

void TestCharacter::loadsSkeletonBesideMesh() {
    const Character arm = fixtures::loadArm();
    QCOMPARE(QString::fromStdString(arm.name), QString("arm"));
    QCOMPARE(arm.skeleton.jointCount(), 3);
    QVERIFY(!arm.skeleton.isFlat());
    QCOMPARE(QString::fromStdString(arm.skeleton.name(1)), QString("elbow"));
    QCOMPARE(arm.skeleton.parent(2), 1);
    QVERIFY(arm.bindPoseSource == BindPoseSource::SkeletonFile);
    QCOMPARE(arm.mesh.vertexCount(), 106);
    QVERIFY(bindResidual(arm) < 1e-6f);
}

void TestCharacter::flatWithoutSkeleton() {
    const Character flat = fixtures::loadArm("arm_flat.basemesh");
    QVERIFY(flat.skeleton.isFlat());
    QCOMPARE(flat.skeleton.jointCount(), 3);
    QCOMPARE(QString::fromStdString(flat.skeleton.name(2)), QString("joint_2"));
    QCOMPARE(flat.skeleton.parent(2), -1);
}

void TestCharacter::meshJointOutsideSkeletonIsAnError() {
    std::mt19937 rng(5);
    Report report;
    std::optional<Character> c = buildCharacter(
        "small", flatSkeleton(2), fixtures::randomMesh(rng, 10, 6, 2), std::nullopt, report);
    QVERIFY(!c);
    QVERIFY2(report.firstError().find("skeleton has 2 joints") != std::string::npos,
             report.text().c_str());
}

void TestCharacter::bindPoseOfWrongSizeIsAnError() {
    std::mt19937 rng(6);
    Report report;
    std::optional<Character> c =
        buildCharacter("c", flatSkeleton(4), fixtures::randomMesh(rng, 10, 4, 2), Pose(3), report);
    QVERIFY(!c);
    QVERIFY(report.firstError().find("bind pose has 3 joints") != std::string::npos);
}

void TestCharacter::animationJointCountMustMatch() {
    const Character arm = fixtures::loadArm();
    RawAnimation raw;
    raw.name = "wrong";
    raw.keys.push_back(Pose(5));
    Report report;
    std::optional<Animation> anim = buildAnimation(raw, report);
    QVERIFY(anim);
    QVERIFY(!checkAnimationFits(arm, *anim, "wrong.animation", report));
    QCOMPARE(QString::fromStdString(report.firstError()),
             QString("wrong.animation: animation 'wrong' has 5 joints per frame, the character "
                     "'arm' has 3"));
    Report ok;
    auto bend =
        io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation", 3, ok);
    QVERIFY(bend && checkAnimationFits(arm, *bend, "arm_bend.animation", ok));
}

void TestCharacter::bindResidualMeasuresDisagreement() {
    // Moving one joint of the bind pose by 1 cm moves the fully weighted vertices by 1 cm.
    Character arm = fixtures::loadArm();
    arm.bindPose.positions[0] += glm::vec3(0.01f, 0, 0);
    QVERIFY(std::abs(bindResidual(arm) - 0.01f) < 1e-5f);
}

void TestCharacter::messagesNameTheFile() {
    // A skeleton without bind transforms (fitted from the mesh) with a joint no vertex
    // weighs: the fit's warning is labelled with the mesh file, not the character's name.
    QTemporaryDir dir;
    const std::filesystem::path mesh = dir.filePath("lonely.basemesh").toStdString();
    std::filesystem::copy_file(std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh", mesh);
    std::ofstream(dir.filePath("lonely.skeleton").toStdString())
        << "shoulder -1\nelbow 0\nwrist 1\nfinger 2\n";
    Report report;
    std::optional<Character> c = loadCharacter(mesh, report);
    QVERIFY2(c, report.text().c_str());
    QCOMPARE(QString::fromStdString(c->file), QString("lonely.basemesh"));
    QCOMPARE(int(report.items().size()), 1);
    QCOMPARE(QString::fromStdString(report.items()[0].text()),
             QString("lonely.basemesh: warning: 1 joints influence no vertex: their bind "
                     "transform is unknown (placed at their parent, unrotated)"));
    // A backend's precondition names the file too.
    c->bindPose = Pose(2);
    Report refused;
    QVERIFY(!bindPoseFitsSkeleton(*c, "cpu-lbs-palette", refused));
    QCOMPARE(QString::fromStdString(refused.firstError()),
             QString("lonely.basemesh: cpu-lbs-palette: the bind pose has 2 joints, the "
                     "skeleton 4"));
    // Made in code: labelled with the name.
    c->file.clear();
    Report named;
    QVERIFY(!bindPoseFitsSkeleton(*c, "cpu-lbs-palette", named));
    QVERIFY(named.firstError().rfind("lonely: ", 0) == 0);
}

QTEST_APPLESS_MAIN(TestCharacter)
#include "tst_character.moc"
