// Tests for core::Playback (core/sampling.h): the frame-rate independent playback clock.
//
// Expected clip times are hand-computed from the scripts below. The determinism test runs
// each script twice, once with update() only where the script needs it and once with 1000
// extra update() calls at random wall times, and requires bit-identical results.

#include <QtTest/QtTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/animation.h"
#include "core/report.h"
#include "core/sampling.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Every test clip: period 4 s when looping, ends at 3 s when played once
// (4 keys at 1 key/s, as Animation::duration() gives).
constexpr double kLoop = 4.0;
constexpr double kOnce = 3.0;

enum class Op { Play, Pause, Seek, Speed, Looping };
struct Event {
    double wall;
    Op op;
    double value = 0.0;  // seek target, speed, or looping (!= 0)
};
using Script = std::vector<Event>;

void apply(core::Playback& p, const Event& e) {
    switch (e.op) {
        case Op::Play:
            p.play(e.wall);
            break;
        case Op::Pause:
            p.pause(e.wall);
            break;
        case Op::Seek:
            p.seek(e.value, e.wall);
            break;
        case Op::Speed:
            p.update(e.wall);
            p.setSpeed(e.value);
            break;  // takes effect at e.wall
        case Op::Looping:
            p.update(e.wall);
            p.setLooping(e.value != 0.0);
            break;
    }
}

// Runs the script up to wall time `end`; with `extraUpdates`, update() is also called at
// that many random wall times in [0, end] in between.
core::Playback run(const Script& script, double end, int extraUpdates, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> wall(0.0, end);
    std::vector<double> updates(static_cast<size_t>(extraUpdates));
    for (double& w : updates) w = wall(rng);
    std::sort(updates.begin(), updates.end());
    core::Playback p;
    p.setClip(kLoop, kOnce);
    size_t u = 0;
    for (const Event& e : script) {
        while (u < updates.size() && updates[u] < e.wall) p.update(updates[u++]);
        apply(p, e);
    }
    while (u < updates.size()) p.update(updates[u++]);
    p.update(end);
    return p;
}

core::Animation makeClip() {
    core::RawAnimation raw;
    raw.keyRate = 1.0f;
    for (int k = 0; k < 4; ++k) {
        core::Pose pose(2);
        pose.positions[0] = glm::vec3(float(k), 0.0f, 1.0f);
        const float a = 0.4f * float(k);
        pose.orientations[1] = glm::quat(std::cos(a), 0.0f, std::sin(a), 0.0f);
        raw.keys.push_back(pose);
    }
    core::Report report;
    auto clip = core::buildAnimation(std::move(raw), report);
    if (!clip) qFatal("buildAnimation failed: %s", report.text().c_str());
    return std::move(*clip);
}

}  // namespace

Q_DECLARE_METATYPE(Script)

class TestPlayback : public QObject {
    Q_OBJECT
private slots:
    void initialState();
    void script_data();
    void script();
    void determinism_data() { script_data(); }
    void determinism();
    void reversePlayback_data();
    void reversePlayback();
    void onceStopsAtEnd_data();
    void onceStopsAtEnd();
    void speedZero();
    void seekWrapsAndClamps_data();
    void seekWrapsAndClamps();
    void setSpeedIsContinuous();
    void setSpeedReanchorsAtLastWall();
    void setClipResetsTime();
    void nonFiniteInputs();
};

void TestPlayback::initialState() {
    core::Playback p;
    QCOMPARE(p.time(), 0.0);
    QCOMPARE(p.speed(), 1.0);
    QVERIFY(!p.isPlaying());
    QVERIFY(p.isLooping());
    QCOMPARE(p.update(5.0), 0.0);  // paused, and no clip
    p.play(6.0);
    QCOMPARE(p.update(7.5), 0.0);  // playing without a clip: time stays 0
    p.setClip(kLoop, kOnce);
    QCOMPARE(p.duration(), kLoop);
    p.setLooping(false);
    QCOMPARE(p.duration(), kOnce);
}

