// ui::Session without a display: asynchronous loading (all or nothing), setters that emit
// only on change, the playback clock, key stepping and the deformed mesh.

#include <QSignalSpy>
#include <QtTest>

#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "test_config.h"
#include "ui/session.h"

namespace {

QString data(const char* file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + QLatin1String(file);
}
#if SKIN_HAVE_IMPORT
QString model(const QString& file) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + file;
}
#endif

// Opens the arm with its bend clip and waits for the result.
bool openArm(ui::Session& session) {
    QSignalSpy ok(&session, &ui::Session::loadSucceeded);
    session.openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    return session.waitForIdle() && ok.count() == 1;
}

}  // namespace

class TestSession : public QObject {
    Q_OBJECT
private slots:
    // Validity: a fresh session.
    void emptySession();
    void settersEmitOnlyOnChange();
    void selectionNeedsCharacter();
    // Loading.
    void openCharacterAsync();
    void badMeshKeepsEverything_data();
    void badMeshKeepsEverything();
    void mismatchedAnimationKeepsClips();
    void animationWithoutCharacterFails();
    void openAnimationsAddsAndReplaces();
    void reloadKeepsClipAndTime();
    void textureBesideMesh();
    void newCharacterResetsSelection();
#if SKIN_HAVE_IMPORT
    // Imported files (skinspect_import).
    void importCharacterWithClips();
    void brokenImportKeepsCharacter_data();
    void brokenImportKeepsCharacter();
    void cancelledImportKeepsCharacter();
    void motionAppliedByJointName();
    void hostileImportIsAnError();
    void importedTexture();
#endif
    // Playback.
    void seekShowsKey();
    void stepKeys();
    void playbackFollowsWallClock();
    void interpolationNearest();
    // Deformed mesh.
    void deformedMatchesReference();
    void backendSwitchKeepsPose();
};

void TestSession::emptySession() {
    ui::Session session;
    QVERIFY(!session.hasCharacter());
    QCOMPARE(session.currentClip(), -1);
    QCOMPARE(session.time(), 0.0);
    QVERIFY(session.pose().positions.empty());
    QVERIFY(session.deformedPositions().empty());
    QVERIFY(session.backends().find("cpu-rigid"));
    QCOMPARE(session.backendName(), QStringLiteral("cpu-lbs-seed"));
}

