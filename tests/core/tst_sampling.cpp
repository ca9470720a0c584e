// Tests for core/sampling.h: keyIntervalAt, interpolatePoses, sample.
//
// Expected values are hand-computed (key indices, ratios) or come from an obviously-correct
// double-precision formula here: every joint of the test clip rotates about its own fixed
// axis by a per-key angle, so a correct slerp between two keys is the rotation about that
// axis by the linearly interpolated angle.

#include <QtTest/QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "core/animation.h"
#include "core/report.h"
#include "core/sampling.h"

// Counting replacement of the global allocation functions, to check that sample() does not
// allocate once `out` has the right size. The other forms (nothrow, array, sized delete)
// forward to these by default.
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
    ++g_allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kKeys = 4;
constexpr int kJoints = 3;
constexpr float kRate = 25.0f;

// Rotation axis of each joint and its angle (radians) at each key. Consecutive angles
// differ by less than pi so the shortest arc is the direct one.
const double kAxis[kJoints][3] = {{0, 0, 1}, {1, 0, 0}, {0.6, 0.0, 0.8}};
const double kAngle[kJoints][kKeys] = {
    {0.0, 0.8, 1.6, 0.4}, {-0.5, 0.5, 2.5, 1.0}, {1.0, 1.0, -1.0, 0.2}};

glm::vec3 keyPosition(int joint, int key) {
    return glm::vec3(float(joint) + 0.5f * float(key), float(key * key) * 0.25f,
                     -float(joint * key));
}

glm::quat rotation(int joint, double angle) {
    const double s = std::sin(angle / 2);
    return glm::quat(float(std::cos(angle / 2)), float(kAxis[joint][0] * s),
                     float(kAxis[joint][1] * s), float(kAxis[joint][2] * s));
}

core::Animation makeClip(int keys) {
    core::RawAnimation raw;
    raw.name = "test";
    raw.keyRate = kRate;
    for (int k = 0; k < keys; ++k) {
        core::Pose p(kJoints);
        for (int j = 0; j < kJoints; ++j) {
            p.positions[size_t(j)] = keyPosition(j, k);
            // Key 2 of joint 1 is stored negated (a sign flip between keys, bad-inputs #30).
            const glm::quat q = rotation(j, kAngle[j][k]);
            p.orientations[size_t(j)] = (j == 1 && k == 2) ? -q : q;
        }
        raw.keys.push_back(p);
    }
    core::Report report;
    std::optional<core::Animation> a = core::buildAnimation(std::move(raw), report);
    if (!a) qFatal("buildAnimation failed: %s", report.text().c_str());
    return std::move(*a);
}

bool samePose(const core::Pose& a, const core::Pose& b) {
    return a == b;
}

// Largest component difference between two quaternions up to sign (q and -q are the same
// rotation).
double quatDistance(const glm::quat& a, const glm::quat& b) {
    double plus = 0, minus = 0;
    for (int c = 0; c < 4; ++c) {
        plus = std::max(plus, std::abs(double(a[c]) - b[c]));
        minus = std::max(minus, std::abs(double(a[c]) + b[c]));
    }
    return std::min(plus, minus);
}

}  // namespace

class TestSampling : public QObject {
    Q_OBJECT
private slots:
    void keyIntervalAt_data();
    void keyIntervalAt();
    void keyIntervalExactKeyTimes_data();
    void keyIntervalExactKeyTimes();
    void loopingPhaseIsExactForHugeTimes_data();
    void loopingPhaseIsExactForHugeTimes();
    void interpolatePoses_data();
    void interpolatePoses();
    void sampleAtKeys_data();
    void sampleAtKeys();
    void sampleBetweenKeys_data();
    void sampleBetweenKeys();
    void sampleNearest_data();
    void sampleNearest();
    void sampleOneFrame_data();
    void sampleOneFrame();
    void sampleDoesNotAllocate();
};

