// render/render_options.h without OpenGL: display mode names and the antialiasing a
// viewport picks by itself for a GL_RENDERER string.

#include <QtTest>

#include "render/render_options.h"

class TstRenderOptions : public QObject {
    Q_OBJECT

private slots:
    void displayModeNamesRoundTrip() {
        for (int m = 0; m <= int(render::DisplayMode::Scalar); ++m) {
            const auto mode = render::DisplayMode(m);
            QCOMPARE(render::displayModeFromString(render::toString(mode)), std::optional(mode));
        }
        QCOMPARE(render::displayModeFromString("sparkly"), std::nullopt);
    }

    void defaultSamples_data() {
        QTest::addColumn<QString>("renderer");
        QTest::addColumn<int>("samples");
        QTest::newRow("llvmpipe") << "llvmpipe (LLVM 15.0.6, 256 bits)" << 0;
        QTest::newRow("softpipe") << "softpipe" << 0;
        QTest::newRow("swiftshader") << "Google SwiftShader" << 0;
        QTest::newRow("nvidia") << "NVIDIA GeForce RTX 3060/PCIe/SSE2" << 4;
        QTest::newRow("radeon") << "AMD Radeon RX 6600 (radeonsi, navi23, LLVM 15.0.6)" << 4;
        QTest::newRow("intel") << "Mesa Intel(R) UHD Graphics 620 (KBL GT2)" << 4;
        QTest::newRow("unknown") << "" << 4;
    }

    void defaultSamples() {
        QFETCH(QString, renderer);
        QFETCH(int, samples);
        QCOMPARE(render::defaultSamplesFor(renderer.toStdString()), samples);
    }
};

QTEST_APPLESS_MAIN(TstRenderOptions)
#include "tst_render_options.moc"
