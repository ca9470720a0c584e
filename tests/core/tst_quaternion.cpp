// Tests for core/quaternion.h: normalizeSafe, slerpShortest, nlerpShortest.
//
// Expected values come from hand-computed rotations (axis-angle) or from an obviously-correct
// double-precision formula in this file (the rotation angle between two quaternions), never
// from the code under test.

#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <random>

#include "core/quaternion.h"

Q_DECLARE_METATYPE(glm::quat)

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Unit quaternion for a rotation of `angle` radians about the (normalised) axis, in double.
glm::quat axisAngle(double angle, double ax, double ay, double az) {
    const double n = std::sqrt(ax * ax + ay * ay + az * az);
    const double s = std::sin(angle / 2) / n;
    return glm::quat(float(std::cos(angle / 2)), float(ax * s), float(ay * s), float(az * s));
}

// Rotation angle (radians, [0, pi]) taking p to q: 2 atan2(|vec(conj(p) q)|, |w(conj(p) q)|),
// in double. The |w| makes q and -q the same rotation.
double angleBetween(const glm::quat& p, const glm::quat& q) {
    const double pw = p.w, px = -double(p.x), py = -double(p.y), pz = -double(p.z);
    const double qw = q.w, qx = q.x, qy = q.y, qz = q.z;
    const double w = pw * qw - px * qx - py * qy - pz * qz;
    const double x = pw * qx + px * qw + py * qz - pz * qy;
    const double y = pw * qy - px * qz + py * qw + pz * qx;
    const double z = pw * qz + px * qy - py * qx + pz * qw;
    return 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
}

double dot4(const glm::quat& a, const glm::quat& b) {
    return double(a.w) * b.w + double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z;
}

double length(const glm::quat& q) {
    return std::sqrt(dot4(q, q));
}

bool isFinite(const glm::quat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

bool near(const glm::quat& a, const glm::quat& b, double tol) {
    return std::abs(a.w - b.w) <= tol && std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol &&
           std::abs(a.z - b.z) <= tol;
}

QByteArray str(const glm::quat& q) {
    return QByteArray("(w ") + QByteArray::number(q.w, 'g', 9) + " x " +
           QByteArray::number(q.x, 'g', 9) + " y " + QByteArray::number(q.y, 'g', 9) + " z " +
           QByteArray::number(q.z, 'g', 9) + ")";
}

const float kTs[] = {0.0f, 1e-6f, 0.1f, 0.25f, 0.5f, 0.75f, 0.9f, 0.999999f, 1.0f};

// Rows shared by the slerp/nlerp robustness tests: pairs that break naive implementations.
void addPairRows() {
    QTest::addColumn<glm::quat>("a");
    QTest::addColumn<glm::quat>("b");
    const glm::quat id(1, 0, 0, 0);
    const glm::quat q = axisAngle(1.1, 0.3, -0.5, 0.8);
    QTest::newRow("equal-identity") << id << id;
    QTest::newRow("equal") << q << q;
    QTest::newRow("opposite-identity") << id << glm::quat(-1, 0, 0, 0);
    QTest::newRow("opposite") << q << -q;
    QTest::newRow("nearly-equal-1e-7") << id << glm::quat(1.0f, 1e-7f, 0.0f, 0.0f);
    QTest::newRow("nearly-equal-1e-7-general")
        << q << glm::quat(q.w, q.x + 1e-7f, q.y - 1e-7f, q.z);
    QTest::newRow("nearly-opposite-1e-7") << id << glm::quat(-1.0f, 1e-7f, 0.0f, 0.0f);
    QTest::newRow("dot-above-1") << glm::quat(1.0000001f, 0, 0, 0)
                                 << glm::quat(1.0000001f, 0, 0, 0);
    QTest::newRow("threshold-just-above") << id << axisAngle(2 * std::acos(0.99951), 0, 1, 0);
    QTest::newRow("threshold-just-below") << id << axisAngle(2 * std::acos(0.99949), 0, 1, 0);
    QTest::newRow("orthogonal-180deg") << id << glm::quat(0, 0, 0, 1);
    QTest::newRow("obtuse-dot<0") << q << -axisAngle(0.4, 1, 0, 0);
}

}  // namespace