void TestSession::settersEmitOnlyOnChange() {
    ui::Session session;
    QSignalSpy mode(&session, &ui::Session::displayModeChanged);
    session.setDisplayMode(ui::Session::DisplayMode::WeightHeatmap);
    session.setDisplayMode(ui::Session::DisplayMode::WeightHeatmap);
    QCOMPARE(mode.count(), 1);
    QSignalSpy speed(&session, &ui::Session::speedChanged);
    session.setSpeed(-0.5);
    session.setSpeed(-0.5);
    session.setSpeed(std::numeric_limits<double>::quiet_NaN());
    QCOMPARE(speed.count(), 1);
    QCOMPARE(session.speed(), -0.5);
    QSignalSpy looping(&session, &ui::Session::loopingChanged);
    session.setLooping(true);  // already looping
    session.setLooping(false);
    QCOMPARE(looping.count(), 1);
    QSignalSpy skeleton(&session, &ui::Session::skeletonVisibleChanged);
    session.setSkeletonVisible(true);
    QCOMPARE(skeleton.count(), 0);
    QSignalSpy backend(&session, &ui::Session::backendNameChanged);
    session.setBackendName(QStringLiteral("no-such-backend"));
    session.setBackendName(QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(backend.count(), 0);
    session.setBackendName(QStringLiteral("cpu-rigid"));
    QCOMPARE(backend.count(), 1);
    QSignalSpy vsync(&session, &ui::Session::vsyncChanged);
    session.setVsync(false);
    session.setVsync(false);
    QCOMPARE(vsync.count(), 1);
    QSignalSpy interpolation(&session, &ui::Session::interpolationChanged);
    session.setInterpolation(core::Interpolation::Slerp);
    QCOMPARE(interpolation.count(), 0);
}

void TestSession::selectionNeedsCharacter() {
    ui::Session session;
    QSignalSpy joint(&session, &ui::Session::selectedJointChanged);
    session.setSelectedJoint(0);
    session.setSelectedVertex(3);
    QCOMPARE(session.selectedJoint(), -1);
    QCOMPARE(session.selectedVertex(), -1);
    QCOMPARE(joint.count(), 0);
    QVERIFY(openArm(session));
    session.setSelectedJoint(2);
    session.setSelectedJoint(2);
    session.setSelectedJoint(99);  // out of range: clears
    QCOMPARE(session.selectedJoint(), -1);
    QCOMPARE(session.heatmapJoint(), 2);  // the tree's choice stays on the heatmap
}

void TestSession::openCharacterAsync() {
    ui::Session session;
    QSignalSpy loading(&session, &ui::Session::loadingChanged);
    QSignalSpy character(&session, &ui::Session::characterChanged);
    session.openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    QVERIFY(session.isLoading());
    QVERIFY(!session.hasCharacter());  // nothing changes until the worker is done
    QVERIFY(session.waitForIdle());
    QCOMPARE(loading.count(), 2);
    QCOMPARE(character.count(), 1);
    QCOMPARE(session.character()->skeleton.jointCount(), 3);
    QCOMPARE(int(session.clips().size()), 1);
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(session.pose().jointCount(), 3);
    QVERIFY(session.characterPath().endsWith(QStringLiteral("arm.basemesh")));
    QVERIFY(QFileInfo(session.characterPath()).isAbsolute());
}

void TestSession::badMeshKeepsEverything_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");  // part of the reader's message
    QTest::newRow("face-index") << "bad/face_index_out_of_range.basemesh"
                                << "face_index_out_of_range.basemesh:";
    QTest::newRow("not-a-number") << "bad/not_a_number.basemesh"
                                  << "not_a_number.basemesh:";
    QTest::newRow("wrong-magic") << "bad/wrong_magic.basemesh"
                                 << "wrong_magic.basemesh:1";
    QTest::newRow("missing") << "no_such_file.basemesh"
                             << "no_such_file.basemesh";
}

void TestSession::badMeshKeepsEverything() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.2);
    session.setSelectedJoint(1);
    const auto before = session.character();
    const auto clipBefore = session.clips().front().animation;
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    QSignalSpy changed(&session, &ui::Session::characterChanged);
    session.openCharacter(data(file.toUtf8().constData()), {data("arm_bend.animation")});
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.front().at(0).toString().endsWith(file.section('/', -1)));
    QVERIFY2(failed.front().at(1).toString().contains(expected),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(session.character(), before);
    QCOMPARE(session.clips().front().animation, clipBefore);
    QCOMPARE(session.time(), 0.2);
    QCOMPARE(session.selectedJoint(), 1);
}

void TestSession::mismatchedAnimationKeepsClips() {
    ui::Session session;
    QVERIFY(openArm(session));
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    QSignalSpy clips(&session, &ui::Session::clipsChanged);
    // A good clip and a 60-joint one in one request: all or nothing.
    session.openAnimations({data("good/two_frames.animation"), data("bad/sixty_joints.animation")});
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.front().at(0).toString().endsWith(QStringLiteral("sixty_joints.animation")));
    QVERIFY2(failed.front().at(1).toString().contains(QStringLiteral("60")),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(clips.count(), 0);
    QCOMPARE(int(session.clips().size()), 1);
}

void TestSession::animationWithoutCharacterFails() {
    ui::Session session;
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    session.openAnimations({data("arm_bend.animation")});
    QCOMPARE(failed.count(), 1);
    QVERIFY(!session.isLoading());
}