void TestSampling::keyIntervalAt_data() {
    QTest::addColumn<int>("frames");
    QTest::addColumn<float>("rate");
    QTest::addColumn<double>("t");
    QTest::addColumn<bool>("looping");
    QTest::addColumn<int>("current");
    QTest::addColumn<int>("next");
    QTest::addColumn<float>("ratio");
    // 4 keys at 25 keys/s: key k at k * 0.04 s, period 0.16 s, once ends at 0.12 s.
    QTest::newRow("loop-start") << 4 << 25.0f << 0.0 << true << 0 << 1 << 0.0f;
    QTest::newRow("loop-half-key") << 4 << 25.0f << 0.02 << true << 0 << 1 << 0.5f;
    QTest::newRow("loop-key-2.25") << 4 << 25.0f << 0.09 << true << 2 << 3 << 0.25f;
    QTest::newRow("loop-last-to-first") << 4 << 25.0f << 0.14 << true << 3 << 0 << 0.5f;
    QTest::newRow("loop-one-period") << 4 << 25.0f << 0.16 << true << 0 << 1 << 0.0f;
    QTest::newRow("loop-wrap-4.5") << 4 << 25.0f << 0.18 << true << 0 << 1 << 0.5f;
    QTest::newRow("loop-many-periods") << 4 << 25.0f << 16.05 << true << 1 << 2 << 0.25f;
    QTest::newRow("loop-large-time")
        << 4 << 32.0f << (1073741824.0 + 0.5 / 32) << true << 0 << 1 << 0.5f;
    QTest::newRow("loop-negative-half") << 4 << 25.0f << -0.02 << true << 3 << 0 << 0.5f;
    QTest::newRow("loop-negative-key") << 4 << 25.0f << -0.04 << true << 3 << 0 << 0.0f;
    QTest::newRow("loop-negative-period") << 4 << 25.0f << -0.16 << true << 0 << 1 << 0.0f;
    QTest::newRow("loop-negative-many") << 4 << 25.0f << -1.63 << true << 3 << 0 << 0.25f;
    QTest::newRow("loop-negative-tiny") << 4 << 25.0f << -1e-300 << true << 0 << 1 << 0.0f;
    QTest::newRow("loop-just-below-period")
        << 4 << 25.0f << std::nextafter(0.16, 0.0) << true << 0 << 1 << 0.0f;
    QTest::newRow("once-start") << 4 << 25.0f << 0.0 << false << 0 << 1 << 0.0f;
    QTest::newRow("once-half-key") << 4 << 25.0f << 0.02 << false << 0 << 1 << 0.5f;
    QTest::newRow("once-last-interval") << 4 << 25.0f << 0.1 << false << 2 << 3 << 0.5f;
    QTest::newRow("once-end") << 4 << 25.0f << 0.12 << false << 3 << 3 << 0.0f;
    QTest::newRow("once-between-end-and-period") << 4 << 25.0f << 0.14 << false << 3 << 3 << 0.0f;
    QTest::newRow("once-past-end") << 4 << 25.0f << 10.0 << false << 3 << 3 << 0.0f;
    QTest::newRow("once-negative") << 4 << 25.0f << -1.0 << false << 0 << 1 << 0.0f;
    QTest::newRow("once-just-below-end")
        << 4 << 25.0f << std::nextafter(0.12, 0.0) << false << 3 << 3 << 0.0f;
    // t * rate one rounding error below key 5: that is key 5 (ratio would round to 1.0f).
    QTest::newRow("just-below-key-1ulp")
        << 8 << 25.0f << std::nextafter(0.2, 0.0) << true << 5 << 6 << 0.0f;
    QTest::newRow("just-below-key-1e-9s") << 8 << 25.0f << 0.2 - 1e-9 << true << 5 << 6 << 0.0f;
    // 1e-8 s below key 5 is 2.5e-7 keys below: representable, so still key 4 with ratio < 1.
    QTest::newRow("just-below-key-1e-8s")
        << 8 << 25.0f << 0.2 - 1e-8 << true << 4 << 5 << 0.99999975f;
    QTest::newRow("just-above-key")
        << 8 << 25.0f << std::nextafter(0.2, 1.0) << true << 5 << 6 << 0.0f;
    QTest::newRow("one-frame-loop") << 1 << 25.0f << 0.7 << true << 0 << 0 << 0.0f;
    QTest::newRow("one-frame-once") << 1 << 25.0f << 0.7 << false << 0 << 0 << 0.0f;
    QTest::newRow("one-frame-negative") << 1 << 25.0f << -3.0 << true << 0 << 0 << 0.0f;
    QTest::newRow("two-frames-loop") << 2 << 25.0f << 0.06 << true << 1 << 0 << 0.5f;
    QTest::newRow("two-frames-once") << 2 << 25.0f << 0.06 << false << 1 << 1 << 0.0f;
    QTest::newRow("nan-time") << 4 << 25.0f << kNaN << true << 0 << 1 << 0.0f;
    QTest::newRow("inf-time-once") << 4 << 25.0f << kInf << false << 0 << 1 << 0.0f;
    QTest::newRow("rate-30") << 10 << 30.0f << 0.25 << true << 7 << 8 << 0.5f;
    QTest::newRow("zero-rate") << 4 << 0.0f << 0.5 << true << 0 << 0 << 0.0f;
    QTest::newRow("nan-rate") << 4 << float(kNaN) << 0.5 << true << 0 << 0 << 0.0f;
}

