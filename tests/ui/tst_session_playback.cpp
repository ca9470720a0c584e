// ui::Session's sampling choices without a display: the interpolation space (local joint
// channels vs world poses) and blending a second clip, by weight and by a crossfade on the
// wall clock. Expected poses come from core::sample() / core::blendPoses() on the clips
// themselves, never from the Session.

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "core/sampling.h"
#include "scaled_gltf.h"
#include "test_config.h"
#include "ui/docks/timeline_dock.h"
#include "ui/session.h"

namespace {

QString shipped(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}

// The shipped body with walk and wave, on a fake wall clock.
bool openBody(ui::Session& session) {
    QSignalSpy ok(session.document(), &ui::Document::loadSucceeded);
    session.document()->openCharacter(
        shipped("mesh/body.basemesh"),
        {shipped("anim/walk.animation"), shipped("anim/wave.animation")});
    return session.document()->waitForIdle() && ok.count() == 1 &&
           session.document()->clips().size() == 2;
}

core::Pose sampled(const core::Animation& clip, double t, core::InterpolationSpace space) {
    core::Pose pose;
    core::sample(clip, t, {true, core::Interpolation::Slerp, space}, pose);
    return pose;
}

}  // namespace

class TestSessionPlayback : public QObject {
    Q_OBJECT
private slots:
    void sliderStepsFitAnInt();
    void interpolationSpace();
    void blendByWeight();
    void blendEndsWithTheClipList();
    void crossfadeFollowsTheWallClock();
    void oneClockWhenFrameDriven();
    void clipNamesStayUniqueAcrossRequests();
#if SKIN_HAVE_IMPORT
    void seedBackendFallsBackOnAScaledClip();
#endif
};

// The Timeline's slider: 100 steps per key (10 keys over 0.4 s at 25 keys/s looping: 1000
// steps), and for a clip whose key count times 100 would overflow an int (a file of 22
// million keys, or 1e6 s at 240 keys/s), at most 2^30 steps over the same duration.
void TestSessionPlayback::sliderStepsFitAnInt() {
    using Scale = ui::TimelineDock::SliderScale;
    const Scale arm = ui::TimelineDock::sliderScale(0.4, 25.0f);
    QCOMPARE(arm.steps, 1000);
    QCOMPARE(arm.stepsPerSecond, 2500.0);
    QCOMPARE(arm.stepsPerKey, 100.0);
    const Scale huge = ui::TimelineDock::sliderScale(1e6, 240.0f);
    QCOMPARE(huge.steps, 1 << 30);
    QCOMPARE(huge.stepsPerSecond, double(1 << 30) / 1e6);
    QVERIFY(std::abs(huge.stepsPerKey - double(1 << 30) / 2.4e8) < 1e-12);
    const Scale endless = ui::TimelineDock::sliderScale(1e300, 25.0f);
    QCOMPARE(endless.steps, 1 << 30);
    QVERIFY(endless.stepsPerSecond > 0.0);
    for (double duration : {0.0, -1.0, std::nan(""), double(INFINITY)}) {
        const Scale none = ui::TimelineDock::sliderScale(duration, 25.0f);
        QCOMPARE(none.steps, 0);
        QCOMPARE(none.stepsPerSecond, 0.0);
    }
}

