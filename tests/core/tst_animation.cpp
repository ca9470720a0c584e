// buildAnimation: validity rules, normalisation with one warning, timing helpers.

#include <QtTest>

#include <limits>

#include "core/animation.h"

using namespace core;

namespace {

RawAnimation clip(int frames, int joints) {
    RawAnimation raw;
    raw.name = "clip";
    for (int f = 0; f < frames; ++f) raw.keys.emplace_back(joints);
    return raw;
}

}  // namespace

class TestAnimation : public QObject {
    Q_OBJECT
private slots:
    void rejectsInvalid_data();
    void rejectsInvalid();
    void normalisesWithOneWarning();
    void keepsValidValuesExactly();
    void duration_data();
    void duration();
    void toRawRoundTrips();
};

void TestAnimation::rejectsInvalid_data() {
    QTest::addColumn<int>("mutation");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no-key") << 0 << "anim: animation has no key frame";
    QTest::newRow("zero-joints") << 1 << "animation has zero joints";
    QTest::newRow("joint-counts-differ")
        << 2 << "frame 1: 3 positions and 3 orientations, expected 2";
    QTest::newRow("positions-orientations-differ")
        << 3 << "frame 0: 2 positions and 1 orientations";
    QTest::newRow("key-rate-zero") << 4 << "key rate";
    QTest::newRow("key-rate-nan") << 5 << "key rate";
    QTest::newRow("position-nan") << 6 << "frame 1, joint 1: position or orientation is not finite";
    QTest::newRow("quaternion-inf")
        << 7 << "frame 0, joint 0: position or orientation is not finite";
    QTest::newRow("zero-quaternion") << 8 << "frame 1, joint 0: zero quaternion";
}

void TestAnimation::rejectsInvalid() {
    QFETCH(int, mutation);
    QFETCH(QString, expected);
    RawAnimation raw = clip(2, 2);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    switch (mutation) {
        case 0:
            raw.keys.clear();
            break;
        case 1:
            raw = clip(2, 0);
            break;
        case 2:
            raw.keys[1].resize(3);
            break;
        case 3:
            raw.keys[0].orientations.pop_back();
            break;
        case 4:
            raw.keyRate = 0.0f;
            break;
        case 5:
            raw.keyRate = nan;
            break;
        case 6:
            raw.keys[1].positions[1].y = nan;
            break;
        case 7:
            raw.keys[0].orientations[0].w = std::numeric_limits<float>::infinity();
            break;
        case 8:
            raw.keys[1].orientations[0] = glm::quat(0, 0, 0, 0);
            break;
    }
    Report report;
    QVERIFY(!buildAnimation(raw, report, "anim"));
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

void TestAnimation::normalisesWithOneWarning() {
    RawAnimation raw = clip(3, 2);
    raw.keys[0].orientations[1] = glm::quat(2, 0, 0, 0);
    raw.keys[2].orientations[0] = glm::quat(0, 0, 3, 4);
    Report report;
    const std::optional<Animation> a = buildAnimation(raw, report);
    QVERIFY(a);
    QCOMPARE(report.items().size(), size_t(1));
    QVERIFY(
        QString::fromStdString(report.text()).contains("2 non-unit quaternions were normalised"));
    QCOMPARE(a->key(0).orientations[1], glm::quat(1, 0, 0, 0));
    QCOMPARE(a->key(2).orientations[0], glm::quat(0, 0, 0.6f, 0.8f));
}

void TestAnimation::keepsValidValuesExactly() {
    RawAnimation raw = clip(1, 1);
    const glm::quat q(0.70710677f, 0.0f, 0.70710677f, 0.0f);  // |q| within tolerance of 1
    raw.keys[0].orientations[0] = q;
    Report report;
    const std::optional<Animation> a = buildAnimation(raw, report);
    QVERIFY(a && report.items().empty());
    QCOMPARE(a->key(0).orientations[0], q);
}

void TestAnimation::duration_data() {
    QTest::addColumn<int>("frames");
    QTest::addColumn<float>("rate");
    QTest::addColumn<double>("looping");
    QTest::addColumn<double>("once");
    QTest::newRow("one-key") << 1 << 25.0f << 0.04 << 0.0;
    QTest::newRow("ten-keys") << 10 << 25.0f << 0.4 << 0.36;
    QTest::newRow("rate-2") << 5 << 2.0f << 2.5 << 2.0;
}

void TestAnimation::duration() {
    QFETCH(int, frames);
    QFETCH(float, rate);
    QFETCH(double, looping);
    QFETCH(double, once);
    RawAnimation raw = clip(frames, 1);
    raw.keyRate = rate;
    Report report;
    const std::optional<Animation> a = buildAnimation(raw, report);
    QVERIFY(a);
    QCOMPARE(a->frameCount(), frames);
    QVERIFY(std::abs(a->duration(true) - looping) < 1e-9);
    QVERIFY(std::abs(a->duration(false) - once) < 1e-9);
}

void TestAnimation::toRawRoundTrips() {
    RawAnimation raw = clip(2, 3);
    raw.keys[1].positions[2] = {1, 2, 3};
    raw.keyRate = 30.0f;
    Report report;
    const std::optional<Animation> a = buildAnimation(raw, report);
    QVERIFY(a);
    const RawAnimation back = a->toRaw();
    QCOMPARE(back.name, std::string("clip"));
    QCOMPARE(back.keyRate, 30.0f);
    QVERIFY(back.keys == raw.keys);
    QCOMPARE(a->jointCount(), 3);
}

QTEST_APPLESS_MAIN(TestAnimation)
#include "tst_animation.moc"
