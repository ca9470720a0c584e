// render::PointFraming, checked through OrbitCamera::project() (the projection the
// renderer uses): every point lands in the frame, the extreme ones touch the margin on the
// tighter axis from both sides (centred), the result fills the frame much more than the
// box fit does for an oblique view of a thin figure, feeding points in two batches gives
// the same camera as one, and nothing or a single point leaves the camera alone.

#include <QtTest>
#include <random>
#include <vector>

#include "render/camera.h"
#include "render/framing.h"

namespace {

// A stick figure: a tall thin cloud (1.8 m high, 0.5 m wide, 0.25 m deep) with arms.
std::vector<glm::vec3> figure() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec3> points;
    for (int i = 0; i < 2000; ++i) {
        const float h = 1.8f * u(rng);
        const float w = h > 1.3f && h < 1.45f ? 0.8f : 0.25f;
        points.push_back({(u(rng) - 0.5f) * w, h, (u(rng) - 0.5f) * 0.25f});
    }
    return points;
}

struct Extent {
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    bool allInside = true;
};

Extent extentOf(const render::OrbitCamera& c, const std::vector<glm::vec3>& points, int w, int h) {
    Extent e;
    for (const glm::vec3& p : points) {
        const glm::vec3 s = c.project(p, w, h);
        e.minX = std::min(e.minX, s.x);
        e.maxX = std::max(e.maxX, s.x);
        e.minY = std::min(e.minY, s.y);
        e.maxY = std::max(e.maxY, s.y);
        e.allInside =
            e.allInside && s.x >= 0 && s.x <= w && s.y >= 0 && s.y <= h && s.z > 0 && s.z < 1;
    }
    return e;
}

}  // namespace

class TstFraming : public QObject {
    Q_OBJECT
private slots:
    void nothingOrOnePointLeavesTheCamera() {
        render::OrbitCamera c;
        c.distance = 7.0f;
        render::PointFraming none(c, 1.5f);
        QVERIFY(none.empty());
        QVERIFY(!none.applyTo(c));
        QCOMPARE(c.distance, 7.0f);
        render::PointFraming one(c, 1.5f);
        const glm::vec3 p(1, 2, 3);
        one.add({&p, 1});
        QVERIFY(!one.applyTo(c));
        QCOMPARE(c.distance, 7.0f);
    }

    void fitsTightAndCentred_data() {
        QTest::addColumn<float>("yaw");
        QTest::addColumn<float>("pitch");
        QTest::addColumn<int>("width");
        QTest::addColumn<int>("height");
        QTest::newRow("oblique-wide") << 30.0f << 15.0f << 960 << 720;
        QTest::newRow("front-tall") << 0.0f << 0.0f << 400 << 900;
        QTest::newRow("from-above") << -70.0f << 60.0f << 800 << 500;
    }

    void fitsTightAndCentred() {
        QFETCH(float, yaw);
        QFETCH(float, pitch);
        QFETCH(int, width);
        QFETCH(int, height);
        const std::vector<glm::vec3> points = figure();
        render::OrbitCamera c;
        c.yawDeg = yaw;
        c.pitchDeg = pitch;
        const float margin = 1.05f;
        render::PointFraming framing(c, float(width) / height, margin);
        framing.add(points);
        QVERIFY(framing.applyTo(c));
        QCOMPARE(c.yawDeg, yaw);
        QCOMPARE(c.pitchDeg, pitch);
        const Extent e = extentOf(c, points, width, height);
        QVERIFY(e.allInside);
        // The tighter axis touches the margin border on both sides: 1/margin of the frame.
        const float fillX = (e.maxX - e.minX) / width, fillY = (e.maxY - e.minY) / height;
        const bool xTight = std::abs(fillX - 1.0f / margin) < 2e-3f;
        const bool yTight = std::abs(fillY - 1.0f / margin) < 2e-3f;
        QVERIFY2(xTight || yTight, qPrintable(QString("fill %1 x %2").arg(fillX).arg(fillY)));
        // Centred on both axes (the slack axis too).
        QVERIFY2(std::abs(e.minX - (width - e.maxX)) < 1.0f,
                 qPrintable(QString("%1 %2").arg(e.minX).arg(width - e.maxX)));
        QVERIFY2(std::abs(e.minY - (height - e.maxY)) < 1.0f,
                 qPrintable(QString("%1 %2").arg(e.minY).arg(height - e.maxY)));
    }

    void fillsMoreThanTheBoxFit() {
        const std::vector<glm::vec3> points = figure();
        glm::vec3 lo(1e9f), hi(-1e9f);
        for (const glm::vec3& p : points) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        render::OrbitCamera box, tight;
        box.yawDeg = tight.yawDeg = 30.0f;
        box.pitchDeg = tight.pitchDeg = 15.0f;
        box.frameAll(lo, hi, 960.0f / 720.0f);
        render::PointFraming framing(tight, 960.0f / 720.0f);
        framing.add(points);
        QVERIFY(framing.applyTo(tight));
        const Extent b = extentOf(box, points, 960, 720), t = extentOf(tight, points, 960, 720);
        const float boxHeight = b.maxY - b.minY, tightHeight = t.maxY - t.minY;
        QVERIFY2(tightHeight > 1.1f * boxHeight,
                 qPrintable(QString("%1 vs %2 px").arg(tightHeight).arg(boxHeight)));
    }

    void manyPointsKeepABoundedSample() {
        // 3 million points (a clip's 64 keys on a large mesh): a bounded sample is kept for
        // the centring, every point still lands in the frame, and the slack axis stays
        // centred to a few pixels.
        std::vector<glm::vec3> cloud = figure();
        std::vector<glm::vec3> many;
        many.reserve(3'000'000);
        while (many.size() < 3'000'000) many.insert(many.end(), cloud.begin(), cloud.end());
        render::OrbitCamera c;
        c.yawDeg = 30.0f;
        c.pitchDeg = 15.0f;
        render::PointFraming framing(c, 960.0f / 720.0f);
        framing.add(many);
        QVERIFY(framing.keptPointCount() <= render::PointFraming::kKeptPoints);
        QVERIFY(framing.keptPointCount() > render::PointFraming::kKeptPoints / 4);
        QVERIFY(framing.applyTo(c));
        const Extent e = extentOf(c, cloud, 960, 720);
        QVERIFY(e.allInside);
        QVERIFY2(std::abs(e.minX - (960 - e.maxX)) < 3.0f,
                 qPrintable(QString("%1 %2").arg(e.minX).arg(960 - e.maxX)));
    }

    void batchesGiveTheSameCamera() {
        const std::vector<glm::vec3> points = figure();
        render::OrbitCamera one, two;
        one.yawDeg = two.yawDeg = 40.0f;
        render::PointFraming whole(one, 1.3f), halves(two, 1.3f);
        whole.add(points);
        const std::span<const glm::vec3> all(points);
        halves.add(all.first(700));
        halves.add(all.subspan(700));
        QVERIFY(whole.applyTo(one) && halves.applyTo(two));
        QCOMPARE(one.target, two.target);
        QCOMPARE(one.distance, two.distance);
    }
};

QTEST_APPLESS_MAIN(TstFraming)
#include "tst_framing.moc"