void TestSession::openAnimationsAddsAndReplaces() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.openAnimations({data("good/two_frames.animation")});
    QVERIFY(session.waitForIdle());
    QCOMPARE(int(session.clips().size()), 2);
    QCOMPARE(session.currentClip(), 1);                    // the new clip is shown
    session.openAnimations({data("arm_bend.animation")});  // already loaded: replaced in place
    QVERIFY(session.waitForIdle());
    QCOMPARE(int(session.clips().size()), 2);
    QCOMPARE(session.currentClip(), 0);
}

void TestSession::reloadKeepsClipAndTime() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.12);
    session.setSelectedJoint(2);
    session.setHeatmapJoint(1);
    session.setSelectedVertex(17);
    const auto before = session.character();
    session.reload();
    QVERIFY(session.waitForIdle());
    QVERIFY(session.character() != before);  // read again
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(session.time(), 0.12);
    QCOMPARE(session.selectedJoint(), 2);
    QCOMPARE(session.heatmapJoint(), 1);
    QCOMPARE(session.selectedVertex(), 17);
}

void TestSession::textureBesideMesh() {
    // The shipped layout: mesh/<stem>.basemesh and texture/texture.png.
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("mesh")) &&
            QDir(dir.path()).mkpath(QStringLiteral("texture")));
    for (const char* file : {"arm.basemesh", "arm.skeleton"})
        QVERIFY(
            QFile::copy(data(file), dir.filePath(QStringLiteral("mesh/")) + QLatin1String(file)));
    QImage image(4, 4, QImage::Format_RGB32);
    image.fill(Qt::red);
    QVERIFY(image.save(dir.filePath(QStringLiteral("texture/texture.png"))));
    ui::Session session;
    session.openCharacter(dir.filePath(QStringLiteral("mesh/arm.basemesh")));
    QVERIFY(session.waitForIdle());
    QCOMPARE(session.texturePath(),
             QDir::cleanPath(dir.filePath(QStringLiteral("texture/texture.png"))));
    QCOMPARE(session.texture().size(), QSize(4, 4));
    // No image anywhere: a null texture (the viewport draws its checker).
    session.openCharacter(data("arm.basemesh"));
    QVERIFY(session.waitForIdle());
    QVERIFY(session.texture().isNull());
    QVERIFY(session.texturePath().isEmpty());
}

void TestSession::newCharacterResetsSelection() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setSelectedJoint(2);
    session.setSelectedVertex(100);
    session.setPlaying(true);
    // Whoever hears characterChanged must already see indices valid for the new character.
    int jointSeen = -2;
    connect(&session, &ui::Session::characterChanged, this,
            [&] { jointSeen = session.selectedJoint(); });
    QSignalSpy playing(&session, &ui::Session::playingChanged);
    session.openCharacter(data("good/quad.basemesh"));
    QVERIFY(session.waitForIdle());
    QCOMPARE(jointSeen, -1);
    QCOMPARE(session.selectedVertex(), -1);
    QCOMPARE(session.currentClip(), -1);
    QVERIFY(!session.isPlaying());  // no clip: nothing plays
    QCOMPARE(playing.count(), 1);
    QCOMPARE(session.pose().jointCount(), session.character()->skeleton.jointCount());
}

#if SKIN_HAVE_IMPORT
void TestSession::importCharacterWithClips() {
    ui::Session session;
    QSignalSpy ok(&session, &ui::Session::loadSucceeded);
    QSignalSpy report(&session, &ui::Session::importReportReady);
    session.openCharacter(model("X/Testwuson.X"));
    QVERIFY(session.waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(session.character()->skeleton.jointCount(), 37);
    QStringList names;
    for (const ui::Clip& clip : session.clips())
        names << QString::fromStdString(clip.animation->name());
    QCOMPARE(names, QStringList({"Wuson_Run", "Wuson_Walk", "Wuson_Bind"}));
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(report.count(), 1);
    QVERIFY(!session.lastImportReport().isEmpty());
    QCOMPARE(report.front().at(0).toString(), session.lastImportReport());
    // A reload reads the scene once: its clips are not added twice.
    session.setCurrentClip(1);
    session.reload();
    QVERIFY(session.waitForIdle());
    QCOMPARE(int(session.clips().size()), 3);
    QCOMPARE(session.currentClip(), 1);
    // Seed files read nothing through the importer: no report.
    QVERIFY(openArm(session));
    QVERIFY(session.lastImportReport().isEmpty());
}

void TestSession::brokenImportKeepsCharacter_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("empty-x") << "invalid/empty.x";
    QTest::newRow("malformed-obj") << "invalid/malformed.obj";
    QTest::newRow("empty-smd") << "invalid/empty.smd";
}

