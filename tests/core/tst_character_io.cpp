// writeSeedCharacter / clipFileStem: a character and its clips written as seed files read
// back identical.

#include <QtTest>

#include <QTemporaryDir>

#include "core/io/animation_io.h"
#include "core/io/character_io.h"
#include "test_fixtures.h"

using namespace core;

class TestCharacterIo : public QObject {
    Q_OBJECT
private slots:
    void clipFileStem_data();
    void clipFileStem();
    void writesMeshSkeletonAndClips();
};

void TestCharacterIo::clipFileStem_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("stem");
    QTest::newRow("plain") << "walk"
                           << "walk";
    QTest::newRow("blender-action") << "Armature|ArmatureAction"
                                    << "Armature_ArmatureAction";
    QTest::newRow("path-separators") << "a/b\\c"
                                     << "a_b_c";
    QTest::newRow("spaces") << "Take 001"
                            << "Take_001";
    QTest::newRow("empty") << ""
                           << "clip";
    QTest::newRow("dot-dot") << ".."
                             << "clip";
}

void TestCharacterIo::clipFileStem() {
    QFETCH(QString, name);
    QFETCH(QString, stem);
    QCOMPARE(QString::fromStdString(io::clipFileStem(name.toStdString())), stem);
}

void TestCharacterIo::writesMeshSkeletonAndClips() {
    const Character arm = fixtures::loadArm();
    Report report;
    std::vector<Animation> clips;
    for (const char* name : {"arm_bend.animation", "arm_bind.animation"}) {
        auto clip = io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/" + name, 3, report);
        QVERIFY2(clip, report.text().c_str());
        clips.push_back(std::move(*clip));
    }
    // Two clips of the same name get distinct files.
    RawAnimation again = clips[0].toRaw();
    std::optional<Animation> duplicate = buildAnimation(std::move(again), report);
    clips.push_back(std::move(*duplicate));

    QTemporaryDir dir;
    const std::filesystem::path mesh = dir.filePath("out.basemesh").toStdString();
    std::vector<std::filesystem::path> written;
    QVERIFY2(io::writeSeedCharacter(mesh, arm, clips, report, &written), report.text().c_str());
    QCOMPARE(written.size(), size_t(5));
    QCOMPARE(QString::fromStdString(written[4].filename().string()),
             QString("arm_bend_2.animation"));

    std::optional<Character> back = loadCharacter(mesh, report);
    QVERIFY2(back, report.text().c_str());
    QVERIFY(back->bindPoseSource == BindPoseSource::SkeletonFile);
    QVERIFY(back->bindPose == arm.bindPose);
    QCOMPARE(back->mesh.vertexCount(), arm.mesh.vertexCount());
    QVERIFY(std::equal(back->mesh.influences().begin(), back->mesh.influences().end(),
                       arm.mesh.influences().begin()));
    auto bend = io::readAnimationFile(written[2], 3, report);
    QVERIFY(bend);
    QCOMPARE(bend->frameCount(), clips[0].frameCount());
    for (int f = 0; f < bend->frameCount(); ++f) QVERIFY(bend->key(f) == clips[0].key(f));
}

QTEST_APPLESS_MAIN(TestCharacterIo)
#include "tst_character_io.moc"
