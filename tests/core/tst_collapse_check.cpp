// Collapse detection (core/analysis/collapse_check.h): a tracker fed nothing finds nothing;
// a cylinder twisted 0 -> 180 -> 0 degrees gives linear blend a twist and a volume finding
// for the twisting joint at the 180-degree key and dual quaternions none; a zone is named
// after the joint that moved (either of a pair of siblings); findings read as documented;
// and on the shipped character the `twist` clip collapses both elbows under linear blend
// (forearm_l / forearm_r: twist > 90 degrees, zone loss > 30 % at ~2 s) and nothing under
// dual quaternions.

#include <QtTest>
#include <cmath>

#include "core/analysis/collapse_check.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/dqs.h"
#include "core/skinning/seed_form.h"
#include "cylinder_fixture.h"
#include "test_config.h"

using namespace core;

namespace {

const std::vector<float> kTwistKeys = {0, 45, 90, 135, 180, 135, 90, 45, 0};
constexpr double kPeakTime = 4.0 / 25.0;  // key 4 at 25 keys per second

std::unique_ptr<SkinningBackend> prepared(std::unique_ptr<SkinningBackend> b, const Character& c) {
    Report report;
    if (!b->prepare(c, report)) qFatal("%s", report.text().c_str());
    return b;
}

// Feeds `tracker` the clip at every key with `backend`'s output.
void feedKeys(CollapseTracker& tracker, SkinningBackend& backend, const Character& c,
              const Animation& clip) {
    Pose pose;
    std::vector<glm::vec3> positions(size_t(c.mesh.vertexCount()));
    for (int k = 0; k < clip.frameCount(); ++k) {
        sample(clip, clip.keyTime(k), SampleOptions{}, pose);
        if (!backend.skin(pose, positions, {})) qFatal("skin() failed");
        tracker.add(clip.keyTime(k), pose, positions);
    }
}

struct Tracked {
    std::vector<CollapseFinding> lbs, dqs;
};

Tracked trackBoth(const Character& c, const Animation& clip) {
    CollapseTracker lbs(c, kLbsSeedMethod), dqs(c, kDqsMethod);
    feedKeys(lbs, *prepared(makeCpuLbsSeedBackend(), c), c, clip);
    feedKeys(dqs, *prepared(makeCpuDqsBackend(), c), c, clip);
    return {lbs.findings(), dqs.findings()};
}

QByteArray describe(const Character& c, const std::vector<CollapseFinding>& findings) {
    std::string text;
    for (const CollapseFinding& f : findings) text += formatFinding(c, f) + "\n";
    return QByteArray::fromStdString(text);
}

const CollapseFinding* find(const std::vector<CollapseFinding>& findings, int joint,
                            CollapseKind kind) {
    for (const CollapseFinding& f : findings)
        if (f.joint == joint && f.kind == kind) return &f;
    return nullptr;
}

}  // namespace

class TestCollapseCheck : public QObject {
    Q_OBJECT
private slots:
    void nothingFedNothingFound();
    void twistedCylinderCollapsesUnderLinearBlendOnly();
    void zoneIsNamedAfterTheJointThatMoved_data();
    void zoneIsNamedAfterTheJointThatMoved();
    void lastFiguresFollowTheLastSample();
    void formatsAsDocumented();
    void shippedTwistClipCollapsesBothElbows();
    void shippedZonesAreBandsAtElbowsCupsAtShoulders();
    void shippedWalkHasNoFinding();
};

void TestCollapseCheck::nothingFedNothingFound() {
    const Character c = cylinder::make();
    const CollapseTracker tracker(c, kLbsSeedMethod);
    QVERIFY(tracker.findings().empty());
    QCOMPARE(tracker.lastTwist().size(), size_t(2));
    QCOMPARE(tracker.lastVolumeLoss().size(), size_t(2));
    for (double v : tracker.lastTwist()) QCOMPARE(v, 0.0);
}