// A viewport that draws every frame drives the clock: the Session's own timer must not tick
// as well (it did at 66 Hz on top of the frames: the pose and every dock updated twice per
// frame), except when frames stop coming (a hidden viewport), so playback never freezes.
void TestSessionPlayback::oneClockWhenFrameDriven() {
    ui::Session session;
    QVERIFY(openBody(session));
    double wall = 10.0;
    session.setWallClock([&wall] { return wall; });
    session.setFrameDriven(true);
    session.setPlaying(true);
    const int before = session.tickCount();
    // 20 frames of 16 ms, each ticking once, with the event loop running between them.
    for (int frame = 0; frame < 20; ++frame) {
        wall += 0.016;
        session.tick();
        QTest::qWait(16);
    }
    QCOMPARE(session.tickCount() - before, 20);
    QVERIFY(std::abs(session.time() - 20 * 0.016) < 1e-9);
    // The viewport stops drawing: within a stall period the timer takes over.
    wall += 0.5;
    QTRY_VERIFY_WITH_TIMEOUT(session.tickCount() - before > 20, 2000);
    QVERIFY(session.stallTickCount() >= 1);
    QVERIFY(std::abs(session.time() - (20 * 0.016 + 0.5)) < 1e-9);
    // Not driven: the timer ticks by itself.
    session.setFrameDriven(false);
    const int undriven = session.tickCount();
    wall += 0.1;
    QTRY_VERIFY_WITH_TIMEOUT(session.tickCount() > undriven, 2000);
}

void TestSessionPlayback::interpolationSpace() {
    ui::Session session;
    QVERIFY(openBody(session));
    const core::Animation& walk = *session.document()->clips()[0].animation;
    QCOMPARE(session.interpolationSpace(), core::InterpolationSpace::Local);
    const double mid = 10.5 / walk.keyRate();
    session.setTime(mid);
    QVERIFY(session.pose() == sampled(walk, mid, core::InterpolationSpace::Local));
    QSignalSpy changed(&session, &ui::Session::interpolationSpaceChanged);
    session.setInterpolationSpace(core::InterpolationSpace::World);
    session.setInterpolationSpace(core::InterpolationSpace::World);
    QCOMPARE(changed.count(), 1);
    QVERIFY(session.pose() == sampled(walk, mid, core::InterpolationSpace::World));
    QVERIFY(!(session.pose() == sampled(walk, mid, core::InterpolationSpace::Local)));
    session.setTime(10.0 / walk.keyRate());  // at a key both spaces agree
    QVERIFY(session.pose() ==
            sampled(walk, 10.0 / walk.keyRate(), core::InterpolationSpace::Local));
}

void TestSessionPlayback::blendByWeight() {
    ui::Session session;
    QVERIFY(openBody(session));
    const core::Animation& walk = *session.document()->clips()[0].animation;
    const core::Animation& wave = *session.document()->clips()[1].animation;
    const core::Skeleton& s = session.document()->character()->skeleton;
    session.setTime(0.73);
    QSignalSpy blend(&session, &ui::Session::blendChanged);
    session.setBlendClip(0);  // the current clip itself: no blend
    QCOMPARE(session.blendClip(), -1);
    QCOMPARE(blend.count(), 0);
    session.setBlendClip(1);
    QCOMPARE(blend.count(), 1);
    QVERIFY(session.pose() == sampled(walk, 0.73, core::InterpolationSpace::Local));  // weight 0
    session.setBlendWeight(1.0);
    QVERIFY(session.pose() == sampled(wave, 0.73, core::InterpolationSpace::Local));
    session.setBlendWeight(0.4);
    core::Pose expected;
    core::blendPoses(s.parents(), s.topologicalOrder(),
                     sampled(walk, 0.73, core::InterpolationSpace::Local),
                     sampled(wave, 0.73, core::InterpolationSpace::Local), 0.4f, expected);
    QVERIFY(session.pose() == expected);
    session.setBlendWeight(7.0);  // clamped
    QCOMPARE(session.blendWeight(), 1.0);
    session.setBlendClip(-1);
    QVERIFY(session.pose() == sampled(walk, 0.73, core::InterpolationSpace::Local));
}

void TestSessionPlayback::blendEndsWithTheClipList() {
    ui::Session session;
    QVERIFY(openBody(session));
    session.setBlendClip(1);
    session.setBlendWeight(0.5);
    session.setCurrentClip(1);  // blending a clip with itself means nothing
    QCOMPARE(session.blendClip(), -1);
    session.setBlendClip(0);
    QSignalSpy blend(&session, &ui::Session::blendChanged);
    session.document()->openAnimations({shipped("anim/jump.animation")});  // indices may move
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(session.blendClip(), -1);
    QVERIFY(blend.count() >= 1);
}