void TestPlayback::script_data() {
    QTest::addColumn<Script>("events");
    QTest::addColumn<double>("end");
    QTest::addColumn<double>("expectedTime");
    QTest::addColumn<bool>("expectedPlaying");
    using E = Event;
    QTest::newRow("play-loop") << Script{E{0.3, Op::Play}} << 17.77 << 1.47 << true;
    QTest::newRow("pause-resume")  // 1.6 at the pause, + 6.223 = 7.823 -> 3.823
        << Script{E{0.1, Op::Play}, E{1.7, Op::Pause}, E{2.9, Op::Play}} << 9.123 << 3.823 << true;
    QTest::newRow("seek-while-playing")  // 2.2 + 4.2 = 6.4 -> 2.4
        << Script{E{0.0, Op::Play}, E{1.3, Op::Seek, 2.2}} << 5.5 << 2.4 << true;
    QTest::newRow("speed-changes")  // 0.7; +2.4*2.5 = 6.7 -> 2.7; -1.3*1.3 -> 1.01; +3*0.37
        << Script{E{0.0, Op::Play}, E{0.7, Op::Speed, 2.5}, E{3.1, Op::Speed, -1.3},
                  E{4.4, Op::Speed, 0.0}, E{5.0, Op::Speed, 0.37}}
        << 8.0 << 2.12 << true;
    QTest::newRow("reverse-loop")  // -11.1 -> 0.9
        << Script{E{0.0, Op::Speed, -1.0}, E{0.2, Op::Play}} << 11.3 << 0.9 << true;
    QTest::newRow("once-stops-at-end")
        << Script{E{0.0, Op::Looping, 0.0}, E{0.5, Op::Play}} << 10.0 << kOnce << false;
    QTest::newRow("once-end-then-replay")  // stops at 3 (wall 3), play restarts from 0
        << Script{E{0.0, Op::Looping, 0.0}, E{0.0, Op::Play}, E{5.0, Op::Play}} << 6.1 << 1.1
        << true;
    QTest::newRow("once-reverse-stops-at-0")
        << Script{E{0.0, Op::Looping, 0.0}, E{0.0, Op::Seek, 2.0}, E{0.0, Op::Speed, -0.5},
                  E{0.5, Op::Play}}
        << 10.0 << 0.0 << false;
    QTest::newRow("loop-toggle")  // once from 2.5, stops at 3 (wall 3.0); loop; play 3 + 2.2
        << Script{E{0.0, Op::Play}, E{2.5, Op::Looping, 0.0}, E{3.5, Op::Looping, 1.0},
                  E{4.0, Op::Play}}
        << 6.2 << 1.2 << true;
    QTest::newRow("loop-to-once-past-last-key")  // 3.6 clamps to 3, then stops there
        << Script{E{0.0, Op::Play}, E{3.6, Op::Looping, 0.0}} << 7.0 << kOnce << false;
    QTest::newRow("pause-seek-play")  // 1; seek -0.75 -> 3.25; + 0.5
        << Script{E{0.0, Op::Play}, E{1.0, Op::Pause}, E{2.0, Op::Seek, -0.75}, E{3.0, Op::Play}}
        << 3.5 << 3.75 << true;
    QTest::newRow("speed-zero") << Script{E{0.0, Op::Play}, E{1.5, Op::Speed, 0.0}} << 100.0 << 1.5
                                << true;
    QTest::newRow("once-speed-zero-at-end")  // speed 0 never runs into an end
        << Script{E{0.0, Op::Looping, 0.0}, E{0.0, Op::Seek, 3.0}, E{0.0, Op::Speed, 0.0},
                  E{0.0, Op::Play}}
        << 50.0 << kOnce << true;
    // 0.85 at 0.9; seek 3.9 at 1.3; pause at 2.0: 3.9 + 0.7*1.7 = 5.09 -> 1.09; play backwards
    // at 2.8: at 4.1 1.09 - 2.6 = -1.51 -> 2.49; once from there, hits 0 at 5.345.
    QTest::newRow("mixed") << Script{E{0.05, Op::Play},       E{0.9, Op::Speed, 1.7},
                                     E{1.3, Op::Seek, 3.9},   E{2.0, Op::Pause},
                                     E{2.2, Op::Speed, -2.0}, E{2.8, Op::Play},
                                     E{4.1, Op::Looping, 0.0}}
                           << 9.0 << 0.0 << false;
    QTest::newRow("mixed-before-stop")
        << Script{E{0.05, Op::Play},       E{0.9, Op::Speed, 1.7},  E{1.3, Op::Seek, 3.9},
                  E{2.0, Op::Pause},       E{2.2, Op::Speed, -2.0}, E{2.8, Op::Play},
                  E{4.1, Op::Looping, 0.0}}
        << 5.0 << 0.69 << true;
}

