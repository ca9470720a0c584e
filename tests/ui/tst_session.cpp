// ui::Session without a display: the editor state over its Document (reset for a new
// character, kept on a failed load and across a reload), setters that emit only on change,
// the playback clock, key stepping and the deformed mesh. The loading itself: tst_document.

#include <QSignalSpy>
#include <QtTest>

#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "test_config.h"
#include "ui/document_files.h"
#include "ui/session.h"

namespace {

bool openArm(ui::Session& session) {
    return openArm(*session.document());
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
    void failedLoadKeepsEditorState();
    void openAnimationsAddsAndReplaces();
    void reloadKeepsClipAndTime();
    void newCharacterResetsSelection();
#if SKIN_HAVE_IMPORT
    // Imported files (skinspect_import).
    void importCharacterWithClips();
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
    QVERIFY(!session.document()->hasCharacter());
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
    ui::ViewportState& view = *session.viewportState();
    QSignalSpy vsync(&view, &ui::ViewportState::vsyncChanged);
    view.setVsync(false);
    view.setVsync(false);
    QCOMPARE(vsync.count(), 1);
    QSignalSpy samples(&view, &ui::ViewportState::antialiasingChanged);
    view.setAntialiasing(-5);  // any negative: automatic, the default
    QCOMPARE(samples.count(), 0);
    view.setAntialiasing(1);  // one sample is no antialiasing
    QCOMPARE(view.antialiasing(), 0);
    view.setAntialiasing(0);
    QCOMPARE(samples.count(), 1);
    QSignalSpy stats(&view, &ui::ViewportState::frameStatsChanged);
    render::FrameStats measured;
    measured.fps = 60.0;
    view.setFrameStats(measured);
    view.setFrameStats(measured);
    QCOMPARE(stats.count(), 1);
    QSignalSpy renderer(&view, &ui::ViewportState::rendererInfoChanged);
    view.setRendererInfo(QStringLiteral("llvmpipe (OpenGL 4.5)"));
    view.setRendererInfo(QStringLiteral("llvmpipe (OpenGL 4.5)"));
    QCOMPARE(renderer.count(), 1);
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
    QSignalSpy loading(session.document(), &ui::Document::loadingChanged);
    QSignalSpy character(&session, &ui::Session::characterChanged);
    session.document()->openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    QVERIFY(session.document()->isLoading());
    QVERIFY(!session.document()->hasCharacter());  // nothing changes until the worker is done
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(loading.count(), 2);
    QCOMPARE(character.count(), 1);
    QCOMPARE(session.document()->character()->skeleton.jointCount(), 3);
    QCOMPARE(int(session.document()->clips().size()), 1);
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(session.pose().jointCount(), 3);
    QVERIFY(session.document()->characterPath().endsWith(QStringLiteral("arm.basemesh")));
    QVERIFY(QFileInfo(session.document()->characterPath()).isAbsolute());
}

// The document keeps its content on a failed load (tst_document); the editor keeps its state.
void TestSession::failedLoadKeepsEditorState() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.2);
    session.setSelectedJoint(1);
    session.setJointEdit(2, glm::vec3(0.0f, 0.0f, 30.0f));
    QSignalSpy failed(session.document(), &ui::Document::loadFailed);
    QSignalSpy changed(&session, &ui::Session::characterChanged);
    QSignalSpy selection(&session, &ui::Session::selectedJointChanged);
    session.document()->openCharacter(data("bad/not_a_number.basemesh"),
                                      {data("arm_bend.animation")});
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(failed.count(), 1);
    QCOMPARE(changed.count(), 0);
    QCOMPARE(selection.count(), 0);
    QCOMPARE(session.time(), 0.2);
    QCOMPARE(session.selectedJoint(), 1);
    QCOMPARE(session.jointEdit(2), glm::vec3(0.0f, 0.0f, 30.0f));
}

void TestSession::openAnimationsAddsAndReplaces() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.document()->openAnimations({data("good/two_frames.animation")});
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(int(session.document()->clips().size()), 2);
    QCOMPARE(session.currentClip(), 1);  // the new clip is shown
    session.document()->openAnimations(
        {data("arm_bend.animation")});  // already loaded: replaced in place
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(int(session.document()->clips().size()), 2);
    QCOMPARE(session.currentClip(), 0);
}

void TestSession::reloadKeepsClipAndTime() {
    ui::Session session;
    QVERIFY(openArm(session));
    session.setTime(0.12);
    session.setSelectedJoint(2);
    session.setHeatmapJoint(1);
    session.setSelectedVertex(17);
    session.setJointEdit(1, glm::vec3(10.0f, 0.0f, 0.0f));
    const auto before = session.document()->character();
    session.reload();
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(session.document()->character() != before);  // read again
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(session.time(), 0.12);
    QCOMPARE(session.selectedJoint(), 2);
    QCOMPARE(session.heatmapJoint(), 1);
    QCOMPARE(session.selectedVertex(), 17);
    QCOMPARE(session.jointEdit(1), glm::vec3(10.0f, 0.0f, 0.0f));  // same skeleton: kept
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
    session.document()->openCharacter(data("good/quad.basemesh"));
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(jointSeen, -1);
    QCOMPARE(session.selectedVertex(), -1);
    QCOMPARE(session.currentClip(), -1);
    QVERIFY(!session.isPlaying());  // no clip: nothing plays
    QCOMPARE(playing.count(), 1);
    QCOMPARE(session.pose().jointCount(), session.document()->character()->skeleton.jointCount());
}

#if SKIN_HAVE_IMPORT
void TestSession::importCharacterWithClips() {
    ui::Session session;
    QSignalSpy ok(session.document(), &ui::Document::loadSucceeded);
    QSignalSpy report(session.document(), &ui::Document::importReportReady);
    session.document()->openCharacter(model("X/Testwuson.X"));
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(session.document()->character()->skeleton.jointCount(), 37);
    QStringList names;
    for (const ui::Clip& clip : session.document()->clips())
        names << QString::fromStdString(clip.animation->name());
    QCOMPARE(names, QStringList({"Wuson_Run", "Wuson_Walk", "Wuson_Bind"}));
    QCOMPARE(session.currentClip(), 0);
    QCOMPARE(report.count(), 1);
    QVERIFY(!session.document()->lastImportReport().isEmpty());
    QCOMPARE(report.front().at(0).toString(), session.document()->lastImportReport());
    // A reload reads the scene once: its clips are not added twice.
    session.setCurrentClip(1);
    session.reload();
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(int(session.document()->clips().size()), 3);
    QCOMPARE(session.currentClip(), 1);
    // Seed files read nothing through the importer: no report.
    QVERIFY(openArm(session));
    QVERIFY(session.document()->lastImportReport().isEmpty());
}

#endif

void TestSession::seekShowsKey() {
    ui::Session session;
    QVERIFY(openArm(session));
    const core::Animation& clip = *session.document()->clips().front().animation;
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
    const core::Animation& clip = *session.document()->clips().front().animation;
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
    const core::Animation& clip = *session.document()->clips().front().animation;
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
    core::referenceSkinLbs(session.document()->character()->mesh, session.pose(), reference);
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
