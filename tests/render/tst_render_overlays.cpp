// The orientation aids in offscreen images (each compared with the same render without it):
// the ground grid lies on y = 0 under the character and never over it, the axis gizmo's
// red, green and blue sit in the lower-left corner and turn with the camera, joint axes
// draw red, green and blue at the joints, bones are octahedra widest near their head, and
// joint names are written beside the joints.

#include <QRegion>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "gl_test_support.h"
#include "render/axis_gizmo.h"
#include "render/offscreen.h"
#include "test_config.h"

namespace {

constexpr int kW = 320, kH = 240;

int channelDiff(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

QRgb toRgb(const glm::vec3& c) {
    return qRgb(qRound(c.r * 255.0f), qRound(c.g * 255.0f), qRound(c.b * 255.0f));
}

// One channel ahead of the other two by `margin` (0 red, 1 green, 2 blue).
bool dominant(QRgb p, int channel, int margin) {
    const int c[3] = {qRed(p), qGreen(p), qBlue(p)};
    return c[channel] > c[(channel + 1) % 3] + margin && c[channel] > c[(channel + 2) % 3] + margin;
}

// The gizmo's pure colours (red, green, blue discs and lines), not their dark rims.
bool gizmoColour(QRgb p, int axis) {
    switch (axis) {
        case 0:
            return qRed(p) > 180 && qGreen(p) < 130 && qBlue(p) < 130;
        case 1:
            return qGreen(p) > 170 && qRed(p) < 170 && qBlue(p) < 120;
        default:
            return qBlue(p) > 200 && qRed(p) < 120 && qGreen(p) < 180;
    }
}

glm::vec2 screen(const render::OrbitCamera& camera, const glm::vec3& world) {
    return glm::vec2(camera.project(world, kW, kH));
}

}  // namespace

class TstRenderOverlays : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        std::string why;
        QVERIFY2(gltest::loadBentArm(0.3, m_arm, m_bent, &why), why.c_str());
        core::Report report;
        m_body =
            core::loadCharacter(std::string(SKIN_SHIPPED_DATA_DIR) + "/mesh/body.basemesh", report);
        QVERIFY2(m_body, report.text().c_str());
    }

    // The shipped body stands on y = 0: the grid shows around and below its feet, the
    // lines through the origin tinted (X red, Z blue), and the mesh hides it entirely.
    void gridLiesUnderTheCharacter() {
        render::RenderOptions options = baseOptions();
        render::OrbitCamera camera =
            render::frameCharacter(*m_body, m_body->bindPose, 30.0f, 20.0f, float(kW) / kH);
        camera.distance *= 1.8f;
        options.camera = camera;
        const QImage off = render(*m_body, m_body->bindPose, options);
        options.draw.grid = true;
        const QImage on = render(*m_body, m_body->bindPose, options);
        QVERIFY(!off.isNull() && !on.isNull());
        const QRgb background = toRgb(options.draw.background);
        float feetY = 0.0f;  // the lowest joint on screen (a toe)
        for (const glm::vec3& p : m_body->bindPose.positions)
            feetY = std::max(feetY, screen(camera, p).y);
        int grid = 0, overCharacter = 0, belowFeet = 0, darker = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                if (on.pixel(x, y) == off.pixel(x, y)) continue;
                ++grid;
                overCharacter += off.pixel(x, y) != background;
                belowFeet += y > feetY + 2.0f;
                darker += qGray(on.pixel(x, y)) < qGray(background);
            }
        QVERIFY2(grid > kW * kH / 100, qPrintable(QString::number(grid)));
        QCOMPARE(overCharacter, 0);
        QVERIFY2(belowFeet > 100, qPrintable(QString::number(belowFeet)));
        QCOMPARE(darker, 0);  // lines of light over the background
        // The world axes on the floor: (1, 0, 0) on the red X line, (0, 0, 1) on the blue Z one.
        for (const auto& [point, channel] : {std::pair{glm::vec3(1.0f, 0.0f, 0.0f), 0},
                                             std::pair{glm::vec3(0.0f, 0.0f, 1.0f), 2}}) {
            const glm::vec2 s = screen(camera, point);
            QVERIFY(off.pixel(int(s.x), int(s.y)) == background);  // not behind the body
            bool tinted = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    tinted =
                        tinted || dominant(on.pixel(int(s.x) + dx, int(s.y) + dy), channel, 25);
            QVERIFY2(tinted,
                     qPrintable(QStringLiteral("no axis colour at %1, %2").arg(s.x).arg(s.y)));
        }
    }

    void gizmoShowsTheAxesInTheCorner_data() {
        QTest::addColumn<float>("yaw");
        QTest::addColumn<int>("xSide");  // where red (X) lies from the centre: +1 right, -1 left
        QTest::newRow("front") << 0.0f << 1;
        QTest::newRow("back") << 180.0f << -1;
    }
    void gizmoShowsTheAxesInTheCorner() {
        QFETCH(float, yaw);
        QFETCH(int, xSide);
        render::RenderOptions options = baseOptions();
        render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_arm->bindPose, yaw, 0.0f, float(kW) / kH);
        camera.distance *= 3.0f;  // the arm small in the middle, the corner free
        options.camera = camera;
        const QImage off = render(*m_arm, m_arm->bindPose, options);
        options.draw.axisGizmo = true;
        const QImage on = render(*m_arm, m_arm->bindPose, options);
        const render::GizmoRect g = render::axisGizmoRect(kW, kH);
        const QRect square(g.x, kH - g.y - g.side, g.side, g.side);  // image rows run down
        std::array<int, 3> count{}, before{};
        std::array<QPointF, 3> sum{};
        int outside = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                if (!square.contains(x, y)) {
                    outside += on.pixel(x, y) != off.pixel(x, y);
                    continue;
                }
                for (int axis = 0; axis < 3; ++axis) {
                    before[size_t(axis)] += gizmoColour(off.pixel(x, y), axis);
                    if (!gizmoColour(on.pixel(x, y), axis)) continue;
                    ++count[size_t(axis)];
                    sum[size_t(axis)] += QPointF(x, y);
                }
            }
        QCOMPARE(outside, 0);
        const QPointF centre = QRectF(square).center();
        for (int axis = 0; axis < 3; ++axis) {
            QCOMPARE(before[size_t(axis)], 0);
            QVERIFY2(
                count[size_t(axis)] >= 15,
                qPrintable(QStringLiteral("axis %1: %2 px").arg(axis).arg(count[size_t(axis)])));
        }
        const QPointF red = sum[0] / count[0], green = sum[1] / count[1];
        QVERIFY2((red.x() - centre.x()) * xSide > 0.15 * g.side,
                 qPrintable(QStringLiteral("X at %1, centre %2").arg(red.x()).arg(centre.x())));
        QVERIFY2(centre.y() - green.y() > 0.15 * g.side,  // Y up the screen
                 qPrintable(QStringLiteral("Y at %1, centre %2").arg(green.y()).arg(centre.y())));
    }

    // Each joint's X, Y and Z lines, at most half its shortest bone long (the segments worked
    // out here from the pose): the elbow's red pixels lie along its X axis, green along Y,
    // blue along Z, and everything the axes change lies on one of the nine segments.
    void jointAxesDrawNearTheJoints() {
        render::RenderOptions options = baseOptions();
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_bent, 30.0f, 20.0f, float(kW) / kH);
        options.camera = camera;
        const QImage off = render(*m_arm, m_bent, options);
        options.draw.jointAxes = true;
        const QImage on = render(*m_arm, m_bent, options);
        const std::vector<glm::vec3>& p = m_bent.positions;
        const float upper = glm::length(p[1] - p[0]), fore = glm::length(p[2] - p[1]);
        const float lengths[3] = {0.5f * upper, 0.5f * std::min(upper, fore), 0.5f * fore};
        struct Segment {
            glm::vec2 a, b;
        };
        std::array<std::array<Segment, 3>, 3> segments;  // [joint][axis]
        for (size_t j = 0; j < 3; ++j)
            for (int axis = 0; axis < 3; ++axis) {
                glm::vec3 unit(0.0f);
                unit[axis] = 1.0f;
                const glm::vec3 end = p[j] + m_bent.orientations[j] * unit * lengths[j];
                segments[j][size_t(axis)] = {screen(camera, p[j]), screen(camera, end)};
            }
        auto distance = [](const Segment& s, const glm::vec2& q) {
            const glm::vec2 d = s.b - s.a;
            const float t = glm::dot(d, d) > 0
                                ? glm::clamp(glm::dot(q - s.a, d) / glm::dot(d, d), 0.0f, 1.0f)
                                : 0.0f;
            return glm::length(s.a + t * d - q);
        };
        std::array<int, 3> alongElbowAxis{};
        int offSegments = 0, changed = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                if (on.pixel(x, y) == off.pixel(x, y)) continue;
                ++changed;
                const glm::vec2 q(x + 0.5f, y + 0.5f);
                float nearest = 1e9f;
                for (const auto& joint : segments)
                    for (const Segment& s : joint) nearest = std::min(nearest, distance(s, q));
                offSegments += nearest > 3.0f;  // the line's half width and a pixel
                for (int axis = 0; axis < 3; ++axis)
                    alongElbowAxis[size_t(axis)] += distance(segments[1][size_t(axis)], q) < 1.5f &&
                                                    glm::length(q - segments[1][0].a) > 4.0f &&
                                                    dominant(on.pixel(x, y), axis, 30) &&
                                                    !dominant(off.pixel(x, y), axis, 30);
            }
        QVERIFY2(changed > 50, qPrintable(QString::number(changed)));
        QCOMPARE(offSegments, 0);
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY2(
                alongElbowAxis[size_t(axis)] >= 5,
                qPrintable(
                    QStringLiteral("axis %1: %2 px").arg(axis).arg(alongElbowAxis[size_t(axis)])));
    }

    // The straight arm seen from the side: a tenth of the way down the upper arm the bone
    // covers 3.5 % of its length either side of its line (it is at least that wide there, 10 %
    // or the cap of 1.6 % of the 3 m arm); a tenth before the elbow it does not (1.6 % at most).
    void bonesAreTaperedOctahedra() {
        render::RenderOptions options = baseOptions();
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_arm->bindPose, 0.0f, 0.0f, float(kW) / kH);
        options.camera = camera;
        options.draw.jointSizePx = 4.0f;  // dots small: the bone's own shape shows
        const QImage off = render(*m_arm, m_arm->bindPose, options);
        options.draw.skeleton = true;
        const QImage on = render(*m_arm, m_arm->bindPose, options);
        const glm::vec2 head = screen(camera, m_arm->bindPose.positions[0]);
        const glm::vec2 tail = screen(camera, m_arm->bindPose.positions[1]);
        const float length = glm::length(tail - head);
        QVERIFY2(length > 60.0f, qPrintable(QString::number(length)));
        const glm::vec2 along = (tail - head) / length, across(-along.y, along.x);
        for (float side : {-1.0f, 1.0f}) {
            const glm::vec2 wide =
                head + along * (0.1f * length) + across * (side * 0.035f * length);
            const glm::vec2 thin =
                head + along * (0.9f * length) + across * (side * 0.035f * length);
            const int wideDiff = channelDiff(on.pixel(int(wide.x), int(wide.y)),
                                             off.pixel(int(wide.x), int(wide.y)));
            const int thinDiff = channelDiff(on.pixel(int(thin.x), int(thin.y)),
                                             off.pixel(int(thin.x), int(thin.y)));
            QVERIFY2(wideDiff > 25, qPrintable(QString::number(wideDiff)));
            QVERIFY2(thinDiff <= 2, qPrintable(QString::number(thinDiff)));
        }
    }

    // RenderOptions::jointNames: light text right of each joint, nothing else changes much.
    void jointNamesAreWrittenBesideTheJoints() {
        render::RenderOptions options = baseOptions();
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_arm->bindPose, 0.0f, 30.0f, float(kW) / kH);
        options.camera = camera;
        const QImage off = render(*m_arm, m_arm->bindPose, options);
        options.jointNames = true;
        const QImage on = render(*m_arm, m_arm->bindPose, options);
        QRegion labels;
        for (int j = 0; j < m_arm->skeleton.jointCount(); ++j) {
            const glm::vec2 s = screen(camera, m_arm->bindPose.positions[size_t(j)]);
            const QRect beside(int(s.x) + 5, int(s.y) - 16, 60, 20);
            labels += beside;
            int changed = 0;
            for (int y = beside.top(); y <= beside.bottom(); ++y)
                for (int x = beside.left(); x <= beside.right(); ++x)
                    changed += channelDiff(on.pixel(x, y), off.pixel(x, y)) > 40;
            QVERIFY2(changed >= 15,
                     qPrintable(QStringLiteral("joint %1: %2 px").arg(j).arg(changed)));
        }
        int light = 0, elsewhere = 0;  // light text on its dark halo, and only there
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const bool changed = on.pixel(x, y) != off.pixel(x, y);
                light += changed && qGray(on.pixel(x, y)) > 180;
                elsewhere += changed && !labels.contains(QPoint(x, y));
            }
        QVERIFY2(light >= 20, qPrintable(QString::number(light)));
        QCOMPARE(elsewhere, 0);
    }

private:
    static render::RenderOptions baseOptions() {
        render::RenderOptions options;
        options.size = QSize(kW, kH);
        options.samples = 0;  // exact pixels: what differs is what the aid drew
        options.backend = "cpu-lbs-seed";
        return options;
    }

    QImage render(const core::Character& character, const core::Pose& pose,
                  const render::RenderOptions& options) {
        QImage image;
        QString error;
        if (!render::renderToImage(character, pose, options, image, &error))
            qWarning("%s", qPrintable(error));
        return image;
    }

    render::OffscreenContext m_context;
    std::optional<core::Character> m_arm;
    std::optional<core::Character> m_body;
    core::Pose m_bent;
};

SKIN_GL_TEST_MAIN(TstRenderOverlays)
#include "tst_render_overlays.moc"