void TestPlayback::script() {
    QFETCH(Script, events);
    QFETCH(double, end);
    QFETCH(double, expectedTime);
    QFETCH(bool, expectedPlaying);
    const core::Playback p = run(events, end, 0, 0);
    QVERIFY2(std::abs(p.time() - expectedTime) < 1e-9, QByteArray::number(p.time(), 'g', 17));
    QCOMPARE(p.isPlaying(), expectedPlaying);
}

void TestPlayback::determinism() {
    QFETCH(Script, events);
    QFETCH(double, end);
    const core::Animation clip = makeClip();
    const core::Playback once = run(events, end, 0, 0);
    core::Pose expectedPose, pose;
    core::sample(clip, once.time(), {once.isLooping(), core::Interpolation::Slerp}, expectedPose);
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const core::Playback many = run(events, end, 1000, seed);
        QCOMPARE(std::bit_cast<std::uint64_t>(many.time()),
                 std::bit_cast<std::uint64_t>(once.time()));
        QCOMPARE(many.isPlaying(), once.isPlaying());
        QCOMPARE(many.isLooping(), once.isLooping());
        core::sample(clip, many.time(), {many.isLooping(), core::Interpolation::Slerp}, pose);
        QVERIFY(pose == expectedPose);
    }
}

void TestPlayback::reversePlayback_data() {
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("wall");
    QTest::addColumn<double>("expected");
    QTest::newRow("-1-wraps-below-0") << -1.0 << 0.5 << 3.5;
    QTest::newRow("-1-one-period") << -1.0 << 4.0 << 0.0;
    QTest::newRow("-1-1.25") << -1.0 << 1.25 << 2.75;
    QTest::newRow("-0.5-3") << -0.5 << 3.0 << 2.5;
    QTest::newRow("-3-many-periods") << -3.0 << 10.0 << 2.0;  // -30 -> 2
}

void TestPlayback::reversePlayback() {
    QFETCH(double, speed);
    QFETCH(double, wall);
    QFETCH(double, expected);
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.setSpeed(speed);
    p.play(0.0);
    QVERIFY2(std::abs(p.update(wall) - expected) < 1e-12, QByteArray::number(p.time(), 'g', 17));
    QVERIFY(p.time() >= 0.0 && p.time() < kLoop);
    QVERIFY(p.isPlaying());
}

void TestPlayback::onceStopsAtEnd_data() {
    QTest::addColumn<double>("speed");
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("stopWall");  // when it reaches the end
    QTest::addColumn<double>("endTime");
    QTest::newRow("forward") << 1.0 << 0.0 << 3.0 << kOnce;
    QTest::newRow("forward-fast") << 2.0 << 1.0 << 1.0 << kOnce;
    QTest::newRow("backward") << -2.0 << 1.0 << 0.5 << 0.0;
    QTest::newRow("backward-from-end") << -1.0 << kOnce << 3.0 << 0.0;
}

void TestPlayback::onceStopsAtEnd() {
    QFETCH(double, speed);
    QFETCH(double, start);
    QFETCH(double, stopWall);
    QFETCH(double, endTime);
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.setLooping(false);
    p.setSpeed(speed);
    p.seek(start, 0.0);
    p.play(0.0);
    const double before = stopWall * 0.5;
    QVERIFY(std::abs(p.update(before) - (start + before * speed)) < 1e-12);
    QVERIFY(p.isPlaying());
    QCOMPARE(p.update(stopWall + 0.01), endTime);
    QVERIFY(!p.isPlaying());
    QCOMPARE(p.update(stopWall + 100.0), endTime);  // stays at the end
    // Playing again from the end the speed heads into starts over from the other end.
    p.play(200.0);
    QVERIFY(p.isPlaying());
    QVERIFY(std::abs(p.update(200.25) - (kOnce - endTime + 0.25 * speed)) < 1e-12);
}

