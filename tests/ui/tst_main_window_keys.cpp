// The timeline in the real window, on the shipped body:
// - its key row (a one-row dope sheet): selecting a joint shows its keys in the current
//   clip, one per key of the file; clicking a key pauses and goes to that key's time; with
//   no joint selected it is empty;
// - one clock: while playing, the clock ticks once per frame the viewport draws (the
//   Session's own timer also ticked, at 66 Hz, and every tick re-posed the character and
//   refreshed the docks).

#include <QApplication>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include "core/sampling.h"
#include "test_config.h"
#include "ui/body_window.h"
#include "ui/docks/timeline_dock.h"
#include "ui/internal/key_track.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

constexpr int kUpperArm = 13;  // upperarm_l in body.skeleton: it swings in the walk

}  // namespace

class TestMainWindowKeys : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void selectedJointsKeysAreShownAndClickable();
    void oneClockTickPerFrame();

private:
    QTemporaryDir m_settingsDir;
};

void TestMainWindowKeys::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_keys"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindowKeys::selectedJointsKeysAreShownAndClickable() {
    ui::MainWindow window;
    QVERIFY(showBodyWalking(window));
    ui::Session& session = *window.session();
    session.setPlaying(true);
    auto* track = window.findChild<ui::TimelineDock*>()->keyTrack();
    QVERIFY(track && track->isVisible());
    QVERIFY(track->keys().empty());  // no joint selected yet
    QVERIFY(track->toolTip().contains(QLatin1String("Select a joint")));

    session.setSelectedJoint(kUpperArm);
    const core::Animation& walk = *session.currentAnimation();
    QCOMPARE(static_cast<int>(track->keys().size()), walk.frameCount());
    for (int k = 0; k < walk.frameCount(); ++k)
        QCOMPARE(track->keys()[static_cast<size_t>(k)].time, walk.keyTime(k));
    // The arm swings: its keys move it (the world pose of the file differs between keys).
    int moving = 0;
    for (const core::JointKey& key : track->keys()) moving += key.changes ? 1 : 0;
    QVERIFY2(moving > walk.frameCount() / 2, qPrintable(QString::number(moving)));
    QVERIFY(track->toolTip().contains(QLatin1String("upperarm_l")));

    // Key positions follow the slider: later keys sit further right, inside the track.
    const int first = track->xForTime(walk.keyTime(0));
    const int last = track->xForTime(walk.keyTime(walk.frameCount() - 1));
    QVERIFY(first >= 0 && last < track->width() && last - first > track->width() / 2);

    // A click on key 7 pauses and goes to its time exactly.
    const int key = 7;
    QTest::mouseClick(track, Qt::LeftButton, {},
                      QPoint(track->xForTime(walk.keyTime(key)) + 1, track->height() / 2));
    QVERIFY(!session.isPlaying());
    QCOMPARE(session.time(), walk.keyTime(key));
    QCOMPARE(session.keyInterval().current, key);
    // Past the last key (a looping seed clip's slider runs one key interval further, back to
    // key 0), more than 5 px from it, nothing happens.
    const int pastLast = last + 8;
    QVERIFY2(pastLast < track->width(), qPrintable(QString::number(track->width() - last)));
    session.setTime(0.0);
    QTest::mouseClick(track, Qt::LeftButton, {}, QPoint(pastLast, 5));
    QCOMPARE(session.time(), 0.0);
    session.setSelectedJoint(-1);
    QVERIFY(track->keys().empty());
}

void TestMainWindowKeys::oneClockTickPerFrame() {
    ui::MainWindow window;
    QVERIFY(showBodyWalking(window));
    ui::Session& session = *window.session();
    QVERIFY(session.isFrameDriven());
    session.setPlaying(true);
    QTest::qWait(200);
    const int ticks = session.tickCount();
    const int stalls = session.stallTickCount();
    const int frames = window.viewport()->framesDrawn();
    QTest::qWait(1000);
    const int stallDelta = session.stallTickCount() - stalls;
    const int tickDelta = session.tickCount() - ticks - stallDelta;
    const int frameDelta = window.viewport()->framesDrawn() - frames;
    QVERIFY2(frameDelta >= 3, qPrintable(QString::number(frameDelta)));
    // Each frame ticks once; the timer only stands in for frames later than the stall period
    // (a loaded machine), at most once per period.
    QCOMPARE(tickDelta, frameDelta);
    QVERIFY2(stallDelta <= 1000 / ui::Session::kFrameStallMs,
             qPrintable(QString::number(stallDelta)));
    // Hidden, the viewport hands the clock back and playback goes on.
    window.viewport()->hide();
    QVERIFY(!session.isFrameDriven());
    const double before = session.time();
    QTRY_VERIFY_WITH_TIMEOUT(session.time() != before, 1000);
    window.viewport()->show();
    QVERIFY(session.isFrameDriven());
}

SKIN_WINDOW_TEST_MAIN(TestMainWindowKeys)
#include "tst_main_window_keys.moc"
