// Twist about the bone axis (core/analysis/twist.h) on hand-made rotations and chains:
// twistAbout() keeps a pure twist, drops a pure swing (a 180-degree one included) and
// recovers the twist of swing * twist; bone axes come from the children (their mean), the
// parent for a leaf, zero when every bone has zero length, and live in the joint's bind
// frame; a joint turned by a known angle about its bone reads that angle, with its sign,
// whatever the bind orientation and the parent's motion, and a swing reads 0; angles wrap
// into (-180, 180].

#include <QtTest>
#include <cmath>
#include <numbers>

#include "core/analysis/twist.h"

Q_DECLARE_METATYPE(glm::vec3)

using namespace core;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

glm::dquat axisAngle(double degrees, const glm::dvec3& axis) {
    return glm::angleAxis(degrees * kDeg, glm::normalize(axis));
}

// Same rotation (q or -q) to `tolerance` per component.
bool sameRotation(const glm::dquat& a, const glm::dquat& b, double tolerance = 1e-12) {
    const double s = glm::dot(a, b) < 0.0 ? -1.0 : 1.0;
    return std::abs(a.w - s * b.w) < tolerance && std::abs(a.x - s * b.x) < tolerance &&
           std::abs(a.y - s * b.y) < tolerance && std::abs(a.z - s * b.z) < tolerance;
}

glm::vec3 rotate(const glm::quat& q, const glm::vec3& v) {
    return q * v;
}

// A character on `parents` with bind positions and orientations as given, and a one
// triangle mesh on joint 0 (the twist needs no more of a mesh).
Character character(std::vector<int> parents, std::vector<glm::vec3> positions,
                    std::vector<glm::quat> orientations) {
    RawSkeleton rs;
    for (size_t j = 0; j < parents.size(); ++j) rs.names.push_back("j" + std::to_string(j));
    rs.parents = std::move(parents);
    Report report;
    std::optional<Skeleton> skeleton = buildSkeleton(rs, report);
    RawMesh raw;
    raw.influencesPerVertex = 1;
    for (const glm::vec3& p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}) {
        raw.positions.push_back(p);
        raw.uvs.push_back({0, 0});
        raw.influences.push_back(
            {0, 1.0f, rotate(glm::conjugate(orientations[0]), p - positions[0])});
    }
    raw.faceSizes = {3};
    raw.faceIndices = {0, 1, 2};
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), int(rs.names.size()), report);
    Pose bind(int(rs.names.size()));
    bind.positions = std::move(positions);
    bind.orientations = std::move(orientations);
    std::optional<Character> c =
        buildCharacter("twist", std::move(*skeleton), std::move(*mesh), bind, report);
    if (!c) qFatal("%s", report.text().c_str());
    return std::move(*c);
}

// A two-joint chain along a tilted direction with non-identity bind orientations: j0 at
// (0.2, 0.1, -0.3), j1 0.5 m further along kBoneDirection.
const glm::vec3 kBoneDirection = glm::normalize(glm::vec3(0.6f, 0.7f, -0.4f));
const glm::quat kBind0 = glm::normalize(glm::quat(0.8f, 0.1f, -0.5f, 0.3f));
const glm::quat kBind1 = glm::normalize(glm::quat(0.2f, 0.9f, 0.3f, -0.2f));

Character tiltedChain() {
    const glm::vec3 p0(0.2f, 0.1f, -0.3f);
    return character({-1, 0}, {p0, p0 + 0.5f * kBoneDirection}, {kBind0, kBind1});
}

// The bind pose with `motion` (a world rotation about j0) applied to the whole chain, then
// j1 turned by `local` in its own frame (world_1 = world_1 * local).
Pose posed(const Character& c, const glm::quat& motion, const glm::quat& local) {
    Pose pose = c.bindPose;
    const glm::vec3 pivot = pose.positions[0];
    pose.positions[1] = pivot + rotate(motion, pose.positions[1] - pivot);
    pose.orientations[0] = motion * pose.orientations[0];
    pose.orientations[1] = motion * pose.orientations[1] * local;
    return pose;
}

