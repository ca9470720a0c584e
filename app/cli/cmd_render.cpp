// skinspect-cli render --mesh M [--anim A] [--clip C] [--time T] [--backend B] [--mode MODE]
//                      [--skeleton] [--select JOINT] [--grid] [--axis-gizmo] [--joint-axes]
//                      [--joint-names] [--size WxH] [--texture PNG]
//                      [--yaw DEG] [--pitch DEG] [--samples N] [--repeat N] [--timings]
//                      [--unlit] [--once] [--nearest] [--frame clip|pose] [--interp local|world]
//                      [--blend CLIP2 [--blend-weight W]] [--allow-partial] --out frame.png
// Renders the character offscreen (OpenGL 3.3 core; under Xvfb on headless machines) and
// writes the image. MODE: shaded | wireframe | weights:JOINT | dominant | influences |
// weight-error; JOINT is a joint name or index. The camera frames the mesh over the whole
// clip (the same view at every --time, and a travelling clip stays in frame), or with
// --frame pose the rendered pose only, fitted to the mesh's points (render::PointFraming). The pose
// options are choosePose()'s (scene_loading.h); a seed-formula backend (the default gpu-lbs-seed)
// refuses a clip that scales joints.

#include <QImage>
#include <QString>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/gl_session.h"
#include "app/cli/scene_loading.h"
#include "app/cli/shared_options.h"
#include "render/framing.h"
#include "render/gpu_backends.h"
#include "render/offscreen.h"

namespace cli {
namespace {

// --samples: MSAA samples (0 or 1: none); GL implementations offer 4 to 32.
constexpr int kMaxSamples = 32;
// --repeat: frames timed (a timing run; more is a mistyped number, not a measurement).
constexpr int kMaxRepeats = 100000;

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-cli render: %s\n", message.c_str());
    return 2;
}

bool parseInt(const std::string& text, int& out) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

// A joint name, or an index in range; -1 when neither.
int resolveJoint(const core::Skeleton& skeleton, const std::string& text) {
    if (const int byName = skeleton.findJoint(text); byName >= 0) return byName;
    int index = -1;
    return parseInt(text, index) && index >= 0 && index < skeleton.jointCount() ? index : -1;
}

bool parseSize(const std::string& text, QSize& out) {
    const size_t x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !parseInt(text.substr(0, x), w) ||
        !parseInt(text.substr(x + 1), h))
        return false;
    out = QSize(w, h);
    return w > 0 && h > 0 && w <= 8192 && h <= 8192;
}

// --mode, with weights:JOINT resolved against the skeleton. Empty string on success.
std::string parseMode(const std::string& text, const core::Skeleton& skeleton,
                      render::DrawOptions& draw) {
    const size_t colon = text.find(':');
    const auto mode = render::displayModeFromString(text.substr(0, colon));
    // Scalar draws a field the caller computes; the command line has none to give it.
    if (!mode || *mode == render::DisplayMode::Scalar) return "--mode: unknown mode '" + text + "'";
    draw.mode = *mode;
    if (*mode != render::DisplayMode::Weights)
        return colon == std::string::npos ? "" : "--mode: only weights takes a joint";
    if (colon == std::string::npos)
        return "--mode weights needs a joint: weights:JOINT (name or index)";
    draw.weightJoint = resolveJoint(skeleton, text.substr(colon + 1));
    return draw.weightJoint < 0 ? "--mode: no joint '" + text.substr(colon + 1) + "'" : "";
}

#if SKIN_HAVE_IMPORT
// An imported file's own texture (embedded or beside it); null when Qt cannot decode it.
QImage importedTexture(const import::ImportedTexture& t, std::string& used) {
    QImage image;
    if (!t.file.empty()) {
        used = t.file.string();
        image = QImage(QString::fromStdString(used));
    } else if (!t.encoded.empty()) {
        used = "embedded " + t.reference;
        image = QImage::fromData(t.encoded.data(), int(t.encoded.size()));
    } else if (t.width > 0 && t.height > 0 &&
               t.rgba.size() == size_t(t.width) * size_t(t.height) * 4) {
        used = "embedded " + t.reference;
        image =
            QImage(t.rgba.data(), t.width, t.height, t.width * 4, QImage::Format_RGBA8888).copy();
    }
    if (image.isNull())
        std::fprintf(stderr, "skinspect-cli render: texture %s: Qt cannot read it\n", used.c_str());
    return image;
}
#endif