class TestQuaternion : public QObject {
    Q_OBJECT
private slots:
    void normalizeSafe_data();
    void normalizeSafe();
    void slerpEndpoints_data() { addPairRows(); }
    void slerpEndpoints();
    void slerpUnitAndFinite_data() { addPairRows(); }
    void slerpUnitAndFinite();
    void slerpHandComputed_data();
    void slerpHandComputed();
    void slerpConstantAngularSpeed_data();
    void slerpConstantAngularSpeed();
    void slerpRandomPairs();
    void nlerpUnitAndFinite_data() { addPairRows(); }
    void nlerpUnitAndFinite();
    void nlerpShortestArc_data();
    void nlerpShortestArc();
};

void TestQuaternion::normalizeSafe_data() {
    QTest::addColumn<glm::quat>("in");
    QTest::addColumn<glm::quat>("expected");
    const glm::quat id(1, 0, 0, 0);
    QTest::newRow("identity") << id << id;
    QTest::newRow("scaled-w") << glm::quat(3, 0, 0, 0) << id;
    QTest::newRow("negative-kept") << glm::quat(-2, 0, 0, 0) << glm::quat(-1, 0, 0, 0);
    QTest::newRow("scaled-xyzw") << glm::quat(2, 2, 2, 2) << glm::quat(0.5f, 0.5f, 0.5f, 0.5f);
    QTest::newRow("3-4-0-0") << glm::quat(0, 3, 4, 0) << glm::quat(0, 0.6f, 0.8f, 0);
    QTest::newRow("tiny-but-fine") << glm::quat(0, 0, 1e-6f, 0) << glm::quat(0, 0, 1, 0);
    QTest::newRow("zero") << glm::quat(0, 0, 0, 0) << id;
    QTest::newRow("denormal") << glm::quat(0, 1e-40f, 0, 0) << id;
    QTest::newRow("nan") << glm::quat(kNaN, 0, 0, 0) << id;
    QTest::newRow("nan-xyz") << glm::quat(1, kNaN, kNaN, kNaN) << id;
    QTest::newRow("inf") << glm::quat(kInf, 0, 0, 0) << id;
    QTest::newRow("huge") << glm::quat(3e38f, 3e38f, 0, 0)
                          << glm::quat(0.70710678f, 0.70710678f, 0, 0);
}

void TestQuaternion::normalizeSafe() {
    QFETCH(glm::quat, in);
    QFETCH(glm::quat, expected);
    const glm::quat r = core::normalizeSafe(in);
    QVERIFY2(near(r, expected, 1e-7), str(r));
}

void TestQuaternion::slerpEndpoints() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    // After the shortest-arc flip the t = 1 end is b or -b; t = 0 is a itself (not -a).
    const glm::quat bSide = dot4(a, b) < 0 ? -b : b;
    const glm::quat an = glm::quat(a.w, a.x, a.y, a.z) / float(length(a));
    const glm::quat r0 = core::slerpShortest(a, b, 0.0f);
    const glm::quat r1 = core::slerpShortest(a, b, 1.0f);
    QVERIFY2(near(r0, an, 2e-7), str(r0));
    const glm::quat bn = bSide / float(length(bSide));
    // Exactly opposite inputs: after the flip b == a, so both ends are a.
    QVERIFY2(near(r1, bn, 2e-7), str(r1) + " vs " + str(bn));
}