void TestSampling::keyIntervalAt() {
    QFETCH(int, frames);
    QFETCH(float, rate);
    QFETCH(double, t);
    QFETCH(bool, looping);
    QFETCH(int, current);
    QFETCH(int, next);
    QFETCH(float, ratio);
    const core::KeyInterval k = core::keyIntervalAt(frames, rate, t, looping);
    QCOMPARE(k.current, current);
    QCOMPARE(k.next, next);
    QVERIFY2(std::abs(k.ratio - ratio) <= 2e-6f, QByteArray::number(k.ratio, 'g', 9));
    QVERIFY(k.ratio >= 0.0f && k.ratio < 1.0f);
    if (ratio == 0.0f) QVERIFY2(k.ratio == 0.0f, QByteArray::number(k.ratio, 'g', 9));
}

void TestSampling::keyIntervalExactKeyTimes_data() {
    QTest::addColumn<float>("rate");
    QTest::addColumn<bool>("looping");
    for (float rate : {24.0f, 25.0f, 29.97f, 30.0f, 60.0f, 120.0f}) {
        for (bool looping : {true, false}) {
            const QByteArray name = QByteArray::number(rate) + (looping ? "-loop" : "-once");
            QTest::newRow(name.constData()) << rate << looping;
        }
    }
}

void TestSampling::keyIntervalExactKeyTimes() {
    QFETCH(float, rate);
    QFETCH(bool, looping);
    const int frames = 500;
    for (int k = 0; k < frames; ++k) {
        // The time a caller computes for key k, and the same a hair before it.
        for (double t : {k / double(rate), std::nextafter(k / double(rate), -1.0)}) {
            const core::KeyInterval ki = core::keyIntervalAt(frames, rate, t, looping);
            const int expectedCurrent = (t < 0 && looping) ? 0 : k;
            QVERIFY2(ki.current == expectedCurrent && ki.ratio == 0.0f,
                     QByteArray::number(k) + ": " + QByteArray::number(ki.current) + " " +
                         QByteArray::number(ki.ratio, 'g', 9));
            QVERIFY(ki.next >= 0 && ki.next < frames);
        }
    }
}

// Past 2^53 every double is an integer m * 2^e, so (t * keyRate) mod frameCount can be
// computed exactly with integers: (keyRate * m mod N) * (2^e mod N) mod N, the key t names.
void TestSampling::loopingPhaseIsExactForHugeTimes_data() {
    QTest::addColumn<double>("t");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("rate");
    QTest::newRow("1e25-walk") << 1e25 << 50 << 25;
    QTest::newRow("1e25-odd-count") << 1e25 << 97 << 30;
    QTest::newRow("3e40") << 3e40 << 100 << 25;
    QTest::newRow("1e100") << 1e100 << 61 << 24;
    QTest::newRow("negative-7e30") << -7e30 << 13 << 25;
}

void TestSampling::loopingPhaseIsExactForHugeTimes() {
    QFETCH(double, t);
    QFETCH(int, frames);
    QFETCH(int, rate);
    int exponent = 0;
    const double mantissa = std::frexp(std::abs(t), &exponent);  // |t| = mantissa * 2^exponent
    const auto m = static_cast<long long>(std::ldexp(mantissa, 53));
    exponent -= 53;
    QVERIFY(exponent > 0);
    long long pow2 = 1 % frames;
    for (int i = 0; i < exponent; ++i) pow2 = pow2 * 2 % frames;
    long long key = (static_cast<long long>(rate) * (m % frames)) % frames * pow2 % frames;
    if (t < 0) key = (frames - key) % frames;
    const core::KeyInterval k = core::keyIntervalAt(frames, float(rate), t, true);
    QCOMPARE(k.current, int(key));
    QCOMPARE(k.ratio, 0.0f);
}

