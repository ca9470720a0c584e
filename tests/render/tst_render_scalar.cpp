// DisplayMode::Scalar and the ghost wireframe, rendered offscreen (render::renderToImage,
// so RenderOptions::draw carries them) and through one Renderer (the viewport's path), for
// a CPU backend, the in-shader GPU backends and the compute backend:
//   - a uniform field draws every mesh pixel in the CPU ramp's colour (unlit): ramp
//     middle and ends, above max, below min, both diverging ends and white;
//   - no field (empty or mis-sized) draws the neutral grey;
//   - a field varying along the arm shows the ramp colour of the value at each vertex;
//   - GPU and CPU backends draw the same lit heatmap with a ghost over it;
//   - scalarVersion / ghostVersion skip the upload when unchanged, 0 always uploads;
//   - the ghost shows outside the silhouette when moved sideways, on the mesh where it
//     coincides with it, never through it when behind, and not at all when empty.

#include <QOpenGLFramebufferObject>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/seed_form.h"
#include "gl_test_support.h"
#include "render/color_ramps.h"
#include "render/gpu_backends.h"
#include "render/gpu_methods.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "test_config.h"

Q_DECLARE_METATYPE(glm::vec3)

namespace {

constexpr int kW = 320, kH = 240;

std::vector<std::string> gpuBackends() {
    std::vector<std::string> out;
    for (const render::GpuMethodRow& row : render::gpuMethodRows()) out.push_back(row.info.name);
    return out;
}

// A CPU backend, then every GPU one (vertex-shader rows and the compute row).
std::vector<std::string> someBackends() {
    std::vector<std::string> out{"cpu-lbs-seed"};
    for (const std::string& name : gpuBackends()) out.push_back(name);
    return out;
}

// The first CPU backend of GPU backend `name`'s method.
std::string cpuTwin(const std::string& name) {
    const core::BackendRegistry& registry = render::allBackends();
    for (const core::BackendInfo& info : registry.list())
        if (info.device == core::SkinningDevice::Cpu && info.module == registry.find(name)->module)
            return info.name;
    return {};
}

int channelDiff(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

QRgb toRgb(const glm::vec3& c) {
    return qRgb(qRound(c.r * 255.0f), qRound(c.g * 255.0f), qRound(c.b * 255.0f));
}

double differingFraction(const QImage& a, const QImage& b, int threshold) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (channelDiff(a.pixel(x, y), b.pixel(x, y)) > threshold) ++count;
    return static_cast<double>(count) / (a.width() * a.height());
}

// Pixels of `image` within `tolerance` of `color`, inside or outside `silhouette`'s
// non-background pixels (the mesh drawn without a ghost).
struct Counts {
    int inside = 0, outside = 0;
};
Counts countColor(const QImage& image, const QImage& silhouette, QRgb background, QRgb color,
                  int tolerance) {
    Counts c;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            if (channelDiff(image.pixel(x, y), color) > tolerance) continue;
            (silhouette.pixel(x, y) == background ? c.outside : c.inside)++;
        }
    return c;
}

}  // namespace

