// render/color_ramps.h without OpenGL: the scalar display mode's two ramps at hand-computed
// points (the ends, stops, midpoints between stops, the clamp colours, the tolerance at the
// ends, NaN and degenerate ranges). tst_render_scalar checks the shader against them.

#include <QFile>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>

#include "render/color_ramps.h"
#include "test_config.h"

Q_DECLARE_METATYPE(glm::vec3)
Q_DECLARE_METATYPE(std::vector<int>)

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

glm::vec3 rgb8(int r, int g, int b) {
    return glm::vec3(r, g, b) / 255.0f;
}

QString text(const glm::vec3& c) {
    return QStringLiteral("(%1, %2, %3)")
        .arg(c.r, 0, 'f', 6)
        .arg(c.g, 0, 'f', 6)
        .arg(c.b, 0, 'f', 6);
}

bool near(const glm::vec3& a, const glm::vec3& b) {
    return std::abs(a.r - b.r) < 1e-5f && std::abs(a.g - b.g) < 1e-5f &&
           std::abs(a.b - b.b) < 1e-5f;
}

// Largest channel difference in 8-bit steps.
float distance255(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = glm::abs(a - b) * 255.0f;
    return std::max({d.r, d.g, d.b});
}

// The shipped body's parents, read from data_skinning/mesh/body.skeleton (one joint per
// line: its name, then its parent's index, -1 for the root).
std::vector<int> bodyParents() {
    QFile file(QStringLiteral(SKIN_SHIPPED_DATA_DIR "/mesh/body.skeleton"));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
    const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
    std::vector<int> parents;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QStringList fields = lines[i].split(' ', Qt::SkipEmptyParts);
        if (fields.size() >= 2) parents.push_back(fields[1].toInt());
    }
    return parents;
}

}  // namespace

class TstColorRamps : public QObject {
    Q_OBJECT

private slots:
    void sequential_data() {
        QTest::addColumn<float>("value");
        QTest::addColumn<float>("min");
        QTest::addColumn<float>("max");
        QTest::addColumn<glm::vec3>("expected");
        const glm::vec3 start{0.267004f, 0.004874f, 0.329415f};  // viridis stops 0, 5, 10
        const glm::vec3 middle{0.127568f, 0.566949f, 0.550556f};
        const glm::vec3 end{0.993248f, 0.906157f, 0.143936f};
        QTest::newRow("at-min") << 0.0f << 0.0f << 2.0f << start;
        QTest::newRow("below-min") << -1.0f << 0.0f << 2.0f << start;
        QTest::newRow("middle") << 1.0f << 0.0f << 2.0f << middle;
        QTest::newRow("at-max") << 2.0f << 0.0f << 2.0f << end;
        // t = 0.25: halfway between stops 2 (0.2) and 3 (0.3).
        QTest::newRow("quarter") << 0.5f << 0.0f << 2.0f
                                 << glm::vec3(0.2303455f, 0.318506f, 0.54155f);
        QTest::newRow("offset-range") << 0.03f << 0.01f << 0.05f << middle;
        QTest::newRow("above-max") << 2.1f << 0.0f << 2.0f << render::kScalarAboveMaxColor;
        QTest::newRow("far-above-max") << 1e9f << 0.0f << 2.0f << render::kScalarAboveMaxColor;
        // Within kScalarClampTolerance * 2 = 2e-4 of max: still the ramp's end; beyond: clamped.
        QTest::newRow("max-plus-rounding") << 2.0001f << 0.0f << 2.0f << end;
        QTest::newRow("max-plus-tolerance")
            << 2.0003f << 0.0f << 2.0f << render::kScalarAboveMaxColor;
        QTest::newRow("nan") << kNaN << 0.0f << 2.0f << render::kNoScalarColor;
        QTest::newRow("empty-range-at") << 1.0f << 1.0f << 1.0f << start;
        QTest::newRow("empty-range-above") << 1.5f << 1.0f << 1.0f << render::kScalarAboveMaxColor;
    }

    void sequential() {
        QFETCH(float, value);
        QFETCH(float, min);
        QFETCH(float, max);
        QFETCH(glm::vec3, expected);
        const glm::vec3 got = render::sequentialScalarColor(value, min, max);
        QVERIFY2(near(got, expected), qPrintable(text(got) + " != " + text(expected)));
    }