void TestSampling::interpolatePoses_data() {
    QTest::addColumn<float>("ratio");
    QTest::newRow("0") << 0.0f;
    QTest::newRow("0.25") << 0.25f;
    QTest::newRow("0.5") << 0.5f;
    QTest::newRow("0.9") << 0.9f;
    QTest::newRow("1") << 1.0f;
}

void TestSampling::interpolatePoses() {
    QFETCH(float, ratio);
    core::Pose a(2), b(2), out;
    a.positions = {glm::vec3(0, 0, 0), glm::vec3(1, 2, 3)};
    b.positions = {glm::vec3(4, -8, 2), glm::vec3(1, 2, 3)};
    a.orientations = {rotation(0, 0.2), rotation(2, -1.0)};
    b.orientations = {rotation(0, 1.4), -rotation(2, 0.5)};  // sign flip on joint 1
    core::interpolatePoses(a, b, ratio, out);
    QCOMPARE(out.jointCount(), 2);
    const double r = ratio;
    QVERIFY(std::abs(out.positions[0].x - 4 * r) < 1e-6);
    QVERIFY(std::abs(out.positions[0].y + 8 * r) < 1e-6);
    QVERIFY(std::abs(out.positions[0].z - 2 * r) < 1e-6);
    QVERIFY(out.positions[1] == glm::vec3(1, 2, 3));  // equal ends stay exact
    QVERIFY(quatDistance(out.orientations[0], rotation(0, 0.2 + 1.2 * r)) < 1e-6);
    QVERIFY(quatDistance(out.orientations[1], rotation(2, -1.0 + 1.5 * r)) < 1e-6);
}

void TestSampling::sampleAtKeys_data() {
    QTest::addColumn<bool>("looping");
    QTest::addColumn<int>("interp");
    QTest::newRow("loop-slerp") << true << int(core::Interpolation::Slerp);
    QTest::newRow("once-slerp") << false << int(core::Interpolation::Slerp);
    QTest::newRow("loop-nearest") << true << int(core::Interpolation::Nearest);
    QTest::newRow("once-nearest") << false << int(core::Interpolation::Nearest);
}

void TestSampling::sampleAtKeys() {
    QFETCH(bool, looping);
    QFETCH(int, interp);
    const core::Animation clip = makeClip(kKeys);
    const core::SampleOptions options{looping, core::Interpolation(interp)};
    core::Pose out;
    for (int k = 0; k < kKeys; ++k) {
        core::sample(clip, k / double(kRate), options, out);
        QVERIFY2(samePose(out, clip.key(k)), QByteArray::number(k));
        // One period later / earlier is the same key when looping.
        if (looping) {
            core::sample(clip, (k + kKeys) / double(kRate), options, out);
            QVERIFY2(samePose(out, clip.key(k)), QByteArray::number(k));
            core::sample(clip, (k - kKeys) / double(kRate), options, out);
            QVERIFY2(samePose(out, clip.key(k)), QByteArray::number(k));
        }
    }
}

void TestSampling::sampleBetweenKeys_data() {
    QTest::addColumn<double>("keyTime");  // t * rate
    QTest::addColumn<bool>("looping");
    QTest::addColumn<int>("from");
    QTest::addColumn<int>("to");
    QTest::addColumn<double>("ratio");
    QTest::newRow("0.5") << 0.5 << true << 0 << 1 << 0.5;
    QTest::newRow("1.25") << 1.25 << true << 1 << 2 << 0.25;
    QTest::newRow("1.75-sign-flip") << 1.75 << true << 1 << 2 << 0.75;
    QTest::newRow("2.5-sign-flip") << 2.5 << false << 2 << 3 << 0.5;
    QTest::newRow("loop-last-to-first-3.5") << 3.5 << true << 3 << 0 << 0.5;
    QTest::newRow("loop-negative-0.1") << -0.1 << true << 3 << 0 << 0.9;
    QTest::newRow("once-3.5-clamped") << 3.5 << false << 3 << 3 << 0.0;
}