class TstRenderScalar : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        std::string why;
        QVERIFY2(gltest::loadBentArm(0.23, m_arm, m_bent, &why), why.c_str());
        m_bentPositions = skinOnCpu(m_bent);
        QCOMPARE(m_bentPositions.size(), size_t(m_arm->mesh.vertexCount()));
    }

    void uniformField_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<int>("ramp");
        QTest::addColumn<float>("value");
        QTest::addColumn<float>("min");
        QTest::addColumn<float>("max");
        QTest::addColumn<glm::vec3>("expected");
        using R = render::ScalarRamp;
        const glm::vec3 viridisStart = render::viridis(0.0f);
        struct Row {
            const char* name;
            R ramp;
            float value, min, max;
            glm::vec3 expected;
        };
        const Row rows[] = {
            {"seq-middle", R::Sequential, 0.01f, 0.0f, 0.02f, render::viridis(0.5f)},
            {"seq-at-max", R::Sequential, 0.02f, 0.0f, 0.02f, render::viridis(1.0f)},
            {"seq-above-max", R::Sequential, 0.05f, 0.0f, 0.02f, render::kScalarAboveMaxColor},
            {"seq-below-min", R::Sequential, -1.0f, 0.0f, 0.02f, viridisStart},
            {"div-zero", R::Diverging, 0.0f, -1.0f, 1.0f,
             render::divergingScalarColor(0.0f, -1.0f, 1.0f)},
            {"div-half-shrink", R::Diverging, -0.5f, -1.0f, 1.0f,
             render::divergingScalarColor(-0.5f, -1.0f, 1.0f)},
            {"div-at-min", R::Diverging, -1.0f, -1.0f, 1.0f,
             render::divergingScalarColor(-1.0f, -1.0f, 1.0f)},
            {"div-at-max", R::Diverging, 1.0f, -1.0f, 1.0f,
             render::divergingScalarColor(1.0f, -1.0f, 1.0f)},
            {"div-below-min", R::Diverging, -3.0f, -1.0f, 1.0f, render::kDivergingBelowMinColor},
            {"div-above-max", R::Diverging, 3.0f, -1.0f, 1.0f, render::kDivergingAboveMaxColor},
        };
        for (const std::string& backend : someBackends())
            for (const Row& r : rows)
                QTest::addRow("%s/%s", backend.c_str(), r.name)
                    << QString::fromStdString(backend) << int(r.ramp) << r.value << r.min << r.max
                    << r.expected;
    }

    // Every mesh pixel is the CPU ramp's colour of the one value (unlit, no antialiasing).
    void uniformField() {
        QFETCH(QString, backend);
        QFETCH(int, ramp);
        QFETCH(float, value);
        QFETCH(float, min);
        QFETCH(float, max);
        QFETCH(glm::vec3, expected);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const std::vector<float> field(size_t(m_arm->mesh.vertexCount()), value);
        render::RenderOptions options = exactOptions(backend);
        options.draw.scalars = field;
        options.draw.scalarMin = min;
        options.draw.scalarMax = max;
        options.draw.scalarRamp = render::ScalarRamp(ramp);
        const QImage image = render(m_bent, options);
        QVERIFY(!image.isNull());
        expectMeshColor(image, toRgb(expected));
    }

    // No field, or one for another mesh: the neutral grey, in both ramps.
    void noFieldIsNeutral_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<int>("size");
        for (const std::string& backend : {std::string("cpu-lbs-seed"), gpuBackends().front()}) {
            QTest::addRow("%s/empty", backend.c_str()) << QString::fromStdString(backend) << 0;
            QTest::addRow("%s/mis-sized", backend.c_str()) << QString::fromStdString(backend) << 7;
        }
    }

    void noFieldIsNeutral() {
        QFETCH(QString, backend);
        QFETCH(int, size);
        const std::vector<float> field(size_t(size), 0.5f);
        render::RenderOptions options = exactOptions(backend);
        options.draw.scalars = field;
        for (render::ScalarRamp ramp :
             {render::ScalarRamp::Sequential, render::ScalarRamp::Diverging}) {
            options.draw.scalarRamp = ramp;
            expectMeshColor(render(m_bent, options), toRgb(render::kNoScalarColor));
        }
    }

    // A field growing along the arm (bind pose, seen from the front): the pixel over each
    // front-line vertex has the ramp colour of that vertex's value.
    void fieldFollowsVertices_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<int>("ramp");
        for (const std::string& backend : someBackends()) {
            QTest::addRow("%s/sequential", backend.c_str()) << QString::fromStdString(backend) << 0;
            QTest::addRow("%s/diverging", backend.c_str()) << QString::fromStdString(backend) << 1;
        }
    }

    void fieldFollowsVertices() {
        QFETCH(QString, backend);
        QFETCH(int, ramp);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        const auto positions = m_arm->mesh.positions();
        float lo = positions[0].x, hi = positions[0].x;
        for (const glm::vec3& p : positions) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
        // Sequential: [lo, hi] -> [0, 1]; diverging: [lo, hi] -> [-1, 1], 0 mid-arm.
        std::vector<float> field;
        for (const glm::vec3& p : positions) {
            const float t = (p.x - lo) / (hi - lo);
            field.push_back(ramp == 0 ? t : 2.0f * t - 1.0f);
        }
        const float min = ramp == 0 ? 0.0f : -1.0f;
        auto color = [&](float v) {
            return ramp == 0 ? render::sequentialScalarColor(v, min, 1.0f)
                             : render::divergingScalarColor(v, min, 1.0f);
        };
        render::RenderOptions options = exactOptions(backend);
        options.draw.scalars = field;
        options.draw.scalarMin = min;
        options.draw.scalarMax = 1.0f;
        options.draw.scalarRamp = render::ScalarRamp(ramp);
        options.camera =
            render::frameCharacter(*m_arm, m_arm->bindPose, 0.0f, 0.0f, float(kW) / kH);
        const QImage image = render(m_arm->bindPose, options);
        int checked = 0;
        for (int v = 0; v < m_arm->mesh.vertexCount(); ++v) {
            const glm::vec3 p = positions[size_t(v)];
            // The front line (z = +0.2) faces the camera; its end vertices lie on the
            // silhouette's edge.
            if (p.z < 0.199f || p.x < lo + 0.1f || p.x > hi - 0.1f) continue;
            const glm::vec3 s = options.camera->project(p, kW, kH);
            const QRgb pixel = image.pixel(int(s.x), int(s.y));
            // The nearest ramp value to the pixel's colour is the vertex's, to a pixel's width.
            float best = 0.0f;
            int bestDiff = 1 << 30;
            for (int i = 0; i <= 1000; ++i) {
                const float candidate = min + (1.0f - min) * i / 1000.0f;
                const int d = channelDiff(toRgb(color(candidate)), pixel);
                if (d < bestDiff) bestDiff = d, best = candidate;
            }
            const float value = field[size_t(v)];
            QVERIFY2(std::abs(best - value) < 0.04f * (1.0f - min),
                     qPrintable(QString("vertex %1: value %2, the pixel reads %3")
                                    .arg(v)
                                    .arg(value)
                                    .arg(best)));
            ++checked;
        }
        QVERIFY2(checked >= 8, qPrintable(QString::number(checked)));
    }

    // Lit heatmap with a ghost over it: every GPU backend draws what its CPU twin draws.
    void gpuMatchesCpu_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<int>("ramp");
        for (const std::string& backend : gpuBackends()) {
            QTest::addRow("%s/sequential", backend.c_str()) << QString::fromStdString(backend) << 0;
            QTest::addRow("%s/diverging", backend.c_str()) << QString::fromStdString(backend) << 1;
        }
    }

    void gpuMatchesCpu() {
        QFETCH(QString, backend);
        QFETCH(int, ramp);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        // Per-vertex values that vary around each ring and along the arm, some clamped.
        std::vector<float> field;
        for (int v = 0; v < m_arm->mesh.vertexCount(); ++v)
            field.push_back(std::sin(0.7f * float(v)) * 1.2f + (ramp == 0 ? 1.0f : 0.0f));
        std::vector<glm::vec3> ghost = m_bentPositions;
        for (glm::vec3& p : ghost) p += glm::vec3(0.0f, 0.08f, 0.05f);
        render::RenderOptions options;
        options.size = QSize(kW, kH);
        options.draw.mode = render::DisplayMode::Scalar;
        options.draw.scalars = field;
        options.draw.scalarMin = ramp == 0 ? 0.0f : -1.0f;
        options.draw.scalarMax = 1.8f;
        options.draw.scalarRamp = render::ScalarRamp(ramp);
        options.draw.ghostPositions = ghost;
        options.backend = backend.toStdString();
        const QImage gpu = render(m_bent, options);
        options.backend = cpuTwin(backend.toStdString());
        const QImage cpu = render(m_bent, options);
        const double differ = differingFraction(gpu, cpu, 2);
        qInfo("%s: %.4f %% of pixels differ from %s", qPrintable(backend), 100.0 * differ,
              cpuTwin(backend.toStdString()).c_str());
        QVERIFY2(differ <= 0.01, qPrintable(QString::number(differ)));
    }

    // One renderer, several frames: an unchanged non-zero version skips the upload (the
    // old values stay), a new version or 0 uploads; the same for the ghost.
    void versionsSkipUploads() {
        QOpenGLFramebufferObject fbo(kW, kH, QOpenGLFramebufferObject::Depth);
        QVERIFY(fbo.bind());
        render::Renderer renderer;
        QString error;
        QVERIFY2(renderer.initialize(&error) &&
                     renderer.setBackend("cpu-lbs-seed", *m_arm, &error) &&
                     renderer.setCharacter(*m_arm, &error),
                 qPrintable(error));
        renderer.resize(kW, kH);
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_bent, 0.0f, 0.0f, float(kW) / kH);
        // One array changed in place, as a caller keeping its field across frames does.
        std::vector<float> field(size_t(m_arm->mesh.vertexCount()));
        auto fill = [&](float value) { std::fill(field.begin(), field.end(), value); };
        render::DrawOptions options;
        options.mode = render::DisplayMode::Scalar;
        options.lit = false;
        auto frame = [&](const std::vector<float>& values, std::uint64_t version) {
            options.scalars = values;
            options.scalarVersion = version;
            if (!renderer.draw(m_bent, options, camera))
                qWarning("%s", qPrintable(renderer.errorString()));
            return fbo.toImage().convertToFormat(QImage::Format_RGB32);
        };
        fill(0.0f);
        const QImage lowImage = frame(field, 1);
        fill(2.0f);
        const QImage highImage = frame(field, 2);
        QVERIFY(differingFraction(lowImage, highImage, 2) > 0.05);
        fill(0.0f);
        QCOMPARE(frame(field, 2), highImage);  // version 2 is already there: not uploaded
        QCOMPARE(frame(field, 3), lowImage);
        fill(2.0f);
        QCOMPARE(frame(field, 0), highImage);  // 0: every frame
        fill(0.0f);
        QCOMPARE(frame(field, 0), lowImage);
        fill(2.0f);
        QCOMPARE(frame(field, 3), highImage);  // a non-zero version after 0 uploads
        // Another array whose own counter has the same number: uploaded (its address differs).
        const std::vector<float> other(field.size(), 0.0f);
        QCOMPARE(frame(other, 3), lowImage);

        // The ghost, moved up by 0.5 and then by 1 in place.
        options.scalars = {};
        options.ghostColor = glm::vec4(1.0f, 0.0f, 1.0f, 1.0f);
        std::vector<glm::vec3> ghost;
        auto moveGhost = [&](float dy) {
            ghost = m_bentPositions;  // same size: the storage stays where it is
            for (glm::vec3& p : ghost) p.y += dy;
        };
        auto ghostFrame = [&](std::uint64_t version) {
            options.ghostPositions = ghost;
            options.ghostVersion = version;
            if (!renderer.draw(m_bent, options, camera))
                qWarning("%s", qPrintable(renderer.errorString()));
            return fbo.toImage().convertToFormat(QImage::Format_RGB32);
        };
        moveGhost(0.5f);
        const QImage ghost1 = ghostFrame(5);
        moveGhost(1.0f);
        const QImage ghost2 = ghostFrame(6);
        QVERIFY(differingFraction(ghost1, ghost2, 2) > 0.001);
        moveGhost(0.5f);
        QCOMPARE(ghostFrame(6), ghost2);  // not uploaded
        QCOMPARE(ghostFrame(7), ghost1);
        moveGhost(1.0f);
        QCOMPARE(ghostFrame(0), ghost2);
        fbo.release();
        renderer.cleanup();
    }

    void ghost_data() {
        QTest::addColumn<QString>("backend");
        for (const std::string& backend : someBackends())
            QTest::addRow("%s", backend.c_str()) << QString::fromStdString(backend);
    }

    // Ghost-coloured pixels: outside the silhouette when the ghost is moved sideways, on
    // the mesh when it coincides with it, none over the mesh when it is behind, none at all
    // without ghost positions. In every display mode the ghost is the same.
    void ghost() {
        QFETCH(QString, backend);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        render::RenderOptions options = exactOptions(backend);
        options.draw.mode = render::DisplayMode::Shaded;
        const QImage plain = render(m_bent, options);
        const QRgb background = toRgb(options.draw.background);
        QVERIFY(plain.pixel(0, 0) == background);

        // Translucent default colour: blended over the background outside the mesh.
        const glm::vec4 c = options.draw.ghostColor;
        const QRgb blended = toRgb(glm::vec3(c) * c.a + options.draw.background * (1.0f - c.a));
        std::vector<glm::vec3> ghost = m_bentPositions;
        for (glm::vec3& p : ghost) p.y += 0.6f;  // the tube is 0.4 across
        options.draw.ghostPositions = ghost;
        const Counts sideways = countColor(render(m_bent, options), plain, background, blended, 3);
        qInfo("moved sideways: %d ghost pixels outside the mesh, %d inside", sideways.outside,
              sideways.inside);
        QVERIFY2(sideways.outside > 150, qPrintable(QString::number(sideways.outside)));

        // Opaque magenta from here on (in no ramp and not in the texture's checker).
        options.draw.ghostColor = glm::vec4(1.0f, 0.0f, 1.0f, 1.0f);
        const QRgb magenta = qRgb(255, 0, 255);
        options.draw.ghostPositions = m_bentPositions;  // where the mesh is
        for (render::DisplayMode mode : {render::DisplayMode::Shaded, render::DisplayMode::Scalar,
                                         render::DisplayMode::Wireframe}) {
            options.draw.mode = mode;
            const Counts coincide =
                countColor(render(m_bent, options), plain, background, magenta, 0);
            qInfo("%s, coinciding: %d ghost pixels on the mesh", render::toString(mode),
                  coincide.inside);
            QVERIFY2(coincide.inside > 300, qPrintable(QString::number(coincide.inside)));
        }
        options.draw.mode = render::DisplayMode::Shaded;

        // Behind the arm (away from the camera): hidden wherever the mesh is in front.
        for (glm::vec3& p : ghost) p = p - glm::vec3(0.0f, 0.6f, 1.0f);
        options.draw.ghostPositions = ghost;
        const QImage behind = render(m_bent, options);
        const Counts hidden = countColor(behind, plain, background, magenta, 0);
        QCOMPARE(hidden.inside, 0);

        options.draw.ghostPositions = {};
        QCOMPARE(render(m_bent, options), plain);
    }

