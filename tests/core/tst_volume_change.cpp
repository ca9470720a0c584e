// Local volume change (core/analysis/volume_change.h) on a skinned cylinder whose figures
// follow from geometry: its one blend zone (vertex count and bind volume by formula, the
// inward winding flipped once), a rigid motion changes nothing, a uniform scale s gives
// log2(s^2) per vertex and a loss of 1 - s^3, a collapse to a point gives the floor, and
// twisted by 180 degrees linear blend collapses the zone while dual quaternions keep it.

#include <QtTest>
#include <cmath>
#include <numbers>

#include "core/analysis/volume_change.h"
#include "core/skinning/dqs.h"
#include "core/skinning/seed_form.h"
#include "cylinder_fixture.h"

using namespace core;

namespace {

// Rings 11 .. 28 have both weights >= 0.05 (x = 0.575 .. 1.425, weight 0.075 .. 0.925).
constexpr int kZoneRings = 18;
constexpr int kZoneVertices = kZoneRings * cylinder::kSegments;

// The zone's volume by geometry: its faces are planar rectangles at distance
// R cos(pi / N) from the axis, where the zone's centroid lies, so the tetrahedra to it sum
// to (1/3) * area * distance = (1/3) N R^2 sin(2 pi / N) L over the zone's length L.
double zoneBindVolume() {
    const double n = cylinder::kSegments, r = cylinder::kRadius;
    const double length = (kZoneRings - 1) * double(cylinder::kRingSpacing);
    return n * r * r * std::sin(2.0 * std::numbers::pi / n) * length / 3.0;
}

std::vector<glm::vec3> skinWith(std::unique_ptr<SkinningBackend> backend, const Character& c,
                                const Pose& pose) {
    Report report;
    if (!backend->prepare(c, report)) qFatal("%s", report.text().c_str());
    std::vector<glm::vec3> out(size_t(c.mesh.vertexCount()));
    if (!backend->skin(pose, out, {})) qFatal("skin() failed");
    return out;
}

std::vector<glm::vec3> transformed(std::span<const glm::vec3> p, const glm::quat& q, float scale,
                                   const glm::vec3& t) {
    std::vector<glm::vec3> out;
    for (const glm::vec3& v : p) out.push_back(q * (scale * v) + t);
    return out;
}

double zoneLoss(const VolumeMeter& meter, std::span<const glm::vec3> deformed) {
    std::vector<double> loss(meter.zones().size());
    meter.measureZones(deformed, loss);
    return loss.at(0);
}

}  // namespace

class TestVolumeChange : public QObject {
    Q_OBJECT
private slots:
    void defaultMeterIsEmpty();
    void smallZonesAreLeftOut();
    void theCylinderHasOneZone();
    void rigidMotionChangesNothing();
    void uniformScale();
    void collapseToAPointGivesTheFloor();
    void twistCollapsesLinearBlendOnly();
};

void TestVolumeChange::defaultMeterIsEmpty() {
    const VolumeMeter meter;
    QCOMPARE(meter.vertexCount(), 0);
    QVERIFY(meter.zones().empty());
    meter.measureVertices({}, {});
    meter.measureZones({}, {});
}

void TestVolumeChange::smallZonesAreLeftOut() {
    // A steep ramp blends rings 20 and 21 only (x = 1.025, 1.075: weights 0.25, 0.75).
    const auto zonesWith = [](int segments, float rampEnd) {
        cylinder::Spec spec;
        spec.segments = segments;
        spec.rampBegin = 1.0f;
        spec.rampEnd = rampEnd;
        return VolumeMeter(cylinder::make(spec)).zones().size();
    };
    QCOMPARE(zonesWith(3, 1.1f), size_t(0));  // 6 vertices: fewer than 8
    QCOMPARE(zonesWith(4, 1.1f), size_t(1));  // 8 vertices
    // One ring blended (ramp 1.0 .. 1.05: ring 20 only): 12 vertices but no triangle, so
    // no volume.
    QCOMPARE(zonesWith(12, 1.05f), size_t(0));
}