void TestSampling::sampleBetweenKeys() {
    QFETCH(double, keyTime);
    QFETCH(bool, looping);
    QFETCH(int, from);
    QFETCH(int, to);
    QFETCH(double, ratio);
    const core::Animation clip = makeClip(kKeys);
    core::Pose out;
    core::sample(clip, keyTime / double(kRate), {looping, core::Interpolation::Slerp}, out);
    QCOMPARE(out.jointCount(), kJoints);
    for (int j = 0; j < kJoints; ++j) {
        const glm::vec3 pa = keyPosition(j, from), pb = keyPosition(j, to);
        for (int c = 0; c < 3; ++c) {
            const double expected = (1 - ratio) * pa[c] + ratio * pb[c];
            QVERIFY2(std::abs(out.positions[size_t(j)][c] - expected) < 1e-5,
                     QByteArray::number(j) + "/" + QByteArray::number(c));
        }
        const double angle = (1 - ratio) * kAngle[j][from] + ratio * kAngle[j][to];
        QVERIFY2(quatDistance(out.orientations[size_t(j)], rotation(j, angle)) < 1e-6,
                 QByteArray::number(j));
    }
}

void TestSampling::sampleNearest_data() {
    QTest::addColumn<double>("keyTime");
    QTest::addColumn<bool>("looping");
    QTest::addColumn<int>("key");
    QTest::newRow("0.4") << 0.4 << true << 0;
    QTest::newRow("0.6-not-rounded") << 0.6 << true << 0;
    QTest::newRow("2.99") << 2.99 << true << 2;
    QTest::newRow("loop-3.9") << 3.9 << true << 3;
    QTest::newRow("loop-4.2") << 4.2 << true << 0;
    QTest::newRow("loop-negative") << -0.5 << true << 3;
    QTest::newRow("once-7") << 7.0 << false << 3;
    QTest::newRow("once-negative") << -0.5 << false << 0;
}

void TestSampling::sampleNearest() {
    QFETCH(double, keyTime);
    QFETCH(bool, looping);
    QFETCH(int, key);
    const core::Animation clip = makeClip(kKeys);
    core::Pose out;
    core::sample(clip, keyTime / double(kRate), {looping, core::Interpolation::Nearest}, out);
    QVERIFY(samePose(out, clip.key(key)));
}

void TestSampling::sampleOneFrame_data() {
    QTest::addColumn<double>("t");
    QTest::addColumn<bool>("looping");
    QTest::newRow("0") << 0.0 << true;
    QTest::newRow("0.5-loop") << 0.5 << true;
    QTest::newRow("0.5-once") << 0.5 << false;
    QTest::newRow("negative") << -7.3 << true;
    QTest::newRow("huge") << 1e300 << true;
    QTest::newRow("nan") << kNaN << false;
}

void TestSampling::sampleOneFrame() {
    QFETCH(double, t);
    QFETCH(bool, looping);
    const core::Animation clip = makeClip(1);
    core::Pose out;
    core::sample(clip, t, {looping, core::Interpolation::Slerp}, out);
    QVERIFY(samePose(out, clip.key(0)));
    core::sample(clip, t, {looping, core::Interpolation::Nearest}, out);
    QVERIFY(samePose(out, clip.key(0)));
}

void TestSampling::sampleDoesNotAllocate() {
    const core::Animation clip = makeClip(kKeys);
    core::Pose out;
    core::sample(clip, 0.01, {}, out);  // sizes `out`: may allocate
    const core::SampleOptions modes[] = {{true, core::Interpolation::Slerp},
                                         {false, core::Interpolation::Slerp},
                                         {true, core::Interpolation::Nearest}};
    const long before = g_allocations.load();
    for (int i = 0; i < 1000; ++i) {
        core::sample(clip, i * 0.0137 - 3.0, modes[i % 3], out);  // keys and blends alike
    }
    const long after = g_allocations.load();
    QCOMPARE(after - before, 0L);
    QCOMPARE(out.jointCount(), kJoints);
}

QTEST_APPLESS_MAIN(TestSampling)
#include "tst_sampling.moc"