void TestQuaternion::slerpUnitAndFinite() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    const double total = angleBetween(a, b);
    for (float t : kTs) {
        const glm::quat r = core::slerpShortest(a, b, t);
        QVERIFY2(isFinite(r), str(r));
        QVERIFY2(std::abs(length(r) - 1.0) < 1e-6, str(r));
        // Stays on the shortest arc: never further from a than the whole arc.
        QVERIFY2(angleBetween(a, r) <= total * t + 2e-6, str(r));
        QVERIFY2(dot4(r, a) >= 0.0, "result left a's hemisphere");
    }
}

void TestQuaternion::slerpHandComputed_data() {
    QTest::addColumn<glm::quat>("a");
    QTest::addColumn<glm::quat>("b");
    QTest::addColumn<float>("t");
    QTest::addColumn<glm::quat>("expected");
    const glm::quat id(1, 0, 0, 0);
    const float c45 = 0.70710678f;
    const glm::quat z90(c45, 0, 0, c45);                  // 90 deg about z
    const glm::quat z45(0.92387953f, 0, 0, 0.38268343f);  // 45 deg about z: cos/sin 22.5 deg
    QTest::newRow("z90-half") << id << z90 << 0.5f << z45;
    QTest::newRow("z90-negated-b-half") << id << -z90 << 0.5f << z45;
    QTest::newRow("negated-a-half") << -id << z90 << 0.5f << -z45;  // keeps a's sign
    QTest::newRow("z90-quarter") << id << z90 << 0.25f
                                 << glm::quat(0.98078528f, 0, 0, 0.19509032f);  // 22.5 deg
    // 180 deg about x to 180 deg about y, halfway: 180 deg about (x + y) / sqrt(2).
    QTest::newRow("x180-y180-half")
        << glm::quat(0, 1, 0, 0) << glm::quat(0, 0, 1, 0) << 0.5f << glm::quat(0, c45, c45, 0);
    // 350 deg about z is -10 deg: shortest arc from identity goes through -5 deg.
    QTest::newRow("wraparound-350deg") << id << glm::quat(-0.99619470f, 0, 0, 0.08715574f) << 0.5f
                                       << glm::quat(0.99904822f, 0, 0, -0.04361939f);
}

void TestQuaternion::slerpHandComputed() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    QFETCH(float, t);
    QFETCH(glm::quat, expected);
    const glm::quat r = core::slerpShortest(a, b, t);
    QVERIFY2(near(r, expected, 1e-6), str(r) + " expected " + str(expected));
}

void TestQuaternion::slerpConstantAngularSpeed_data() {
    QTest::addColumn<glm::quat>("a");
    QTest::addColumn<glm::quat>("b");
    QTest::newRow("small-0.1rad") << axisAngle(0.2, 1, 0, 0) << axisAngle(0.3, 1, 0, 0);
    QTest::newRow("general-1rad") << axisAngle(0.5, 1, 2, 3) << axisAngle(1.3, -1, 0.5, 0.2);
    QTest::newRow("large-3rad") << axisAngle(0.0, 0, 0, 1) << axisAngle(3.0, 0.2, 0.9, 0.1);
    QTest::newRow("near-180deg") << axisAngle(0.0, 0, 0, 1) << axisAngle(kPi - 1e-3, 0, 1, 0);
    QTest::newRow("via-sign-flip") << axisAngle(0.3, 0, 1, 0) << -axisAngle(2.0, 1, 0, 1);
    QTest::newRow("nlerp-branch") << axisAngle(0.0, 0, 0, 1) << axisAngle(0.05, 0, 1, 1);
}

void TestQuaternion::slerpConstantAngularSpeed() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    const double total = angleBetween(a, b);
    for (int i = 0; i <= 20; ++i) {
        const float t = float(i) / 20.0f;
        const glm::quat r = core::slerpShortest(a, b, t);
        // The nlerp branch (|dot| > 0.9995) deviates by <= 1.1e-6 rad; float rounding adds ~1e-7.
        QVERIFY2(std::abs(angleBetween(a, r) - t * total) < 3e-6,
                 QByteArray::number(angleBetween(a, r)) + " vs " + QByteArray::number(t * total));
        QVERIFY2(std::abs(angleBetween(r, b) - (1.0 - t) * total) < 3e-6, str(r));
    }
}