void TestSession::brokenImportKeepsCharacter() {
    QFETCH(QString, file);
    ui::Session session;
    QVERIFY(openArm(session));
    const auto before = session.character();
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    QSignalSpy changed(&session, &ui::Session::characterChanged);
    session.openCharacter(model(file));
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.front().at(1).toString().contains(file.section('/', -1)),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(session.character(), before);
    QCOMPARE(int(session.clips().size()), 1);
}

void TestSession::cancelledImportKeepsCharacter() {
    ui::Session session;
    QVERIFY(openArm(session));
    const auto before = session.character();
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    session.openCharacter(model("X/Testwuson.X"));
    session.cancelLoading();  // before the conversion (at worst after it: dropped the same)
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.front().at(1).toString().contains("import cancelled"),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(session.character(), before);
    QCOMPARE(int(session.clips().size()), 1);
    QCOMPARE(session.loadProgress(), -1.0);
}

void TestSession::motionAppliedByJointName() {
    const QString bvh = model("BVH/01_01.bvh");
    ui::Session session;
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    session.openAnimations({bvh});  // no character: refused at once
    QCOMPARE(failed.count(), 1);
    // The arm has none of the BVH's joints: an error, the clips stay.
    QVERIFY(openArm(session));
    session.openAnimations({bvh});
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 2);
    QCOMPARE(int(session.clips().size()), 1);
    // BVH opened as a character (Assimp's stick figure), then applied to it: all match.
    session.openCharacter(bvh);
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 2);
    const int clips = int(session.clips().size());
    QVERIFY(clips >= 1);
    QSignalSpy ok(&session, &ui::Session::loadSucceeded);
    session.openAnimations({bvh});  // the same path: its clips are replaced, not added
    QVERIFY(session.waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(int(session.clips().size()), clips);
    QCOMPARE(session.clips().front().animation->jointCount(),
             session.character()->skeleton.jointCount());
}

// invalid/OutOfMemory.off makes Assimp ask for ~16 GB: the import worker process hits its
// memory limit and the load fails with that message; the character stays.
void TestSession::hostileImportIsAnError() {
    qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);  // not beside the test executable
    ui::Session session;
    QVERIFY(openArm(session));
    const auto before = session.character();
    QSignalSpy failed(&session, &ui::Session::loadFailed);
    session.openCharacter(model("invalid/OutOfMemory.off"));
    QVERIFY(session.waitForIdle());
    QCOMPARE(failed.count(), 1);
    const QString message = failed.front().at(1).toString();
    QVERIFY2(message.contains("the importer ran out of memory (limit ") &&
                 message.contains("reading OutOfMemory.off"),
             qPrintable(message));
    QCOMPARE(session.character(), before);
}

// An imported model's own texture replaces the checker (man.mdl embeds its texels).
void TestSession::importedTexture() {
    qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);
    ui::Session session;
    QSignalSpy ok(&session, &ui::Session::loadSucceeded);
    session.openCharacter(model("MDL/MDL (HL1)/man.mdl"));
    QVERIFY(session.waitForIdle());
    QCOMPARE(ok.count(), 1);
    QVERIFY(!session.texture().isNull());
    QCOMPARE(session.texture().size(), QSize(28, 32));
    QVERIFY2(session.texturePath().contains("Material2.bmp"), qPrintable(session.texturePath()));
}
#endif