// --texture, else an imported file's own texture, else data_skinning's layout
// (mesh/X.basemesh beside texture/texture.png), else a texture.png next to the mesh; a
// null image means the generated checker.
QImage findTexture(const Options& o, const LoadedCharacter& loaded, const std::string& meshPath,
                   std::string& used) {
    namespace fs = std::filesystem;
#if SKIN_HAVE_IMPORT
    if (!o.value("texture") && loaded.texture)
        if (QImage image = importedTexture(*loaded.texture, used); !image.isNull()) return image;
#else
    (void)loaded;
#endif
    std::vector<fs::path> candidates;
    if (const auto t = o.value("texture")) candidates.push_back(*t);
    const fs::path dir = fs::path(meshPath).parent_path();
    candidates.push_back(dir / ".." / "texture" / "texture.png");
    candidates.push_back(dir / "texture.png");
    for (const fs::path& p : candidates) {
        if (!fs::exists(p)) continue;
        QImage image(QString::fromStdString(p.string()));
        if (!image.isNull()) {
            used = p.lexically_normal().string();
            return image;
        }
    }
    used = "generated checker";
    return {};
}

// Everything of RenderOptions that comes straight from the flags. Empty string on success.
std::string readRenderOptions(const Options& o, const core::Skeleton& skeleton,
                              render::RenderOptions& r) {
    std::string error;
    r.backend = o.value("backend").value_or("gpu-lbs-seed");
    if (const auto m = o.value("mode")) error = parseMode(*m, skeleton, r.draw);
    if (!error.empty()) return error;
    r.draw.skeleton = o.has("skeleton");
    r.draw.lit = !o.has("unlit");
    r.draw.grid = o.has("grid");
    r.draw.axisGizmo = o.has("axis-gizmo");
    r.draw.jointAxes = o.has("joint-axes");
    r.jointNames = o.has("joint-names");
    if (const auto s = o.value("select")) {
        r.draw.selectedJoint = resolveJoint(skeleton, *s);
        if (r.draw.selectedJoint < 0) return "--select: no joint '" + *s + "'";
        r.draw.skeleton = true;  // a selection is only visible on the skeleton
    }
    if (const auto s = o.value("size"); s && !parseSize(*s, r.size))
        return "--size: expected WxH, got '" + *s + "'";
    // Angles are turned into floats (any angle is one of -360..360 turned), samples and
    // repeats into ints: each is range-checked before it is converted.
    r.yawDeg = static_cast<float>(o.number("yaw", -1e6, 1e6, error).value_or(r.yawDeg));
    if (error.empty())
        r.pitchDeg = static_cast<float>(o.number("pitch", -1e6, 1e6, error).value_or(r.pitchDeg));
    if (error.empty()) r.samples = o.integer("samples", 0, kMaxSamples, error).value_or(r.samples);
    if (error.empty()) r.repeat = o.integer("repeat", 1, kMaxRepeats, error).value_or(1);
    return error;
}

void printTimings(const render::FrameStats& s, const render::OffscreenContext& context) {
    std::printf(
        "timings (%d frames, %s): skin %.3f ms, upload %.3f ms, draw %.3f ms, gpu %s, frame %.3f "
        "ms\n",
        s.frames, qPrintable(context.description()), s.skinMs, s.uploadMs, s.drawMs,
        s.gpuMs < 0 ? "n/a" : (std::to_string(s.gpuMs) + " ms").c_str(), s.frameMs);
}

}  // namespace

