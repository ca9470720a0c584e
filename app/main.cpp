// skinspect: the inspector application.
//
//   skinspect [MESH] [ANIM…]     opens MESH (its .skeleton beside it) with the animations;
//                                without arguments, the shipped character walking.
//
// Options for scripted use (documentation images, bug reports): --mode, --joint, --vertex,
// --time, --backend, --no-skeleton, --paused, --size, --grab-window FILE (saves the whole
// window as PNG once everything is loaded and drawn, then quits).

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>
#include <optional>

#include "core/io/atomic_file.h"
#include "core/simd/kernel_target.h"
#include "render/render_options.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace {

using Mode = ui::Session::DisplayMode;

struct Options {
    QStringList files;
    std::optional<Mode> mode;
    QString joint;
    int vertex = -1;
    std::optional<double> time;
    QString backend;
    bool noSkeleton = false;
    bool paused = false;
    QSize size;
    QString grabPath;
};

// The shipped data: next to the executable (installed or in the build tree), else the source.
QString findDataDirectory() {
    const QString exe = QCoreApplication::applicationDirPath();
    const QStringList candidates = {exe + "/data_skinning", exe + "/../data_skinning",
                                    exe + "/../../data_skinning",
                                    exe + "/../share/skinspect/data_skinning",
                                    QStringLiteral(SKIN_SOURCE_DIR "/data_skinning")};
    for (const QString& dir : candidates)
        if (QFileInfo::exists(dir + "/mesh/body.basemesh")) return QDir::cleanPath(dir);
    return {};
}

// body.basemesh with walk first, then the other shipped clips (listed in the timeline).
QStringList defaultFiles(const QString& data) {
    QStringList files{data + "/mesh/body.basemesh"};
    const QString walk = data + "/anim/walk.animation";
    if (QFileInfo::exists(walk)) files << walk;
    for (const QFileInfo& clip :
         QDir(data + "/anim").entryInfoList({"*.animation"}, QDir::Files, QDir::Name))
        if (clip.absoluteFilePath() != QFileInfo(walk).absoluteFilePath())
            files << clip.absoluteFilePath();
    return files;
}

std::optional<Mode> parseMode(const QString& name) {
    const std::optional<render::DisplayMode> mode =
        render::displayModeFromString(name.toStdString());
    if (!mode) return std::nullopt;
    switch (*mode) {
        case render::DisplayMode::Shaded:
            return Mode::Shaded;
        case render::DisplayMode::Wireframe:
            return Mode::Wireframe;
        case render::DisplayMode::Weights:
            return Mode::WeightHeatmap;
        case render::DisplayMode::Dominant:
            return Mode::DominantJoint;
        case render::DisplayMode::Influences:
            return Mode::InfluenceCount;
        case render::DisplayMode::WeightError:
            return Mode::WeightError;
        case render::DisplayMode::Scalar:
            return std::nullopt;  // needs a field (Compare panel), not a start-up mode
    }
    return std::nullopt;
}

bool parse(const QApplication& app, Options& options) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Skinspect: inspect skinned animated characters."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        "mesh", "Character mesh (.basemesh); its .skeleton is read from beside it.", "[MESH]");
    parser.addPositionalArgument("animations", "Animations (.animation) for the character.",
                                 "[ANIM…]");
    const QCommandLineOption mode(
        "mode", "Display mode: shaded, wireframe, weights, dominant, influences, weight-error.",
        "mode");
    const QCommandLineOption joint("joint", "Select a joint (name or index).", "joint");
    const QCommandLineOption vertex("vertex", "Pick a vertex (index).", "index");
    const QCommandLineOption time("time", "Show this time (seconds) of the first clip, paused.",
                                  "seconds");
    const QCommandLineOption backend("backend", "Skinning backend (see the Backend panel).",
                                     "name");
    const QCommandLineOption noSkeleton("no-skeleton", "Hide the skeleton overlay.");
    const QCommandLineOption paused("paused", "Do not start playing.");
    const QCommandLineOption size("size", "Window size, e.g. 1280x800.", "WxH");
    const QCommandLineOption grab("grab-window",
                                  "Save the whole window as PNG once loaded, then quit.", "file");
    parser.addOptions({mode, joint, vertex, time, backend, noSkeleton, paused, size, grab});
    parser.process(app);
    options.files = parser.positionalArguments();
    if (parser.isSet(mode) && !(options.mode = parseMode(parser.value(mode)))) {
        std::fprintf(stderr, "skinspect: unknown display mode '%s'\n",
                     qPrintable(parser.value(mode)));
        return false;
    }
    options.joint = parser.value(joint);
    options.vertex = parser.isSet(vertex) ? parser.value(vertex).toInt() : -1;
    if (parser.isSet(time)) options.time = parser.value(time).toDouble();
    options.backend = parser.value(backend);
    options.noSkeleton = parser.isSet(noSkeleton);
    options.paused = parser.isSet(paused) || options.time.has_value();
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() == 2) options.size = QSize(wh[0].toInt(), wh[1].toInt());
    options.grabPath = parser.value(grab);
    return true;
}