void TestSession::seekShowsKey() {
    ui::Session session;
    QVERIFY(openArm(session));
    const core::Animation& clip = *session.clips().front().animation;
    QSignalSpy pose(&session, &ui::Session::poseChanged);
    session.setTime(4.0 / clip.keyRate());
    QCOMPARE(pose.count(), 1);
    QCOMPARE(session.keyInterval().current, 4);
    QCOMPARE(session.keyInterval().ratio, 0.0f);
    QVERIFY(session.pose() == clip.key(4));  // bit for bit: sampling at a key is that key
    session.setTime(4.0 / clip.keyRate());
    QCOMPARE(pose.count(), 1);  // same time: no change
}

void TestSession::stepKeys() {
    ui::Session session;
    QVERIFY(openArm(session));
    const core::Animation& clip = *session.clips().front().animation;
    const int last = clip.frameCount() - 1;
    session.setPlaying(true);
    session.stepKey(1);
    QVERIFY(!session.isPlaying());  // stepping pauses
    QCOMPARE(session.keyInterval().current, 1);
    session.setTime(2.5 / clip.keyRate());
    session.stepKey(-1);  // between keys 2 and 3: back to 2
    QCOMPARE(session.keyInterval().current, 2);
    QCOMPARE(session.keyInterval().ratio, 0.0f);
    session.goToLastKey();
    QCOMPARE(session.keyInterval().current, last);
    session.stepKey(1);  // looping: wraps to the first key
    QCOMPARE(session.keyInterval().current, 0);
    session.setLooping(false);
    session.stepKey(-1);  // once: clamps
    QCOMPARE(session.keyInterval().current, 0);
}

void TestSession::playbackFollowsWallClock() {
    ui::Session session;
    double wall = 10.0;
    session.setWallClock([&wall] { return wall; });
    QVERIFY(openArm(session));
    session.setSpeed(2.0);
    session.setPlaying(true);
    QSignalSpy time(&session, &ui::Session::timeChanged);
    wall += 0.05;
    session.tick();
    QCOMPARE(time.count(), 1);
    QVERIFY(qAbs(session.time() - 0.1) < 1e-9);
    // Frame-rate independent: one tick or many reach the same time.
    for (int i = 0; i < 7; ++i) {
        wall += 0.01;
        session.tick();
    }
    QVERIFY(qAbs(session.time() - 0.24) < 1e-9);
    session.setPlaying(false);
    wall += 1.0;
    session.tick();
    QVERIFY(qAbs(session.time() - 0.24) < 1e-9);
}

void TestSession::interpolationNearest() {
    ui::Session session;
    QVERIFY(openArm(session));
    const core::Animation& clip = *session.clips().front().animation;
    session.setTime(3.6 / clip.keyRate());
    QVERIFY(!(session.pose() == clip.key(3)));
    session.setInterpolation(core::Interpolation::Nearest);
    QVERIFY(session.pose() == clip.key(3));
}

void TestSession::deformedMatchesReference() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.17);
    std::vector<glm::dvec3> reference;
    core::referenceSkinLbs(session.character()->mesh, session.pose(), reference);
    const std::span<const glm::vec3> deformed = session.deformedPositions();
    QCOMPARE(deformed.size(), reference.size());
    for (size_t v = 0; v < deformed.size(); ++v)
        QVERIFY(glm::length(glm::dvec3(deformed[v]) - reference[v]) < 1e-5);
}

void TestSession::backendSwitchKeepsPose() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.21);
    const core::Pose pose = session.pose();
    const double t = session.time();
    QSignalSpy poseSpy(&session, &ui::Session::poseChanged);
    session.setBackendName(QStringLiteral("cpu-rigid"));
    QCOMPARE(session.time(), t);
    QVERIFY(session.pose() == pose);
    QCOMPARE(poseSpy.count(), 0);
}

QTEST_GUILESS_MAIN(TestSession)
#include "tst_session.moc"
