// render::OrbitCamera is pure math: frame-all keeps the whole box on screen, the target
// projects to the centre, pan moves the picture by the pixels asked, orbit clamps pitch.

#include <QtTest>

#include "render/camera.h"

class TstCamera : public QObject {
    Q_OBJECT

private slots:
    void defaultLooksDownMinusZ() {
        render::OrbitCamera c;
        QVERIFY(glm::length(c.forward() - glm::vec3(0, 0, -1)) < 1e-6f);
        QVERIFY(glm::length(c.up() - glm::vec3(0, 1, 0)) < 1e-6f);
        QVERIFY(c.eye().z > 0.0f);
    }

    void frameAllKeepsBoxInView_data() {
        QTest::addColumn<float>("yaw");
        QTest::addColumn<float>("pitch");
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::newRow("front-wide") << 0.0f << 0.0f << 800 << 400;
        QTest::newRow("angled-tall") << 35.0f << 20.0f << 300 << 900;
        QTest::newRow("below-square") << -120.0f << -60.0f << 500 << 500;
    }

    void frameAllKeepsBoxInView() {
        QFETCH(float, yaw);
        QFETCH(float, pitch);
        QFETCH(int, width);
        QFETCH(int, height);
        const glm::vec3 lo(-0.3f, 0.0f, -0.2f), hi(0.5f, 1.8f, 0.25f);
        render::OrbitCamera c;
        c.yawDeg = yaw;
        c.pitchDeg = pitch;
        c.frameAll(lo, hi, float(width) / height);
        const glm::vec3 centre = c.project(0.5f * (lo + hi), width, height);
        QVERIFY(std::abs(centre.x - width / 2.0f) < 0.01f &&
                std::abs(centre.y - height / 2.0f) < 0.01f);
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
            const glm::vec3 s = c.project(corner, width, height);
            QVERIFY2(
                s.x >= 0 && s.x <= width && s.y >= 0 && s.y <= height && s.z > 0 && s.z < 1,
                qPrintable(QString("corner %1 at %2 %3 %4").arg(i).arg(s.x).arg(s.y).arg(s.z)));
        }
    }

    void panMovesByPixels() {
        render::OrbitCamera c;
        c.yawDeg = 20.0f;
        c.pitchDeg = 10.0f;
        const glm::vec3 point(0.0f);
        const glm::vec3 before = c.project(point, 640, 480);
        c.pan(40.0f, -25.0f, 480.0f);  // drag right and up: the scene follows the mouse
        const glm::vec3 after = c.project(point, 640, 480);
        QVERIFY2(std::abs(after.x - before.x - 40.0f) < 0.05f,
                 qPrintable(QString::number(after.x - before.x)));
        QVERIFY2(std::abs(after.y - before.y + 25.0f) < 0.05f,
                 qPrintable(QString::number(after.y - before.y)));
    }

    void orbitClampsPitchAndZoomKeepsPositive() {
        render::OrbitCamera c;
        c.orbit(30.0f, 200.0f);
        QCOMPARE(c.pitchDeg, 89.0f);
        QCOMPARE(c.yawDeg, 30.0f);
        const float d = c.distance;
        c.zoom(2.0f);
        QCOMPARE(c.distance, d / 2.0f);
        c.zoom(0.0f);  // ignored
        c.zoom(-1.0f);
        QCOMPARE(c.distance, d / 2.0f);
        QVERIFY(std::isfinite(c.view()[0][0]));
    }

    void pointBehindEyeIsNotVisible() {
        render::OrbitCamera c;
        const glm::vec3 s = c.project(c.eye() - c.forward(), 100, 100);
        QVERIFY(s.z < 0.0f || s.z > 1.0f);
    }
};

QTEST_APPLESS_MAIN(TstCamera)
#include "tst_camera.moc"