private:
    std::vector<glm::vec3> skinOnCpu(const core::Pose& pose) const {
        std::vector<glm::vec3> positions(size_t(m_arm->mesh.vertexCount()));
        core::Report report;
        auto cpu = core::makeCpuLbsSeedBackend();
        if (!cpu->prepare(*m_arm, report) || !cpu->skin(pose, positions, {})) positions.clear();
        return positions;
    }

    // Unlit scalar mode without antialiasing: exact ramp colours; the bent arm framed
    // from the front.
    render::RenderOptions exactOptions(const QString& backend) const {
        render::RenderOptions options;
        options.size = QSize(kW, kH);
        options.samples = 0;
        options.backend = backend.toStdString();
        options.draw.mode = render::DisplayMode::Scalar;
        options.draw.lit = false;
        options.camera = render::frameCharacter(*m_arm, m_bent, 0.0f, 0.0f, float(kW) / kH);
        return options;
    }

    // Every pixel is the background or `expected` (within 2/255), and the mesh covers
    // a fair part of the image.
    void expectMeshColor(const QImage& image, QRgb expected) {
        QVERIFY(!image.isNull());
        const QRgb background = image.pixel(0, 0);
        int mesh = 0, wrong = 0;
        QRgb firstWrong = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                if (p == background) continue;
                ++mesh;
                if (channelDiff(p, expected) > 2 && wrong++ == 0) firstWrong = p;
            }
        qInfo("expected #%06x: %d mesh pixels, %d differ (first #%06x)", expected & 0xffffff, mesh,
              wrong, firstWrong & 0xffffff);
        QVERIFY2(mesh > kW * kH / 20, qPrintable(QString("mesh covers %1 pixels only").arg(mesh)));
        QCOMPARE(wrong, 0);
    }

    QImage render(const core::Pose& pose, const render::RenderOptions& options) {
        QImage image;
        QString error;
        if (!render::renderToImage(*m_arm, pose, options, image, &error))
            qWarning("%s", qPrintable(error));
        return image;
    }

    render::OffscreenContext m_context;
    std::optional<core::Character> m_arm;
    core::Pose m_bent;
    std::vector<glm::vec3> m_bentPositions;  // the bent arm skinned on the CPU (seed formula)
};

SKIN_GL_TEST_MAIN(TstRenderScalar)
#include "tst_render_scalar.moc"