    void diverging_data() {
        QTest::addColumn<float>("value");
        QTest::addColumn<float>("min");
        QTest::addColumn<float>("max");
        QTest::addColumn<glm::vec3>("expected");
        // An asymmetric legend: each half scales to its own end.
        QTest::newRow("zero") << 0.0f << -1.0f << 2.0f << rgb8(247, 247, 247);
        QTest::newRow("at-min") << -1.0f << -1.0f << 2.0f << rgb8(33, 102, 172);
        QTest::newRow("at-max") << 2.0f << -1.0f << 2.0f << rgb8(178, 24, 43);
        QTest::newRow("half-min") << -0.5f << -1.0f << 2.0f << rgb8(146, 197, 222);
        QTest::newRow("half-max") << 1.0f << -1.0f << 2.0f << rgb8(244, 165, 130);
        QTest::newRow("quarter-min") << -0.25f << -1.0f << 2.0f << rgb8(209, 229, 240);
        // u = 0.125: halfway between #f7f7f7 and #fddbc7.
        QTest::newRow("eighth-max") << 0.25f << -1.0f << 2.0f << rgb8(250, 233, 223);
        QTest::newRow("below-min") << -1.5f << -1.0f << 2.0f << render::kDivergingBelowMinColor;
        QTest::newRow("above-max") << 2.5f << -1.0f << 2.0f << render::kDivergingAboveMaxColor;
        QTest::newRow("min-minus-rounding") << -1.0001f << -1.0f << 2.0f << rgb8(33, 102, 172);
        QTest::newRow("min-minus-tolerance")
            << -1.0003f << -1.0f << 2.0f << render::kDivergingBelowMinColor;
        QTest::newRow("nan") << kNaN << -1.0f << 1.0f << render::kNoScalarColor;
        // A one-sided legend (min = 0): no division by zero, negatives are below it.
        QTest::newRow("one-sided-zero") << 0.0f << 0.0f << 1.0f << rgb8(247, 247, 247);
        QTest::newRow("one-sided-negative")
            << -0.1f << 0.0f << 1.0f << render::kDivergingBelowMinColor;
    }

    void diverging() {
        QFETCH(float, value);
        QFETCH(float, min);
        QFETCH(float, max);
        QFETCH(glm::vec3, expected);
        const glm::vec3 got = render::divergingScalarColor(value, min, max);
        QVERIFY2(near(got, expected), qPrintable(text(got) + " != " + text(expected)));
    }

    // The clamp colours read as different from the ends they lie beyond, and the
    // no-field grey from both ramps.
    void clampColoursAreDistinct() {
        QVERIFY(distance255(render::kScalarAboveMaxColor,
                            render::sequentialScalarColor(1.0f, 0.0f, 1.0f)) > 60);
        QVERIFY(distance255(render::kScalarAboveMaxColor,
                            render::sequentialScalarColor(0.0f, 0.0f, 1.0f)) > 60);
        QVERIFY(distance255(render::kDivergingBelowMinColor,
                            render::divergingScalarColor(-1.0f, -1.0f, 1.0f)) > 50);
        QVERIFY(distance255(render::kDivergingAboveMaxColor,
                            render::divergingScalarColor(1.0f, -1.0f, 1.0f)) > 50);
        QVERIFY(distance255(render::kNoScalarColor,
                            render::divergingScalarColor(0.0f, -1.0f, 1.0f)) > 100);
        for (int i = 0; i <= 100; ++i)
            QVERIFY(distance255(render::kNoScalarColor,
                                render::sequentialScalarColor(i / 100.0f, 0.0f, 1.0f)) > 20);
    }

    // Both ramps are continuous inside the range: neighbouring values differ by little.
    // The dominant-joint palette: a joint's colour differs from its parent's, its
    // grandparent's and every sibling's, on a hand-made tree and on the shipped body's 62
    // joints (parents read from its .skeleton file here, not from the code under test).
    void jointPaletteSeparatesNeighbours_data() {
        QTest::addColumn<std::vector<int>>("parents");
        // root; a hand (1) with five fingers (2..6) of two joints each (7..11).
        QTest::newRow("hand") << std::vector<int>{-1, 0, 1, 1, 1, 1, 1, 2, 3, 4, 5, 6};
        QTest::newRow("chain") << std::vector<int>{-1, 0, 1, 2, 3, 4, 5, 6, 7};
        QTest::newRow("body") << bodyParents();
    }

    void jointPaletteSeparatesNeighbours() {
        QFETCH(std::vector<int>, parents);
        QVERIFY(!parents.empty());
        const std::vector<glm::vec3> colors = render::jointColors(parents);
        QCOMPARE(colors.size(), parents.size());
        for (size_t j = 0; j < parents.size(); ++j) {
            const int parent = parents[j];
            std::vector<int> neighbours;
            if (parent >= 0) neighbours.push_back(parent);
            if (parent >= 0 && parents[size_t(parent)] >= 0)
                neighbours.push_back(parents[size_t(parent)]);
            for (size_t s = 0; s < parents.size(); ++s)
                if (s != j && parents[s] == parent) neighbours.push_back(int(s));
            for (int n : neighbours)
                QVERIFY2(distance255(colors[j], colors[size_t(n)]) > 40,
                         qPrintable(QStringLiteral("joints %1 and %2").arg(j).arg(n)));
        }
    }

    void rampsAreContinuous() {
        for (int i = 0; i < 1000; ++i) {
            const float a = i / 1000.0f, b = (i + 1) / 1000.0f;
            QVERIFY(distance255(render::sequentialScalarColor(a, 0.0f, 1.0f),
                                render::sequentialScalarColor(b, 0.0f, 1.0f)) < 1.5f);
            QVERIFY(distance255(render::divergingScalarColor(2 * a - 1, -1.0f, 1.0f),
                                render::divergingScalarColor(2 * b - 1, -1.0f, 1.0f)) < 2.0f);
        }
    }
};

QTEST_APPLESS_MAIN(TstColorRamps)
#include "tst_color_ramps.moc"