void applyOptions(ui::MainWindow& window, const Options& options) {
    ui::Session& session = *window.session();
    if (options.mode) session.setDisplayMode(*options.mode);
    if (!options.backend.isEmpty()) session.setBackendName(options.backend);
    if (options.noSkeleton) session.setSkeletonVisible(false);
    if (!options.joint.isEmpty() && session.document()->character()) {
        bool isIndex = false;
        const int index = options.joint.toInt(&isIndex);
        session.setSelectedJoint(isIndex ? index
                                         : session.document()->character()->skeleton.findJoint(
                                               options.joint.toStdString()));
    }
    if (options.vertex >= 0) session.setSelectedVertex(options.vertex);
    if (options.time) session.setTime(*options.time);
    if (!options.paused) session.setPlaying(true);
}

void grabAndQuit(ui::MainWindow& window, const QString& path) {
    // Two frames: the first may still be the layout settling.
    QTimer::singleShot(400, &window, [&window, path] {
        window.viewport()->update();
        QTimer::singleShot(400, &window, [&window, path] {
            const bool ok = window.grabWindow().save(path, "PNG");
            if (!ok) std::fprintf(stderr, "skinspect: cannot write %s\n", qPrintable(path));
            QCoreApplication::exit(ok ? 0 : 1);
        });
    });
}

}  // namespace

int main(int argc, char** argv) {
    core::io::ignoreFileSizeSignal();  // a save past `ulimit -f` fails with EFBIG, and is reported
    if (std::string e; !core::simd::applyKernelTargetFromEnvironment(&e))  // SKINSPECT_SIMD
        std::fprintf(stderr, "skinspect: %s; running the best target\n", e.c_str());
    QSurfaceFormat::setDefaultFormat(ui::ViewportWidget::surfaceFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Skinspect"));
    QApplication::setApplicationName(QStringLiteral("skinspect"));
    QApplication::setApplicationVersion(QStringLiteral(SKIN_VERSION));
    Options options;
    if (!parse(app, options)) return 2;

    const QString data = findDataDirectory();
    ui::MainWindow window;
    window.setDataDirectory(data.isEmpty() ? QString() : data);
    if (options.size.isValid()) window.resize(options.size);
    QStringList files = options.files;
    if (files.isEmpty() && !data.isEmpty()) files = defaultFiles(data);
    if (!files.isEmpty()) {
        QObject::connect(
            window.session()->document(), &ui::Document::loadSucceeded, &window,
            [&window, options] { applyOptions(window, options); }, Qt::SingleShotConnection);
        window.openFiles(files);
    } else {
        window.statusBar()->showMessage(
            QObject::tr("The shipped character (data_skinning/) was not found: "
                        "open a .basemesh with File ▸ Open Character…"));
    }
    window.show();
    if (!options.grabPath.isEmpty()) {
        if (files.isEmpty()) return 1;
        window.session()->document()->waitForIdle();
        grabAndQuit(window, options.grabPath);
    }
    return app.exec();
}
