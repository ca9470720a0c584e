// The axis gizmo's layout without OpenGL (render/axis_gizmo.h): the world axes as the camera
// sees them (worked out from OrbitCamera's conventions: yaw 0 looks down -Z, positive yaw
// moves the eye towards +X), and the corner square it is drawn in.

#include <QtTest>
#include <glm/geometric.hpp>

#include "render/axis_gizmo.h"
#include "render/camera.h"

Q_DECLARE_METATYPE(glm::vec3)

namespace {

bool near(const glm::vec3& a, const glm::vec3& b) {
    return glm::length(a - b) < 1e-3f;
}

QString text(const glm::vec3& v) {
    return QStringLiteral("(%1, %2, %3)").arg(v.x).arg(v.y).arg(v.z);
}

}  // namespace

class TstAxisGizmo : public QObject {
    Q_OBJECT
private slots:
    void axesTurnWithTheCamera_data() {
        QTest::addColumn<float>("yaw");
        QTest::addColumn<float>("pitch");
        QTest::addColumn<glm::vec3>("x");
        QTest::addColumn<glm::vec3>("y");
        QTest::addColumn<glm::vec3>("z");
        // From +Z: X right, Y up, Z at the viewer.
        QTest::newRow("front") << 0.0f << 0.0f << glm::vec3(1, 0, 0) << glm::vec3(0, 1, 0)
                               << glm::vec3(0, 0, 1);
        // From +X: X at the viewer, Z to the left.
        QTest::newRow("side") << 90.0f << 0.0f << glm::vec3(0, 0, 1) << glm::vec3(0, 1, 0)
                              << glm::vec3(-1, 0, 0);
        // From -Z: X to the left, Z away.
        QTest::newRow("back") << 180.0f << 0.0f << glm::vec3(-1, 0, 0) << glm::vec3(0, 1, 0)
                              << glm::vec3(0, 0, -1);
        // From straight above (pitch 89): Y at the viewer, Z down the screen.
        QTest::newRow("top") << 0.0f << 89.0f << glm::vec3(1, 0, 0) << glm::vec3(0, 0.0175f, 1)
                             << glm::vec3(0, -1, 0.0175f);
    }
    void axesTurnWithTheCamera() {
        QFETCH(float, yaw);
        QFETCH(float, pitch);
        QFETCH(glm::vec3, x);
        QFETCH(glm::vec3, y);
        QFETCH(glm::vec3, z);
        render::OrbitCamera camera;
        camera.target = {3, -1, 2};  // only the rotation counts
        camera.yawDeg = yaw;
        camera.pitchDeg = pitch;
        const std::array<glm::vec3, 3> d = render::gizmoAxisDirections(camera.view());
        QVERIFY2(near(d[0], x), qPrintable(text(d[0])));
        QVERIFY2(near(d[1], glm::normalize(y)), qPrintable(text(d[1])));
        QVERIFY2(near(d[2], glm::normalize(z)), qPrintable(text(d[2])));
    }

    void squareSitsInTheLowerLeftCorner() {
        const render::GizmoRect big = render::axisGizmoRect(1600, 1000);  // 12 %, capped
        QCOMPARE(big.side, 120);
        QCOMPARE(big.x, 10);
        QCOMPARE(big.y, 10);
        const render::GizmoRect mid = render::axisGizmoRect(1200, 800);  // 96 px
        QCOMPARE(mid.side, 96);
        QCOMPARE(mid.x, 8);
        const render::GizmoRect small = render::axisGizmoRect(320, 240);  // at least 64
        QCOMPARE(small.side, 64);
        QCOMPARE(small.x, 5);
        QCOMPARE(small.y, 5);
        const render::GizmoRect tiny = render::axisGizmoRect(50, 40);  // never past the target
        QCOMPARE(tiny.side, 40);
        QCOMPARE(tiny.x, 3);
    }
};

QTEST_APPLESS_MAIN(TstAxisGizmo)
#include "tst_axis_gizmo.moc"
