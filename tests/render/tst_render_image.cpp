// Offscreen images: every GPU backend (every row of render/gpu_methods.h) and the CPU
// backend of the same method draw the same picture (<= 1 % of pixels differ by more than 2/255) in
// every display mode, the weights heatmap shows the expected ramp colour at vertices of known
// weight, every display mode draws, and the skeleton shows through the mesh.

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QtTest>
#include <filesystem>

#include "render/renderer.h"

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/seed_form.h"
#include "core/test_fixtures.h"
#include "gl_test_support.h"
#include "render/color_ramps.h"
#include "render/gpu_backends.h"
#include "render/gpu_methods.h"
#include "render/offscreen.h"
#include "test_config.h"

namespace {

constexpr int kW = 320, kH = 240;

// Every GPU backend, in registration order.
std::vector<std::string> gpuBackends() {
    std::vector<std::string> out;
    for (const render::GpuMethodRow& row : render::gpuMethodRows()) out.push_back(row.info.name);
    return out;
}

// The first CPU backend of GPU backend `name`'s method: the picture it must match.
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

// Fraction of pixels whose largest channel difference exceeds `threshold`.
double differingFraction(const QImage& a, const QImage& b, int threshold) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (channelDiff(a.pixel(x, y), b.pixel(x, y)) > threshold) ++count;
    return static_cast<double>(count) / (a.width() * a.height());
}

QRgb toRgb(const glm::vec3& c) {
    return qRgb(qRound(c.r * 255.0f), qRound(c.g * 255.0f), qRound(c.b * 255.0f));
}

// The weight whose heatmap colour is nearest to `pixel`.
float invertRamp(QRgb pixel) {
    float best = 0.0f;
    int bestDiff = 1 << 30;
    for (int i = 1; i <= 1000; ++i) {
        const QRgb c = toRgb(render::weightColor(i / 1000.0f));
        const int d = channelDiff(c, pixel);
        if (d < bestDiff) {
            bestDiff = d;
            best = i / 1000.0f;
        }
    }
    return best;
}

}  // namespace

