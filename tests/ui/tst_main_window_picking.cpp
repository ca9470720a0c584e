// Clicking the mesh with the skeleton hidden, checked against the image itself: on the
// shipped body walking, every pixel well inside the drawn mesh (its 5x5 neighbourhood all
// mesh) must pick a vertex, and every pixel well inside the background none. The image
// comes from the GPU backend; picking casts a ray against the CPU twin's mesh: two
// evaluations that must agree wherever the answer is not a silhouette's pixel.

#include <QApplication>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include "test_config.h"
#include "ui/body_window.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/view_overlays.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

bool isBackground(QRgb pixel, QRgb background) {
    return std::abs(qRed(pixel) - qRed(background)) + std::abs(qGreen(pixel) - qGreen(background)) +
               std::abs(qBlue(pixel) - qBlue(background)) <
           12;
}

// -1: every pixel of the 5x5 block around (x, y) is background, 1: none is, 0: mixed.
int blockKind(const QImage& image, int x, int y, QRgb background) {
    int inside = 0, outside = 0;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
            (isBackground(image.pixel(x + dx, y + dy), background) ? outside : inside)++;
    return inside == 25 ? 1 : outside == 25 ? -1 : 0;
}

}  // namespace

class TestMainWindowPicking : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void everyMeshPixelPicksAVertex_data();
    void everyMeshPixelPicksAVertex();

private:
    QTemporaryDir m_settingsDir;
};

void TestMainWindowPicking::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_picking"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindowPicking::everyMeshPixelPicksAVertex_data() {
    QTest::addColumn<double>("time");
    QTest::addColumn<float>("yaw");
    QTest::newRow("walk-0.5s-front") << 0.5 << 0.0f;
    QTest::newRow("walk-1.1s-side") << 1.1 << 80.0f;
}

void TestMainWindowPicking::everyMeshPixelPicksAVertex() {
    QFETCH(double, time);
    QFETCH(float, yaw);
    ui::MainWindow window;
    QVERIFY(showBodyWalking(window));
    ui::Session& session = *window.session();
    session.setPlaying(false);
    session.setTime(time);
    session.setSkeletonVisible(false);
    session.overlays()->setGridVisible(false);
    session.overlays()->setAxisGizmoVisible(false);
    ui::ViewportWidget* viewport = window.viewport();
    render::OrbitCamera camera = viewport->camera();
    camera.yawDeg = yaw;
    viewport->setCamera(camera);
    viewport->frameAll();
    QTest::qWait(50);
    const QImage image = viewport->grabFramebuffer();
    QVERIFY(!image.isNull());
    const double dpr = viewport->devicePixelRatioF();
    const QRgb background = image.pixel(2, image.height() - 3);
    int meshPixels = 0, emptyPixels = 0;
    QStringList misses;
    for (int y = 4; y < image.height() - 4; y += 9) {
        for (int x = 4; x < image.width() - 4; x += 9) {
            const int kind = blockKind(image, x, y, background);
            if (kind == 0) continue;
            const int vertex = viewport->vertexAt(QPoint(int(x / dpr), int(y / dpr)));
            if (kind == 1) {
                ++meshPixels;
                if (vertex < 0) misses << QStringLiteral("(%1,%2) mesh, no vertex").arg(x).arg(y);
            } else {
                ++emptyPixels;
                if (vertex >= 0)
                    misses << QStringLiteral("(%1,%2) empty, vertex %3").arg(x).arg(y).arg(vertex);
            }
        }
    }
    QVERIFY2(meshPixels > 150, qPrintable(QString::number(meshPixels)));
    QVERIFY2(emptyPixels > 150, qPrintable(QString::number(emptyPixels)));
    QVERIFY2(misses.isEmpty(), qPrintable(QStringLiteral("%1 of %2: %3")
                                              .arg(misses.size())
                                              .arg(meshPixels + emptyPixels)
                                              .arg(misses.mid(0, 12).join(QStringLiteral("; ")))));
}

SKIN_WINDOW_TEST_MAIN(TestMainWindowPicking)
#include "tst_main_window_picking.moc"