void TestCollapseCheck::twistedCylinderCollapsesUnderLinearBlendOnly() {
    const Character c = cylinder::make();
    const Tracked t = trackBoth(c, cylinder::twistClip({}, 1, kTwistKeys));
    qInfo("linear blend:\n%s", describe(c, t.lbs).constData());
    QCOMPARE(t.lbs.size(), size_t(2));
    const CollapseFinding& twist = t.lbs[0];  // twist before volume
    QCOMPARE(twist.joint, 1);
    QVERIFY(twist.kind == CollapseKind::Twist);
    QVERIFY(std::abs(std::abs(twist.twistDegrees) - 180.0) < 1e-3);
    QVERIFY(std::abs(twist.time - kPeakTime) < 1e-9);
    const CollapseFinding& volume = t.lbs[1];
    QCOMPARE(volume.joint, 1);
    QVERIFY(volume.kind == CollapseKind::Volume);
    QCOMPARE(volume.otherJoint, 0);
    QVERIFY(std::abs(volume.time - kPeakTime) < 1e-9);
    QVERIFY(volume.volumeLoss > 0.9);
    QVERIFY(std::abs(std::abs(volume.twistDegrees) - 180.0) < 1e-3);
    QVERIFY2(t.dqs.empty(), describe(c, t.dqs).constData());
}

void TestCollapseCheck::zoneIsNamedAfterTheJointThatMoved_data() {
    QTest::addColumn<int>("twisting");
    QTest::addColumn<int>("other");
    QTest::newRow("second-sibling") << 2 << 1;
    QTest::newRow("first-sibling") << 1 << 2;
}

void TestCollapseCheck::zoneIsNamedAfterTheJointThatMoved() {
    // Siblings j1 / j2 under j0 share the blend; whichever of them twists is named.
    QFETCH(int, twisting);
    QFETCH(int, other);
    cylinder::Spec spec;
    spec.siblings = true;
    const Character c = cylinder::make(spec);
    const Tracked t = trackBoth(c, cylinder::twistClip(spec, twisting, kTwistKeys));
    const CollapseFinding* volume = find(t.lbs, twisting, CollapseKind::Volume);
    QVERIFY2(volume, describe(c, t.lbs).constData());
    QCOMPARE(volume->otherJoint, other);
    QVERIFY(!find(t.lbs, other, CollapseKind::Volume));
    QVERIFY(t.dqs.empty());
}

void TestCollapseCheck::lastFiguresFollowTheLastSample() {
    const Character c = cylinder::make();
    CollapseTracker tracker(c, kLbsSeedMethod);
    auto lbs = prepared(makeCpuLbsSeedBackend(), c);
    std::vector<glm::vec3> positions(size_t(c.mesh.vertexCount()));
    const Pose pose = cylinder::twisted({}, 1, 135.0f);
    QVERIFY(lbs->skin(pose, positions, {}));
    tracker.add(0.5, pose, positions);
    QVERIFY(std::abs(tracker.lastTwist()[1] - 135.0) < 1e-3);
    QCOMPARE(tracker.lastTwist()[0], 0.0);
    QVERIFY(tracker.lastVolumeLoss()[1] > 0.3);  // the zone is j1's: it moved
    QCOMPARE(tracker.lastVolumeLoss()[0], 0.0);
    // Back at the bind pose: nothing now, the worst kept.
    QVERIFY(lbs->skin(c.bindPose, positions, {}));
    tracker.add(1.0, c.bindPose, positions);
    QVERIFY(std::abs(tracker.lastTwist()[1]) < 1e-9);
    QVERIFY(std::abs(tracker.lastVolumeLoss()[1]) < 1e-5);
    QCOMPARE(tracker.findings().size(), size_t(2));
    QCOMPARE(tracker.findings()[0].time, 0.5);
}

void TestCollapseCheck::formatsAsDocumented() {
    const Character c = cylinder::make();
    CollapseFinding twist{1, CollapseKind::Twist, 2.0, 180.0, 0.0, -1};
    QCOMPARE(formatFinding(c, twist),
             std::string("j1: twist 180.0 deg at 2.000 s exceeds 90 deg (linear blend collapses)"));
    CollapseFinding volume{1, CollapseKind::Volume, 2.0, 180.0, 0.621, 0};
    QCOMPARE(formatFinding(c, volume),
             std::string("j1: blend zone with j0 loses 62.1 % volume at 2.000 s (> 30 %)"));
    CollapseFinding inverted{1, CollapseKind::Volume, 2.0, 180.0, 1.041, 0};
    QCOMPARE(formatFinding(c, inverted),
             std::string("j1: blend zone with j0 collapses through itself at 2.000 s (volume "
                         "-4.1 % of its bind volume)"));
}