void TestQuaternion::slerpRandomPairs() {
    std::mt19937 rng(20261212);
    std::normal_distribution<double> n01;
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    auto randomQuat = [&] {
        // Normal components normalised: uniform on the 3-sphere.
        double w = n01(rng), x = n01(rng), y = n01(rng), z = n01(rng);
        const double l = std::sqrt(w * w + x * x + y * y + z * z);
        return glm::quat(float(w / l), float(x / l), float(y / l), float(z / l));
    };
    for (int i = 0; i < 2000; ++i) {
        const glm::quat a = randomQuat();
        // Every fourth pair is nearly parallel to exercise the nlerp branch.
        const glm::quat b =
            (i % 4 == 3) ? glm::quat(a.w + 1e-4f, a.x, a.y - 1e-4f, a.z) : randomQuat();
        const float t = u01(rng);
        const glm::quat r = core::slerpShortest(a, b, t);
        QVERIFY2(isFinite(r), str(r));
        QVERIFY(std::abs(length(r) - 1.0) < 1e-6);
        const double total = angleBetween(a, b);
        QVERIFY2(std::abs(angleBetween(a, r) - t * total) < 3e-6, QByteArray::number(i));
        QVERIFY2(std::abs(angleBetween(r, b) - (1.0 - t) * total) < 3e-6, QByteArray::number(i));
    }
}

void TestQuaternion::nlerpUnitAndFinite() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    const double total = angleBetween(a, b);
    for (float t : kTs) {
        const glm::quat r = core::nlerpShortest(a, b, t);
        QVERIFY2(isFinite(r), str(r));
        QVERIFY2(std::abs(length(r) - 1.0) < 1e-6, str(r));
        QVERIFY2(angleBetween(a, r) <= total + 2e-6, str(r));
        QVERIFY2(dot4(r, a) >= 0.0, "result left a's hemisphere");
    }
}

void TestQuaternion::nlerpShortestArc_data() {
    QTest::addColumn<glm::quat>("a");
    QTest::addColumn<glm::quat>("b");
    QTest::addColumn<float>("t");
    QTest::addColumn<glm::quat>("expected");
    const glm::quat id(1, 0, 0, 0);
    const float c45 = 0.70710678f;
    const glm::quat z90(c45, 0, 0, c45);
    const glm::quat z45(0.92387953f, 0, 0, 0.38268343f);
    // At t = 1/2 nlerp and slerp agree (symmetry): the bisector.
    QTest::newRow("half") << id << z90 << 0.5f << z45;
    QTest::newRow("half-flipped") << id << -z90 << 0.5f << z45;
    QTest::newRow("t0") << id << -z90 << 0.0f << id;
    QTest::newRow("t1-flipped") << id << -z90 << 1.0f << z90;
    // t = 1/4 of 90 deg: normalize(0.75 id + 0.25 z90) = (0.75 + 0.25 c, 0, 0, 0.25 c) / len.
    const double w = 0.75 + 0.25 * 0.70710678118654752, z = 0.25 * 0.70710678118654752;
    const double l = std::sqrt(w * w + z * z);
    QTest::newRow("quarter-flipped")
        << id << -z90 << 0.25f << glm::quat(float(w / l), 0, 0, float(z / l));
    QTest::newRow("opposite") << id << glm::quat(-1, 0, 0, 0) << 0.5f << id;
}

void TestQuaternion::nlerpShortestArc() {
    QFETCH(glm::quat, a);
    QFETCH(glm::quat, b);
    QFETCH(float, t);
    QFETCH(glm::quat, expected);
    const glm::quat r = core::nlerpShortest(a, b, t);
    QVERIFY2(near(r, expected, 1e-6), str(r) + " expected " + str(expected));
}

QTEST_APPLESS_MAIN(TestQuaternion)
#include "tst_quaternion.moc"