void TestSessionPlayback::crossfadeFollowsTheWallClock() {
    ui::Session session;
    double wall = 5.0;
    session.setWallClock([&wall] { return wall; });
    QVERIFY(openBody(session));
    const core::Animation& wave = *session.document()->clips()[1].animation;
    session.setTime(0.5);
    session.crossfadeTo(1, 2.0);
    QVERIFY(session.isCrossfading());
    QCOMPARE(session.blendWeight(), 0.0);
    wall += 0.5;
    session.tick();
    QVERIFY(qAbs(session.blendWeight() - 0.25) < 1e-9);
    QCOMPARE(session.currentClip(), 0);
    wall += 1.6;  // past the end: the target is now the clip, at the same time
    session.tick();
    QVERIFY(!session.isCrossfading());
    QCOMPARE(session.currentClip(), 1);
    QCOMPARE(session.blendClip(), -1);
    QCOMPARE(session.time(), 0.5);
    QVERIFY(session.pose() == sampled(wave, 0.5, core::InterpolationSpace::Local));
}

void TestSessionPlayback::clipNamesStayUniqueAcrossRequests() {
    ui::Session session;
    QVERIFY(openBody(session));
    QTemporaryDir dir;
    const QString copy = dir.filePath(QStringLiteral("walk.animation"));  // another walk
    QVERIFY(QFile::copy(shipped("anim/walk.animation"), copy));
    session.document()->openAnimations({copy});
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(session.document()->clips().size(), size_t(3));
    QCOMPARE(session.document()->clips()[0].animation->name(), std::string("walk"));
    QCOMPARE(session.document()->clips()[2].animation->name(), std::string("walk (2)"));
    session.document()->openAnimations({copy});  // read again: replaces itself, keeps its name
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(session.document()->clips().size(), size_t(3));
    QCOMPARE(session.document()->clips()[2].animation->name(), std::string("walk (2)"));
}

#if SKIN_HAVE_IMPORT
// The seed formula assumes rigid joints: on a clip that scales one, the Session moves to the
// matrix palette of the same device and says which joint; choosing the seed backend again
// is refused the same way; a backend that takes scale clears the notice.
void TestSessionPlayback::seedBackendFallsBackOnAScaledClip() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("grow.gltf"));
    QVERIFY(scaled_gltf::writeFile(file, scaled_gltf::scaledTriangleGltf()));
    ui::Session session;
    session.setBackendName(QStringLiteral("gpu-lbs-seed"));
    QSignalSpy notice(&session, &ui::Session::backendNoticeChanged);
    QSignalSpy ok(session.document(), &ui::Document::loadSucceeded);
    session.document()->openCharacter(file);
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(ok.count(), 1);
    QVERIFY(session.currentAnimation() && session.currentAnimation()->hasScale());
    QCOMPARE(session.backendName(), QStringLiteral("gpu-lbs-palette"));
    QCOMPARE(notice.count(), 1);
    QVERIFY2(session.backendNotice().contains("'bone'") &&
                 session.backendNotice().contains("gpu-lbs-palette"),
             qPrintable(session.backendNotice()));
    session.setBackendName(QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(session.backendName(), QStringLiteral("cpu-lbs-palette"));
    QVERIFY(session.backendNotice().contains("cpu-lbs-palette"));
    session.setBackendName(QStringLiteral("cpu-dqs"));
    QCOMPARE(session.backendName(), QStringLiteral("cpu-dqs"));
    QVERIFY(session.backendNotice().isEmpty());
    // The deformed mesh follows the scale: at 0.5 s the bone is scaled by 1.5, so the vertex
    // (1, 0, 0) is at (1.5, 0, 0).
    session.setTime(0.5);
    QVERIFY(glm::length(session.deformedPositions()[0] - glm::vec3(1.5f, 0.0f, 0.0f)) < 1e-5f);
}
#endif

QTEST_GUILESS_MAIN(TestSessionPlayback)
#include "tst_session_playback.moc"