void TestPlayback::speedZero() {
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.setSpeed(0.0);
    p.seek(1.25, 0.0);
    p.play(0.0);
    for (double w : {0.0, 0.5, 10.0, 1e6}) QCOMPARE(p.update(w), 1.25);
    QVERIFY(p.isPlaying());
    p.setSpeed(1.0);  // re-anchors at 1e6
    QCOMPARE(p.update(1e6 + 0.5), 1.75);
}

void TestPlayback::seekWrapsAndClamps_data() {
    QTest::addColumn<bool>("looping");
    QTest::addColumn<double>("target");
    QTest::addColumn<double>("expected");
    QTest::newRow("loop-inside") << true << 1.5 << 1.5;
    QTest::newRow("loop-past-period") << true << 5.5 << 1.5;
    QTest::newRow("loop-period") << true << 4.0 << 0.0;
    QTest::newRow("loop-negative") << true << -0.5 << 3.5;
    QTest::newRow("loop-nan") << true << kNaN << 0.0;
    QTest::newRow("once-inside") << false << 2.5 << 2.5;
    QTest::newRow("once-past-end") << false << 3.5 << kOnce;
    QTest::newRow("once-negative") << false << -1.0 << 0.0;
    QTest::newRow("once-nan") << false << kNaN << 0.0;
}

void TestPlayback::seekWrapsAndClamps() {
    QFETCH(bool, looping);
    QFETCH(double, target);
    QFETCH(double, expected);
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.setLooping(looping);
    p.seek(target, 2.0);
    QCOMPARE(p.time(), expected);
    QCOMPARE(p.update(3.0), expected);  // paused: a seek does not start playback
    QVERIFY(!p.isPlaying());
}

void TestPlayback::setSpeedIsContinuous() {
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.play(10.0);
    QCOMPARE(p.update(11.0), 1.0);
    p.setSpeed(3.0);
    QCOMPARE(p.time(), 1.0);
    QCOMPARE(p.update(11.5), 2.5);
    p.setSpeed(-1.0);
    QCOMPARE(p.update(12.0), 2.0);
    p.pause(12.5);
    QCOMPARE(p.time(), 1.5);
    QCOMPARE(p.update(20.0), 1.5);
}

void TestPlayback::setSpeedReanchorsAtLastWall() {
    // setSpeed() has no wall time: it re-anchors at the last one seen (1.0 here), so the
    // new speed counts from there even if it is called later in real time.
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.play(0.0);
    p.update(1.0);
    p.setSpeed(2.0);
    QCOMPARE(p.update(1.5), 2.0);
    p.setLooping(false);  // likewise at 1.5
    QCOMPARE(p.update(2.0), kOnce);
    QVERIFY(!p.isPlaying());
}

void TestPlayback::setClipResetsTime() {
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.setSpeed(0.5);
    p.play(0.0);
    QCOMPARE(p.update(3.0), 1.5);
    p.setClip(2.0, 1.5);  // time 0 at wall 3.0, still playing, same speed and mode
    QCOMPARE(p.time(), 0.0);
    QVERIFY(p.isPlaying());
    QCOMPARE(p.update(4.0), 0.5);
    QCOMPARE(p.update(8.0), 0.5);  // 2.5 -> wraps in the new 2 s period
    QCOMPARE(p.duration(), 2.0);
    p.setClip(-1.0, kNaN);  // invalid durations count as 0
    QCOMPARE(p.update(9.0), 0.0);
    QCOMPARE(p.duration(), 0.0);
}

void TestPlayback::nonFiniteInputs() {
    core::Playback p;
    p.setClip(kLoop, kOnce);
    p.play(0.0);
    QCOMPARE(p.update(1.0), 1.0);
    QCOMPARE(p.update(kNaN), 1.0);  // ignored
    p.setSpeed(kNaN);               // ignored
    QCOMPARE(p.speed(), 1.0);
    QCOMPARE(p.update(2.0), 2.0);
    p.setSpeed(std::numeric_limits<double>::infinity());
    QCOMPARE(p.speed(), 1.0);
}

QTEST_APPLESS_MAIN(TestPlayback)
#include "tst_playback.moc"