// j1's bone axis in its own bind frame (a leaf: the direction from its parent).
glm::vec3 localAxis1() {
    return rotate(glm::conjugate(kBind1), kBoneDirection);
}

// A unit vector perpendicular to `a`.
glm::vec3 perpendicular(const glm::vec3& a) {
    return glm::normalize(
        glm::cross(a, std::abs(a.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
}

// The difference of two angles on the circle, degrees.
double angleGap(double a, double b) {
    double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

}  // namespace

class TestTwist : public QObject {
    Q_OBJECT
private slots:
    void pureTwistIsKept();
    void pureSwingHasNoTwist();
    void swingTimesTwistRecomposes();
    void boneAxes_data();
    void boneAxes();
    void knownTwistOfAChain_data();
    void knownTwistOfAChain();
    void swingReadsZero();
    void wrapsInto180();
    void everyJointAtOnce();
};

void TestTwist::pureTwistIsKept() {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 2, -1));
    for (double degrees : {0.0, 30.0, -70.0, 179.0, 180.0}) {
        const glm::dquat q = axisAngle(degrees, axis);
        QVERIFY2(sameRotation(twistAbout(q, axis), q), qPrintable(QString::number(degrees)));
    }
}

void TestTwist::pureSwingHasNoTwist() {
    const glm::dvec3 axis(0, 0, 1);
    for (double degrees : {20.0, 90.0, 180.0}) {  // 180: q perpendicular to the axis
        const glm::dquat q = axisAngle(degrees, {1, 1, 0});
        QVERIFY(sameRotation(twistAbout(q, axis), glm::dquat(1, 0, 0, 0)));
    }
}

void TestTwist::swingTimesTwistRecomposes() {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.4, 0.8));
    const glm::dvec3 across = glm::normalize(glm::cross(axis, glm::dvec3(1, 0, 0)));
    const glm::dquat twist = axisAngle(110.0, axis);
    const glm::dquat swing = axisAngle(65.0, across);
    const glm::dquat q = swing * twist;
    const glm::dquat t = twistAbout(q, axis);
    QVERIFY(sameRotation(t, twist));
    // swing = q * conj(twist) is the swing back, a rotation about an axis across the bone.
    const glm::dquat s = q * glm::conjugate(t);
    QVERIFY(sameRotation(s, swing));
    QVERIFY(std::abs(glm::dot(glm::dvec3(s.x, s.y, s.z), axis)) < 1e-12);
}

void TestTwist::boneAxes_data() {
    QTest::addColumn<int>("joint");
    QTest::addColumn<glm::vec3>("expected");  // in the joint's bind frame
    // j0 at the origin with children j1 (+x) and j2 (+y, 2 m: each child weighs one);
    // j3 a child of j1 at j1's position (zero bone); bind orientations identity but j1's,
    // a quarter turn about z.
    QTest::newRow("mean-of-children") << 0 << glm::normalize(glm::vec3(1, 1, 0));
    QTest::newRow("zero-child-falls-back-to-parent") << 1 << glm::vec3(0, -1, 0);  // +x in j1
    QTest::newRow("leaf-from-parent") << 2 << glm::vec3(0, 1, 0);
    QTest::newRow("zero-bones-everywhere") << 3 << glm::vec3(0, 0, 0);  // no child, j1 at j3
}

void TestTwist::boneAxes() {
    QFETCH(int, joint);
    QFETCH(glm::vec3, expected);
    const glm::quat quarter = glm::angleAxis(float(std::numbers::pi / 2), glm::vec3(0, 0, 1));
    const glm::quat id(1, 0, 0, 0);
    const Character c = character({-1, 0, 0, 1}, {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {1, 0, 0}},
                                  {id, quarter, id, id});
    const std::vector<glm::dvec3> axes = core::boneAxes(c);
    QCOMPARE(axes.size(), size_t(4));
    QVERIFY2(glm::length(axes[size_t(joint)] - glm::dvec3(expected)) < 1e-6,
             qPrintable(QString("%1 %2 %3")
                            .arg(axes[size_t(joint)].x)
                            .arg(axes[size_t(joint)].y)
                            .arg(axes[size_t(joint)].z)));
}