void TestCollapseCheck::shippedTwistClipCollapsesBothElbows() {
    Report report;
    std::optional<Character> c = loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(c, report.text().c_str());
    std::optional<Animation> clip =
        io::readAnimationFile(SKIN_SHIPPED_DATA_DIR "/anim/twist.animation",
                              c->skeleton.jointCount(), report, c->skeleton.parents());
    QVERIFY2(clip, report.text().c_str());
    const Tracked t = trackBoth(*c, *clip);  // every key: 100 poses
    qInfo("linear blend:\n%sdual quaternion: %d findings", describe(*c, t.lbs).constData(),
          int(t.dqs.size()));
    for (const char* name : {"forearm_l", "forearm_r"}) {
        const int joint = c->skeleton.findJoint(name);
        const CollapseFinding* twist = find(t.lbs, joint, CollapseKind::Twist);
        const CollapseFinding* volume = find(t.lbs, joint, CollapseKind::Volume);
        QVERIFY2(twist && volume, name);
        QVERIFY(std::abs(twist->twistDegrees) > 170.0);
        QVERIFY(std::abs(twist->time - 2.0) <= 0.1);
        QVERIFY(volume->volumeLoss > 0.5);
        QVERIFY(std::abs(volume->time - 2.0) <= 0.1);
        // The elbow's zone: the forearm and the upper-arm twist joint beside it.
        QCOMPARE(c->skeleton.name(volume->otherJoint),
                 std::string(name[8] == 'l' ? "upperarm_twist_l" : "upperarm_twist_r"));
    }
    QCOMPARE(t.lbs.size(), size_t(4));  // nothing else moves in the clip
    QVERIFY2(t.dqs.empty(), describe(*c, t.dqs).constData());
}

// The shipped character's zones, by anatomy: the elbow zone (upper-arm twist joint /
// forearm) is a band around the arm; the shoulder zone (spine_03 / upper arm) a cup.
void TestCollapseCheck::shippedZonesAreBandsAtElbowsCupsAtShoulders() {
    Report report;
    std::optional<Character> c = loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(c, report.text().c_str());
    const VolumeMeter meter(*c);
    const auto zone = [&](const char* a, const char* b) -> const BlendZone* {
        const int ja = c->skeleton.findJoint(a), jb = c->skeleton.findJoint(b);
        for (const BlendZone& z : meter.zones())
            if ((z.jointA == ja && z.jointB == jb) || (z.jointA == jb && z.jointB == ja)) return &z;
        return nullptr;
    };
    for (const char* side : {"l", "r"}) {
        const std::string twist = std::string("upperarm_twist_") + side;
        const std::string forearm = std::string("forearm_") + side;
        const std::string upper = std::string("upperarm_") + side;
        const BlendZone* elbow = zone(twist.c_str(), forearm.c_str());
        const BlendZone* shoulder = zone("spine_03", upper.c_str());
        QVERIFY2(elbow && shoulder, side);
        QVERIFY2(elbow->band, side);
        QVERIFY2(!shoulder->band, side);
    }
}

// Arms hanging from the T-pose bind bend the shoulder cups (volume_change.h); no band
// collapses in a walk, under any method.
void TestCollapseCheck::shippedWalkHasNoFinding() {
    Report report;
    std::optional<Character> c = loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
    QVERIFY2(c, report.text().c_str());
    std::optional<Animation> clip =
        io::readAnimationFile(SKIN_SHIPPED_DATA_DIR "/anim/walk.animation",
                              c->skeleton.jointCount(), report, c->skeleton.parents());
    QVERIFY2(clip, report.text().c_str());
    const Tracked t = trackBoth(*c, *clip);
    QVERIFY2(t.lbs.empty(), describe(*c, t.lbs).constData());
    QVERIFY2(t.dqs.empty(), describe(*c, t.dqs).constData());
}

QTEST_APPLESS_MAIN(TestCollapseCheck)
#include "tst_collapse_check.moc"
