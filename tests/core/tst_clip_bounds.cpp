// core::clipBounds(): the bounds of a character over a clip hold the mesh at every key and
// follow a clip that travels far from the bind pose.
#include <QtTest>

#include "core/clip_bounds.h"
#include "core/io/animation_io.h"
#include "core/skinning/reference_skinning.h"
#include "test_config.h"

namespace {

core::Character arm() {
    core::Report report;
    auto c = core::loadCharacter(SKIN_TEST_DATA_DIR "/arm.basemesh", report);
    if (!c) qFatal("%s", report.text().c_str());
    return std::move(*c);
}

bool inside(const core::Bounds& b, const glm::dvec3& p, double tolerance) {
    for (int i = 0; i < 3; ++i)
        if (p[i] < b.min[i] - tolerance || p[i] > b.max[i] + tolerance) return false;
    return true;
}

}  // namespace

class TestClipBounds : public QObject {
    Q_OBJECT

private slots:
    void holdsEveryKey() {
        const core::Character c = arm();
        core::Report report;
        const auto bend = core::io::readAnimationFile(SKIN_TEST_DATA_DIR "/arm_bend.animation",
                                                      c.skeleton.jointCount(), report);
        QVERIFY(bend);
        const core::Bounds b = core::clipBounds(c, *bend);
        std::vector<glm::dvec3> y;
        bool touchesMax = false;
        for (int k = 0; k < bend->frameCount(); ++k) {
            core::referenceSkinLbs(c.mesh, bend->key(k), y);
            for (const glm::dvec3& p : y) {
                QVERIFY(inside(b, p, 1e-5));
                touchesMax = touchesMax || std::abs(p.x - b.max.x) < 1e-5;
            }
        }
        QVERIFY(touchesMax);  // tight: some vertex lies on the box
    }

    // A clip that moves every joint 10 m along +z: the bounds cover both ends.
    void followsTravel() {
        const core::Character c = arm();
        core::RawAnimation raw;
        raw.keyRate = 25.0f;
        for (int k = 0; k < 100; ++k) {
            core::Pose pose = c.bindPose;
            for (glm::vec3& p : pose.positions) p.z += 10.0f * float(k) / 99.0f;
            raw.keys.push_back(pose);
        }
        core::Report report;
        const auto travel = core::buildAnimation(std::move(raw), report);
        QVERIFY(travel);
        const core::Bounds b = core::clipBounds(c, *travel, 8);
        QVERIFY(std::abs(b.min.z - c.mesh.boundsMin().z) < 1e-4f);
        QVERIFY(std::abs(b.max.z - (c.mesh.boundsMax().z + 10.0f)) <
                1e-4f);  // the last key is sampled
        QVERIFY(std::abs(b.min.x - c.mesh.boundsMin().x) < 1e-4f);
    }
};

QTEST_APPLESS_MAIN(TestClipBounds)
#include "tst_clip_bounds.moc"
