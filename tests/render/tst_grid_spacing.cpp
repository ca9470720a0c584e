// render::gridSpacing() without OpenGL: the ground grid's metric spacing from the character's
// size (1 m lines with 10 cm ones for a human, 10 cm / 1 cm for a 20 cm model), on values
// worked out by hand.

#include <QtTest>
#include <cmath>
#include <limits>

#include "render/grid_overlay.h"

namespace {

bool near(float a, float b) {
    return std::abs(a - b) <= 1e-5f * std::max(1.0f, std::abs(b));
}

}  // namespace

class TstGridSpacing : public QObject {
    Q_OBJECT
private slots:
    void spacingFollowsTheSize_data() {
        QTest::addColumn<float>("size");
        QTest::addColumn<float>("major");
        QTest::addColumn<float>("minor");
        QTest::addColumn<float>("halfExtent");
        // halfExtent: 2 x size rounded up to whole major cells.
        QTest::newRow("human 1.8 m") << 1.8f << 1.0f << 0.1f << 4.0f;  // 3.6 -> 4
        QTest::newRow("tiny 0.18 m") << 0.18f << 0.1f << 0.01f << 0.4f;
        QTest::newRow("exactly 1 m") << 1.0f << 1.0f << 0.1f << 2.0f;
        QTest::newRow("just under 1 m") << 0.999f << 0.1f << 0.01f << 2.0f;  // 19.98 cells -> 20
        QTest::newRow("exactly 10 m") << 10.0f << 10.0f << 1.0f << 20.0f;
        QTest::newRow("centimetre units 170") << 170.0f << 100.0f << 10.0f << 400.0f;
        QTest::newRow("a 3 mm part") << 0.003f << 0.001f << 0.0001f << 0.006f;
    }
    void spacingFollowsTheSize() {
        QFETCH(float, size);
        QFETCH(float, major);
        QFETCH(float, minor);
        QFETCH(float, halfExtent);
        const render::GridSpacing s = render::gridSpacing(size);
        QVERIFY2(near(s.major, major), qPrintable(QString::number(s.major)));
        QVERIFY2(near(s.minor, minor), qPrintable(QString::number(s.minor)));
        QVERIFY2(near(s.halfExtent, halfExtent), qPrintable(QString::number(s.halfExtent)));
        // Whatever the size: ten minor cells per major one, the grid wider than the character.
        QVERIFY(near(s.major, 10.0f * s.minor));
        QVERIFY(s.halfExtent >= 2.0f * size * 0.9999f);
    }

    void unusableSizesCountAsOneMetre() {
        const render::GridSpacing metre = render::gridSpacing(1.0f);
        for (float size : {0.0f, -2.0f, std::numeric_limits<float>::quiet_NaN(),
                           std::numeric_limits<float>::infinity()})
            QCOMPARE(render::gridSpacing(size), metre);
    }
};

QTEST_APPLESS_MAIN(TstGridSpacing)
#include "tst_grid_spacing.moc"