class TstRenderImage : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        SKIN_REQUIRE_GL(m_context);
        std::string why;
        // Between keys: slerped joints.
        QVERIFY2(gltest::loadBentArm(0.23, m_arm, m_bent, &why), why.c_str());
    }

    void gpuMatchesCpu_data() {
        QTest::addColumn<QString>("backend");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<bool>("skeleton");
        for (const std::string& name : gpuBackends()) {
            const char* backend = name.c_str();
            for (const char* mode :
                 {"shaded", "wireframe", "weights", "dominant", "influences", "weight-error"})
                QTest::addRow("%s/%s", backend, mode) << backend << mode << false;
            QTest::addRow("%s/shaded+skeleton", backend) << backend << "shaded" << true;
            QTest::addRow("%s/weights+skeleton", backend) << backend << "weights" << true;
        }
    }

    void gpuMatchesCpu() {
        QFETCH(QString, backend);
        QFETCH(QString, mode);
        QFETCH(bool, skeleton);
        SKIN_REQUIRE_COMPUTE_FOR(backend);
        render::RenderOptions options = baseOptions();
        options.draw.mode = *render::displayModeFromString(mode.toStdString());
        options.draw.weightJoint = 1;
        options.draw.skeleton = skeleton;
        options.draw.selectedJoint = 1;
        options.backend = backend.toStdString();
        const QImage gpu = render(m_bent, options);
        options.backend = cpuTwin(backend.toStdString());
        const QImage cpu = render(m_bent, options);
        QCOMPARE(gpu.size(), QSize(kW, kH));
        const QImage background = render(m_bent, emptyOptions());
        const double covered = differingFraction(gpu, background, 2);
        QVERIFY2(covered > 0.05,
                 qPrintable(QString("the mesh covers only %1 of the image").arg(covered)));
        const double differ = differingFraction(gpu, cpu, 2);
        qInfo("%s %s: %.4f %% of pixels differ by > 2/255 (mesh covers %.1f %%)",
              qPrintable(backend), qPrintable(mode), 100.0 * differ, 100.0 * covered);
        QVERIFY2(differ <= 0.01, qPrintable(QString::number(differ)));
    }

    // The shipped character (when data_skinning/ exists), mid-clip in every animation.
    void gpuMatchesCpuShipped() {
        const std::filesystem::path shipped = SKIN_SHIPPED_DATA_DIR;
        if (!std::filesystem::exists(shipped / "mesh" / "body.basemesh"))
            return;  // nothing shipped yet: the arm rows above cover the comparison
        core::Report report;
        auto body = core::loadCharacter(shipped / "mesh" / "body.basemesh", report);
        QVERIFY2(body, report.text().c_str());
        for (const auto& entry : std::filesystem::directory_iterator(shipped / "anim")) {
            auto anim =
                core::io::readAnimationFile(entry.path(), body->skeleton.jointCount(), report);
            QVERIFY2(anim, report.text().c_str());
            core::Pose pose;
            core::sample(*anim, anim->duration(true) * 0.5, {}, pose);
            render::RenderOptions options = baseOptions();
            options.draw.skeleton = true;
            QString error;
            for (const std::string& backend : gpuBackends()) {
                SKIN_REQUIRE_COMPUTE_FOR(QString::fromStdString(backend));
                options.backend = cpuTwin(backend);
                QImage cpu, gpu;
                QVERIFY2(render::renderToImage(*body, pose, options, cpu, &error),
                         qPrintable(error));
                options.backend = backend;
                QVERIFY2(render::renderToImage(*body, pose, options, gpu, &error),
                         qPrintable(error));
                const double differ = differingFraction(gpu, cpu, 2);
                qInfo("%s %s: %.4f %% of pixels differ by > 2/255 from %s", backend.c_str(),
                      entry.path().filename().c_str(), 100.0 * differ, cpuTwin(backend).c_str());
                QVERIFY(differ <= 0.01);
            }
        }
    }

    // Unlit heatmap of the shoulder / elbow, seen from the front (+Z): vertices on the front
    // line of the tube (segment 2 of each ring, at z = +0.2) in regions of constant weight.
    void weightColours_data() {
        QTest::addColumn<int>("joint");
        QTest::addColumn<int>("ring");
        QTest::addColumn<float>("weight");
        QTest::newRow("shoulder-1") << 0 << 1 << 1.0f;  // x = 0.25, shoulder only
        QTest::newRow("shoulder-0") << 0 << 6 << 0.0f;  // x = 1.5, elbow only
        QTest::newRow("elbow-1") << 1 << 6 << 1.0f;
        QTest::newRow("wrist-0") << 2 << 1 << 0.0f;
        QTest::newRow("shoulder-half") << 0 << 4 << 0.5f;  // x = 1.0, mid blend
        QTest::newRow("elbow-half") << 1 << 4 << 0.5f;
    }

    void weightColours() {
        QFETCH(int, joint);
        QFETCH(int, ring);
        QFETCH(float, weight);
        const int vertex = ring * 8 + 2;
        const glm::vec3 p = m_arm->mesh.positions()[static_cast<size_t>(vertex)];
        QCOMPARE(p.z, 0.2f);  // the front line, facing the camera
        render::RenderOptions options = baseOptions();
        options.samples = 0;  // exact pixel colours
        options.draw.mode = render::DisplayMode::Weights;
        options.draw.weightJoint = joint;
        options.draw.lit = false;
        options.camera =
            render::frameCharacter(*m_arm, m_arm->bindPose, 0.0f, 0.0f, float(kW) / kH);
        const QImage image = render(m_arm->bindPose, options);
        const glm::vec3 s = options.camera->project(p, kW, kH);
        const QRgb pixel = image.pixel(int(s.x), int(s.y));
        const QRgb expected = toRgb(render::weightColor(weight));
        qInfo("vertex %d at pixel (%d, %d): got #%06x, expected #%06x", vertex, int(s.x), int(s.y),
              pixel & 0xffffff, expected & 0xffffff);
        if (weight == 0.0f || weight == 1.0f) {
            QVERIFY2(channelDiff(pixel, expected) <= 3, "colour differs from the ramp");
        } else {
            // The weight changes along the tube, so read the weight back from the colour.
            QVERIFY2(std::abs(invertRamp(pixel) - weight) < 0.04f,
                     qPrintable(QString::number(invertRamp(pixel))));
        }
    }

    // Unlit dominant-joint colours from the front: ring 1 is the shoulder's, ring 6 the
    // elbow's (weight 1); the pixel has that joint's colour from render::jointColors().
    void dominantColours() {
        const std::vector<glm::vec3> colors = render::jointColors(m_arm->skeleton.parents());
        QVERIFY(colors[0] != colors[1]);  // neighbours differ
        for (const auto& [ring, joint] : {std::pair{1, 0}, std::pair{6, 1}}) {
            const int vertex = ring * 8 + 2;
            const glm::vec3 p = m_arm->mesh.positions()[static_cast<size_t>(vertex)];
            render::RenderOptions options = baseOptions();
            options.samples = 0;
            options.draw.mode = render::DisplayMode::Dominant;
            options.draw.lit = false;
            options.camera =
                render::frameCharacter(*m_arm, m_arm->bindPose, 0.0f, 0.0f, float(kW) / kH);
            const QImage image = render(m_arm->bindPose, options);
            const glm::vec3 s = options.camera->project(p, kW, kH);
            const QRgb pixel = image.pixel(int(s.x), int(s.y));
            QVERIFY2(
                channelDiff(pixel, toRgb(colors[size_t(joint)])) <= 3,
                qPrintable(
                    QStringLiteral("vertex %1: #%2").arg(vertex).arg(pixel & 0xffffff, 6, 16)));
        }
    }

    void zeroWeightFadesContinuously() {
        // From the fade band up the ramp is viridis, whose dark start is far from the
        // zero grey; below it the colour fades into the grey without a step (a step drew
        // the influence's edge as triangle facets).
        const glm::vec3 grey = render::kZeroWeightColor;
        QVERIFY(channelDiff(toRgb(grey), toRgb(render::viridis(0.0f))) > 40);
        QCOMPARE(toRgb(render::weightColor(render::kWeightFadeBand)),
                 toRgb(render::viridis(render::kWeightFadeBand)));
        QVERIFY(channelDiff(toRgb(render::weightColor(1e-4f)), toRgb(grey)) <= 1);
        int previous = 0;
        for (int i = 1; i <= 100; ++i) {  // the distance from grey grows steadily
            const float w = render::kWeightFadeBand * float(i) / 100.0f;
            const int d = channelDiff(toRgb(render::weightColor(w)), toRgb(grey));
            QVERIFY2(d >= previous - 1 && d - previous <= 4,
                     qPrintable(QStringLiteral("w %1: %2 after %3").arg(w).arg(d).arg(previous)));
            previous = d;
        }
    }

    void skeletonShowsThroughMesh() {
        render::RenderOptions options = baseOptions();
        options.samples = 0;
        options.camera = render::frameCharacter(*m_arm, m_bent, 0.0f, 0.0f, float(kW) / kH);
        const QImage plain = render(m_bent, options);
        options.draw.skeleton = true;
        const QImage withBones = render(m_bent, options);
        // The elbow joint lies inside the tube: it must still change the picture.
        const glm::vec3 s = options.camera->project(m_bent.positions[1], kW, kH);
        const int diff =
            channelDiff(plain.pixel(int(s.x), int(s.y)), withBones.pixel(int(s.x), int(s.y)));
        QVERIFY2(diff > 30,
                 qPrintable(QString("the elbow changes the pixel by %1 only").arg(diff)));
    }

    // The per-frame API the viewport uses: one renderer, several frames, CPU streaming
    // refreshed every frame, picking, and cleanup when the context goes away.
    void rendererLifecycle() {
        render::Renderer renderer;  // no context needed to construct
        QVERIFY(!renderer.isInitialized());
        QOffscreenSurface surface;
        surface.setFormat(m_context.context()->format());
        surface.create();
        auto context = std::make_unique<QOpenGLContext>();
        context->setFormat(m_context.context()->format());
        QVERIFY(context->create() && context->makeCurrent(&surface));
        QOpenGLFramebufferObject fbo(kW, kH, QOpenGLFramebufferObject::Depth);
        QVERIFY(fbo.bind());
        QString error;
        QVERIFY2(renderer.initialize(&error), qPrintable(error));
        QVERIFY2(renderer.setBackend("cpu-lbs-seed", *m_arm, &error), qPrintable(error));
        QVERIFY2(renderer.setCharacter(*m_arm, &error), qPrintable(error));
        renderer.resize(kW, kH);
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_bent, 0.0f, 0.0f, float(kW) / kH);
        QVERIFY(renderer.draw(m_arm->bindPose, {}, camera));
        const QImage first = fbo.toImage();
        QVERIFY(renderer.draw(m_bent, {}, camera));
        const QImage second = fbo.toImage();
        QVERIFY(differingFraction(first, second, 2) > 0.01);  // the stream buffer was refreshed
        // The wrist, projected, is picked back; far from every joint nothing is.
        const glm::vec3 wrist = renderer.projectJoint(m_bent, 2, camera);
        QCOMPARE(renderer.pickJoint(m_bent, camera, glm::vec2(wrist), 6.0f), 2);
        QCOMPARE(renderer.pickJoint(m_bent, camera, glm::vec2(-50.0f, -50.0f), 6.0f), -1);
        fbo.release();
        renderer.cleanupOnDestroy(context.get(), &surface);
        context.reset();  // aboutToBeDestroyed -> cleanup()
        QVERIFY(!renderer.isInitialized());
        QVERIFY(!renderer.hasCharacter());
        QVERIFY(m_context.makeCurrent());
    }

    // The viewport's path: one renderer switching backends between frames draws the same
    // picture with each (compute included: its buffer is refilled every frame, no read-back).
    void rendererSwitchesBackends() {
        QOpenGLFramebufferObject fbo(kW, kH, QOpenGLFramebufferObject::Depth);
        QVERIFY(fbo.bind());
        render::Renderer renderer;
        QString error;
        QVERIFY2(renderer.initialize(&error), qPrintable(error));
        QVERIFY2(renderer.setBackend("cpu-lbs-seed", *m_arm, &error), qPrintable(error));
        QVERIFY2(renderer.setCharacter(*m_arm, &error), qPrintable(error));
        renderer.resize(kW, kH);
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_bent, 20.0f, 10.0f, float(kW) / kH);
        render::DrawOptions options;
        options.mode = render::DisplayMode::Weights;
        options.weightJoint = 1;
        QVERIFY(renderer.draw(m_bent, options, camera));
        const QImage lbs = fbo.toImage();
        QVERIFY2(renderer.setBackend("cpu-dqs", *m_arm, &error), qPrintable(error));
        QVERIFY(renderer.draw(m_bent, options, camera));
        const QImage dqs = fbo.toImage();
        for (const std::string& name : gpuBackends()) {
            const char* backend = name.c_str();
            SKIN_REQUIRE_COMPUTE_FOR(backend);
            const QImage& cpu = cpuTwin(name) == "cpu-dqs" ? dqs : lbs;
            QVERIFY2(renderer.setBackend(name, *m_arm, &error), qPrintable(error));
            QVERIFY(renderer.backendIsGpu());
            QVERIFY(renderer.draw(m_arm->bindPose, options, camera));
            const QImage bind = fbo.toImage();
            QVERIFY2(renderer.draw(m_bent, options, camera), qPrintable(renderer.errorString()));
            const QImage bent = fbo.toImage();
            QVERIFY2(differingFraction(bind, bent, 2) > 0.01, backend);  // the pose reached the GPU
            const double differ = differingFraction(bent, cpu, 2);
            qInfo("%s: %.4f %% of pixels differ from %s", backend, 100.0 * differ,
                  cpuTwin(name).c_str());
            QVERIFY2(differ <= 0.01, backend);
        }
        // A backend that cannot take the character leaves the previous one drawing.
        std::mt19937 rng(3);
        core::Report report;
        auto scattered =
            core::buildCharacter("scattered", core::flatSkeleton(3),
                                 fixtures::randomMesh(rng, 30, 3, 2), std::nullopt, report);
        QVERIFY(scattered);
        QVERIFY(!renderer.setBackend("gpu-lbs-palette", *scattered, &error));
        QVERIFY2(error.startsWith("gpu-lbs-palette: scattered: linear blend (matrix palette): "
                                  "per-influence bind residual"),
                 qPrintable(error));
        QCOMPARE(renderer.backendName(), gpuBackends().back());
        QVERIFY(renderer.draw(m_bent, options, camera));
        fbo.release();
        renderer.cleanup();
    }

    // Antialiasing inside the renderer (what the viewport uses) matches a multisampled
    // framebuffer (what offscreen renders use), and smooths edges compared with none.
    void rendererMultisamples() {
        QOpenGLFramebufferObject fbo(kW, kH, QOpenGLFramebufferObject::Depth);
        QVERIFY(fbo.bind());
        render::Renderer renderer;
        QString error;
        QVERIFY2(renderer.initialize(&error) &&
                     renderer.setBackend("gpu-lbs-seed", *m_arm, &error) &&
                     renderer.setCharacter(*m_arm, &error),
                 qPrintable(error));
        renderer.resize(kW, kH);
        const render::OrbitCamera camera =
            render::frameCharacter(*m_arm, m_bent, 30.0f, 15.0f, float(kW) / kH);
        QVERIFY(renderer.draw(m_bent, {}, camera));
        const QImage aliased = fbo.toImage();
        renderer.setSamples(4);
        QCOMPARE(renderer.samples(), 4);
        QVERIFY(renderer.draw(m_bent, {}, camera));
        const QImage smooth = fbo.toImage();
        fbo.release();
        renderer.cleanup();
        render::RenderOptions options = baseOptions();
        options.camera = camera;
        options.samples = 4;
        const QImage reference = render(m_bent, options);
        const double edges = differingFraction(aliased, smooth, 2);
        const double differ = differingFraction(smooth, reference, 2);
        qInfo("4x: %.3f %% of pixels change against none, %.4f %% differ from a 4x framebuffer",
              100.0 * edges, 100.0 * differ);
        QVERIFY(edges > 0.0005);
        QVERIFY(differ <= 0.01);
        renderer.setSamples(1);
        QCOMPARE(renderer.samples(), 0);
    }

    void badOptionsFail() {
        render::RenderOptions options = baseOptions();
        options.backend = "warp";
        QImage image;
        QString error;
        QVERIFY(!render::renderToImage(*m_arm, m_bent, options, image, &error));
        QVERIFY2(error.contains("unknown backend 'warp'"), qPrintable(error));
        core::Pose wrong(2);
        options.backend = "gpu-lbs-seed";
        QVERIFY(!render::renderToImage(*m_arm, wrong, options, image, &error));
        QVERIFY2(error.contains("joints"), qPrintable(error));
    }

private:
    static render::RenderOptions baseOptions() {
        render::RenderOptions options;
        options.size = QSize(kW, kH);
        return options;
    }
    // Same view, nothing drawn but the background (to measure the mesh's coverage).
    render::RenderOptions emptyOptions() const {
        render::RenderOptions options = baseOptions();
        options.camera = render::frameCharacter(*m_arm, m_bent, options.yawDeg, options.pitchDeg,
                                                float(kW) / kH);
        options.camera->target += glm::vec3(1000.0f);  // looks away from the arm
        return options;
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
};

SKIN_GL_TEST_MAIN(TstRenderImage)
#include "tst_render_image.moc"