void TestVolumeChange::theCylinderHasOneZone() {
    cylinder::Spec spec;
    spec.isolatedVertex = true;  // blended too, but in no triangle: not in the zone
    const Character c = cylinder::make(spec);
    const VolumeMeter meter(c);
    QCOMPARE(meter.vertexCount(), c.mesh.vertexCount());
    QCOMPARE(meter.zones().size(), size_t(1));
    const BlendZone& zone = meter.zones()[0];
    QCOMPARE(zone.jointA, 0);
    QCOMPARE(zone.jointB, 1);
    QCOMPARE(zone.vertexCount, kZoneVertices);
    // The faces wind inwards (their normals point at the axis): the sign was flipped.
    qInfo("zone bind volume %.9f m^3, by formula %.9f", zone.bindVolume, zoneBindVolume());
    QVERIFY(std::abs(zone.bindVolume - zoneBindVolume()) < 1e-6 * zoneBindVolume());
    // And the bind shape measures as unchanged, the isolated vertex as 0.
    std::vector<float> logRatio(size_t(c.mesh.vertexCount()), 1.0f);
    meter.measureVertices(c.mesh.positions(), logRatio);
    for (float l : logRatio) QCOMPARE(l, 0.0f);
    QCOMPARE(zoneLoss(meter, c.mesh.positions()), 0.0);
}

void TestVolumeChange::rigidMotionChangesNothing() {
    const Character c = cylinder::make();
    const VolumeMeter meter(c);
    const glm::quat q = glm::angleAxis(1.1f, glm::normalize(glm::vec3(0.3f, -1.0f, 0.5f)));
    const std::vector<glm::vec3> moved =
        transformed(c.mesh.positions(), q, 1.0f, glm::vec3(0.4f, -2.0f, 1.5f));
    std::vector<float> logRatio(moved.size());
    meter.measureVertices(moved, logRatio);
    for (float l : logRatio) QVERIFY2(std::abs(l) < 1e-5f, qPrintable(QString::number(l)));
    QVERIFY(std::abs(zoneLoss(meter, moved)) < 1e-5);
}

void TestVolumeChange::uniformScale() {
    const Character c = cylinder::make();
    const VolumeMeter meter(c);
    for (float s : {0.5f, 1.5f}) {
        const std::vector<glm::vec3> scaled =
            transformed(c.mesh.positions(), glm::quat(1, 0, 0, 0), s, glm::vec3(0.2f, 0.1f, 0));
        std::vector<float> logRatio(scaled.size());
        meter.measureVertices(scaled, logRatio);
        const float expected = std::log2(s * s);  // areas scale by s^2
        for (float l : logRatio) QVERIFY(std::abs(l - expected) < 1e-5f);
        const double loss = zoneLoss(meter, scaled);
        QVERIFY2(std::abs(loss - (1.0 - double(s) * s * s)) < 1e-5,
                 qPrintable(QString::number(loss)));
    }
}

void TestVolumeChange::collapseToAPointGivesTheFloor() {
    const Character c = cylinder::make();
    const VolumeMeter meter(c);
    const std::vector<glm::vec3> point(size_t(c.mesh.vertexCount()), glm::vec3(1, 2, 3));
    std::vector<float> logRatio(point.size());
    meter.measureVertices(point, logRatio);
    for (float l : logRatio) QCOMPARE(l, kCollapsedLogRatio);
    QCOMPARE(zoneLoss(meter, point), 1.0);
}

void TestVolumeChange::twistCollapsesLinearBlendOnly() {
    // Under linear blend at 180 degrees a ring of weight w shrinks to |1 - 2 w| of its
    // radius (the candy wrapper); with the linear ramp the band's tetrahedra to its centroid
    // then sum to ~0 (pi int r^2 dx minus the end cones, both pi R^2 L 0.85^2 / 3 in the
    // continuum). Dual quaternions turn each ring by w * 180 degrees and keep its radius.
    const Character c = cylinder::make();
    const VolumeMeter meter(c);
    const Pose pose = cylinder::twisted({}, 1, 180.0f);
    const double lbs = zoneLoss(meter, skinWith(makeCpuLbsSeedBackend(), c, pose));
    const double dqs = zoneLoss(meter, skinWith(makeCpuDqsBackend(), c, pose));
    qInfo("zone loss at 180 degrees: linear blend %.4f, dual quaternion %.4f", lbs, dqs);
    QVERIFY(lbs > 0.9 && lbs < 1.1);
    QVERIFY(std::abs(dqs) < 0.05);
    // And a quarter turn loses less than the half turn under linear blend.
    const double quarter =
        zoneLoss(meter, skinWith(makeCpuLbsSeedBackend(), c, cylinder::twisted({}, 1, 90.0f)));
    QVERIFY(quarter > 0.1 && quarter < lbs);
}

QTEST_APPLESS_MAIN(TestVolumeChange)
#include "tst_volume_change.moc"