const CommandSpec& renderCommand() {
    static const CommandSpec spec{
        "render",
        "an offscreen OpenGL image of the character at a clip time",
        "skinspect-cli render --mesh M [--anim A] [--clip NAME|INDEX] [--time T] [--backend NAME]\n"
        "                     [--mode MODE] [--skeleton] [--select JOINT] [--grid]\n"
        "                     [--axis-gizmo] [--joint-axes] [--joint-names] [--size WxH]\n"
        "                     [--texture PNG] [--yaw DEG] [--pitch DEG] [--samples N] [--repeat "
        "N]\n"
        "                     [--timings] [--unlit] [--frame clip|pose] [--once] [--nearest]\n"
        "                     [--interp local|world] [--blend CLIP2 [--blend-weight W]]\n"
        "                     [--allow-partial] --out FRAME.png",
        "",
        "",
        {kMeshOption,
         {"out", "FRAME.png", "The image to write (never one of the inputs)."},
         kAnimOption,
         kClipOption,
         kTimeOption,
         {"backend", "NAME",
          "The skinning backend (skinspect-cli backends lists them; default gpu-lbs-seed)."},
         {"mode", "MODE",
          "shaded (default), wireframe, weights:JOINT (one joint's weights; JOINT a name or "
          "index), dominant, influences or weight-error."},
         {"skeleton", nullptr, "Draw the skeleton over the mesh."},
         {"select", "JOINT", "Highlight this joint (name or index) on the skeleton."},
         {"grid", nullptr,
          "Draw a ground grid on y = 0 under the character (1 m lines with 10 cm ones for a "
          "human; spaced by the character's size)."},
         {"axis-gizmo", nullptr, "Draw the world axes (X red, Y green, Z blue) bottom left."},
         {"joint-axes", nullptr, "Draw each joint's local X, Y and Z axes (red, green, blue)."},
         {"joint-names", nullptr, "Write every joint's name beside it."},
         {"size", "WxH", "The image size in pixels, each side 1..8192 (default 960x720)."},
         {"texture", "PNG",
          "The texture (default: an imported file's own, else data_skinning's texture/, else a "
          "texture.png beside the mesh, else a generated checker)."},
         {"yaw", "DEG", "The camera's turn about the vertical axis, in degrees (default 30)."},
         {"pitch", "DEG", "The camera's tilt, in degrees (default 15)."},
         {"samples", "N", "MSAA samples, 0..32 (0 or 1: none; default 4)."},
         {"repeat", "N",
          "Render N frames (1..100000; default 1): --timings averages them, the image is the "
          "last."},
         {"timings", nullptr, "Print the frame's skin, upload, draw and GPU times."},
         {"unlit", nullptr, "The overlay modes unlit: the exact colours of their ramps."},
         {"frame", "clip|pose",
          "Frame the camera on the mesh over the whole clip (default: the same view at every "
          "--time) or on the rendered pose only."},
         kOnceOption,
         kNearestOption,
         kInterpOption,
         kBlendOption,
         kBlendWeightOption,
         kAllowPartialOption},
        "Needs a display for its OpenGL context; on a headless machine run it under xvfb-run "
        "-a. The seed-formula backends (the default gpu-lbs-seed) refuse clips that scale "
        "joints."};
    return spec;
}

int runRender(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(renderCommand(), args, o))
        return *handled;
    if (!o.value("mesh") || !o.value("out"))
        return usageError(renderCommand(), "--mesh and --out are required");
    if (!o.positional.empty())
        return usageError(renderCommand(), "unexpected argument '" + o.positional.front() + "'");
    std::vector<std::filesystem::path> inputs{*o.value("mesh")};
    for (const char* name : {"anim", "texture", "blend"})
        if (const auto file = o.value(name)) inputs.push_back(*file);
    if (const std::string clash = overwritesAnInput({*o.value("out")}, inputs); !clash.empty())
        return fail(clash);
    core::Report report;
    std::optional<LoadedCharacter> loaded = loadAnyCharacter(*o.value("mesh"), report);
    if (!loaded) return fail(report.text());
    const core::Character* character = &loaded->character;
    render::RenderOptions options;
    std::string error = readRenderOptions(o, character->skeleton, options);
    if (!error.empty()) return fail(error);
    const core::BackendInfo* backend = render::allBackends().find(options.backend);
    if (!backend) return fail("unknown backend '" + options.backend + "'");
    core::Pose pose;
    std::string what, textureUsed;
    const std::string frame = o.value("frame").value_or("clip");
    if (frame != "clip" && frame != "pose")
        return fail("--frame: expected clip or pose, got '" + frame + "'");
    // Framed on the mesh's own points over the clip's keys, as tight as the view allows.
    render::OrbitCamera camera;
    camera.yawDeg = options.yawDeg;
    camera.pitchDeg = options.pitchDeg;
    render::PointFraming framing(
        camera, float(options.size.width()) / float(std::max(options.size.height(), 1)));
    const core::KeyPositionsVisitor addKey = [&framing](std::span<const glm::vec3> positions) {
        framing.add(positions);
    };
    if (!choosePose(o, *loaded, pose, what, error, frame == "clip" ? &addKey : nullptr,
                    backend->module))
        return fail(error);
    warnIfTimeUnused(o, what, "render", "rendering");
    if (framing.applyTo(camera)) options.camera = camera;
    options.texture = findTexture(o, *loaded, *o.value("mesh"), textureUsed);
    render::FrameStats stats;
    options.stats = &stats;

    std::unique_ptr<render::OffscreenContext> context = makeOffscreenContext(error);
    if (!context) return fail(error);
    QImage image;
    QString why;
    if (!render::renderToImage(*character, pose, options, image, &why))
        return fail(why.toStdString());
    if (!render::savePng(image, QString::fromStdString(*o.value("out")), &why))
        return fail(why.toStdString());
    std::printf("wrote %s: %dx%d, %s, %s, backend %s, mode %s, texture %s\n",
                o.value("out")->c_str(), image.width(), image.height(), character->name.c_str(),
                what.c_str(), options.backend.c_str(), render::toString(options.draw.mode),
                textureUsed.c_str());
    if (o.has("timings")) printTimings(stats, *context);
    return 0;
}

}  // namespace cli