void TestTwist::knownTwistOfAChain_data() {
    QTest::addColumn<double>("degrees");
    QTest::addColumn<bool>("moveParent");
    QTest::newRow("120") << 120.0 << false;
    QTest::newRow("-120") << -120.0 << false;
    QTest::newRow("45-parent-swung") << 45.0 << true;
    QTest::newRow("170-parent-swung") << 170.0 << true;
}

void TestTwist::knownTwistOfAChain() {
    QFETCH(double, degrees);
    QFETCH(bool, moveParent);
    const Character c = tiltedChain();
    const std::vector<glm::dvec3> axes = core::boneAxes(c);
    QVERIFY(glm::length(axes[1] - glm::dvec3(localAxis1())) < 1e-6);
    // Moving the whole chain (here a swing of j0 across its bone) changes no local rotation
    // of j1 and no twist of j0.
    const glm::quat motion =
        moveParent ? glm::angleAxis(0.9f, perpendicular(kBoneDirection)) : glm::quat(1, 0, 0, 0);
    const Pose pose = posed(c, motion, glm::angleAxis(float(degrees * kDeg), localAxis1()));
    const double twist = twistDegrees(c, axes, pose, 1);
    QVERIFY2(std::abs(twist - degrees) < 1e-3, qPrintable(QString::number(twist)));
    QVERIFY(std::abs(twistDegrees(c, axes, pose, 0)) < 1e-3);
}

void TestTwist::swingReadsZero() {
    const Character c = tiltedChain();
    const std::vector<glm::dvec3> axes = core::boneAxes(c);
    const glm::vec3 across = perpendicular(localAxis1());
    for (float degrees : {30.0f, 100.0f})
        QVERIFY(std::abs(twistDegrees(
                    c, axes,
                    posed(c, glm::quat(1, 0, 0, 0), glm::angleAxis(glm::radians(degrees), across)),
                    1)) < 1e-3);
}

void TestTwist::wrapsInto180() {
    const Character c = tiltedChain();
    const std::vector<glm::dvec3> axes = core::boneAxes(c);
    // 200 degrees one way is 160 the other; 180 reads +-180 (float rounding decides), and
    // nothing reads -180 or beyond; -q (the same rotation) reads the same.
    for (float degrees : {200.0f, 180.0f, -180.0f, 179.5f, 359.0f}) {
        const glm::quat local = glm::angleAxis(glm::radians(degrees), localAxis1());
        for (const glm::quat& q : {local, -local}) {
            const double twist = twistDegrees(c, axes, posed(c, glm::quat(1, 0, 0, 0), q), 1);
            QVERIFY(twist > -180.0 && twist <= 180.0);
            QVERIFY2(angleGap(twist, degrees) < 1e-3,
                     qPrintable(QString("%1 -> %2").arg(degrees).arg(twist)));
        }
    }
    const double t200 = twistDegrees(
        c, axes, posed(c, {1, 0, 0, 0}, glm::angleAxis(glm::radians(200.0f), localAxis1())), 1);
    QVERIFY(std::abs(t200 + 160.0) < 1e-3);
}

void TestTwist::everyJointAtOnce() {
    const Character c = tiltedChain();
    const std::vector<glm::dvec3> axes = core::boneAxes(c);
    const Pose pose = posed(c, {1, 0, 0, 0}, glm::angleAxis(glm::radians(75.0f), localAxis1()));
    std::vector<double> out(2, 99.0);
    twistDegrees(c, axes, pose, out);
    QCOMPARE(out[0], twistDegrees(c, axes, pose, 0));
    QCOMPARE(out[1], twistDegrees(c, axes, pose, 1));
    QVERIFY(std::abs(out[1] - 75.0) < 1e-3);
}

QTEST_APPLESS_MAIN(TestTwist)
#include "tst_twist.moc"
