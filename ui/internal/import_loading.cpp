#include "ui/internal/import_loading.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>

#include "ui/internal/joint_mapping_dialog.h"
#include "ui/internal/loading.h"

#if SKIN_HAVE_IMPORT
#include "import/apply_animation.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#include "import/isolated_import.h"
#endif

namespace ui::internal {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ui::Session", text);
}

QString patterns(const QStringList& extensions) {
    QStringList out;
    for (const QString& e : extensions) out << QStringLiteral("*.") + e;
    return out.join(' ');
}

#if SKIN_HAVE_IMPORT
std::optional<import::ImportedScene> importFile(const QString& path, LoadControl* control,
                                                core::Report& report) {
    import::ImportOptions options;
    options.convertToYUp = true;  // Z-up files (FBX UpAxis, MDL, MD5, SMD) shown Y up
    if (control) {
        options.cancel = &control->cancel;
        options.progress = [control](float fraction) {
            control->progress.store(static_cast<int>(fraction * 1000.0f));
            return !control->cancel.load();
        };
    }
    // In a worker process: a file that makes Assimp exhaust memory or crash gives an
    // error, and a cancel stops the parse itself.
    auto scene = import::importSceneIsolated(toPath(path), options, report);
    if (control) control->progress.store(-1);
    return scene;
}

// The imported texture as an image; a null image with `error` set when Qt cannot decode it
// (no image plugin for TGA or DDS, say).
QImage decodeTexture(const import::ImportedTexture& t, QString& source, QString& error) {
    QImage image;
    QString format;
    if (!t.file.empty()) {
        source = QString::fromStdString(t.file.string());
        QImageReader reader(source);
        format = QFileInfo(source).suffix().toLower();
        image = reader.read();
    } else if (!t.encoded.empty()) {
        source = QStringLiteral("embedded %1").arg(QString::fromStdString(t.reference));
        format = QString::fromStdString(t.formatHint);
        image = QImage::fromData(t.encoded.data(), int(t.encoded.size()));
    } else if (t.width > 0 && t.height > 0 &&
               t.rgba.size() == size_t(t.width) * size_t(t.height) * 4) {
        source = QStringLiteral("embedded %1").arg(QString::fromStdString(t.reference));
        image =
            QImage(t.rgba.data(), t.width, t.height, t.width * 4, QImage::Format_RGBA8888).copy();
    }
    if (image.isNull())
        error = tr("texture %1: Qt cannot read this image (%2 is not among the image formats it "
                   "reads: %3); "
                   "the checker is shown")
                    .arg(source, format.isEmpty() ? tr("its format") : format,
                         QString::fromLatin1(QImageReader::supportedImageFormats().join(' ')));
    return image;
}

// The scene's clips applied to `character`, once a mapping that matches fewer than half of
// its animated joints has been confirmed by the user (nullopt with an error otherwise).
std::optional<import::AppliedAnimation> applyConfirmed(const import::ImportedScene& scene,
                                                       const core::Character& character,
                                                       const QString& path, LoadControl* control,
                                                       core::Report& report) {
    const QString name = QFileInfo(path).fileName();
    const std::string file = name.toStdString();
    if (scene.clips.empty()) {
        report.error(file, 0, "no animation in this file");
        return std::nullopt;
    }
    const core::JointMapping mapping = import::mapAnimationJoints(scene, character);
    // No match at all is an error applyAnimation() reports; nothing to ask about.
    if (mapping.needsConfirmation && mapping.matchedCount > 0 &&
        !confirmMapping({name, QString::fromStdString(character.name), mapping}, control)) {
        report.error(file, 0,
                     control && control->cancel.load()
                         ? std::string("import cancelled")
                         : "not applied: the joint mapping was not confirmed (" +
                               core::describeMapping(mapping) + ")");
        return std::nullopt;
    }
    return import::applyAnimation(scene.skeleton(), scene.clips, character, mapping, report, file);
}

void appendReport(LoadOutcome& outcome, const QString& path, const import::ImportReport& report) {
    if (!outcome.importReport.isEmpty()) outcome.importReport += QStringLiteral("\n\n");
    outcome.importReport += QStringLiteral("== %1 ==\n").arg(QFileInfo(path).fileName()) +
                            QString::fromStdString(import::formatImportReport(report)).trimmed();
}
#endif

}  // namespace

bool isSeedFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("basemesh") || suffix == QLatin1String("skeleton") ||
           suffix == QLatin1String("animation");
}

bool isImportFile(const QString& path) {
#if SKIN_HAVE_IMPORT
    return !isSeedFile(path) && import::isSupportedFile(toPath(path));
#else
    (void)path;
    return false;
#endif
}

QStringList importExtensions() {
    QStringList out;
#if SKIN_HAVE_IMPORT
    for (const std::string& e : import::supportedExtensions()) {
        const QString ext = QString::fromStdString(e);
        if (!isSeedFile(QStringLiteral("x.") + ext)) out << ext;
    }
#endif
    return out;
}

bool isMotionFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return isImportFile(path) &&
           (suffix == QLatin1String("bvh") || suffix == QLatin1String("md5anim"));
}

QString characterFileFilter() {
    const QStringList imported = importExtensions();
    QStringList filters;
    if (imported.isEmpty()) {
        filters << tr("Skinned meshes (*.basemesh)");
    } else {
        filters << tr("All supported (*.basemesh %1)").arg(patterns(imported))
                << tr("Skinned meshes (*.basemesh)")
                << tr("Imported scenes (%1)").arg(patterns(imported));
    }
    return (filters << tr("All files (*)")).join(QStringLiteral(";;"));
}

QString animationFileFilter() {
    const QStringList imported = importExtensions();
    QStringList filters;
    if (imported.isEmpty()) {
        filters << tr("Animations (*.animation)");
    } else {
        filters << tr("All supported (*.animation %1)").arg(patterns(imported))
                << tr("Animations (*.animation)")
                << tr("Imported scenes (%1)").arg(patterns(imported));
    }
    return (filters << tr("All files (*)")).join(QStringLiteral(";;"));
}

bool importCharacterFile(const QString& path, LoadControl* control, LoadOutcome& outcome) {
#if SKIN_HAVE_IMPORT
    core::Report report;
    auto scene = importFile(path, control, report);
    if (scene && !scene->character)
        report.error(
            QFileInfo(path).fileName().toStdString(), 0,
            "holds animation only: open a character first, then open this file as an animation");
    if (!scene || report.hasErrors()) {
        outcome = failureOf(path, report);
        return false;
    }
    outcome.warnings += warningsOf(report);
    appendReport(outcome, path, scene->report);
    const QString absolute = QFileInfo(path).absoluteFilePath();
    appendClips(outcome, std::move(scene->clips), absolute);
    if (scene->texture) {
        QString source, error;
        outcome.texture = decodeTexture(*scene->texture, source, error);
        outcome.texturePath = outcome.texture.isNull() ? QString() : source;
        if (!error.isEmpty())
            outcome.warnings +=
                (outcome.warnings.isEmpty() ? QString() : QStringLiteral("\n")) + error;
    }
    outcome.character = std::make_shared<const core::Character>(std::move(*scene->character));
    outcome.characterPath = absolute;
    return true;
#else
    (void)control;
    outcome.failedFile = path;
    outcome.message = tr("%1: this build cannot import it").arg(QFileInfo(path).fileName());
    return false;
#endif
}

bool importAnimationFile(const core::Character& character, const QString& path,
                         LoadControl* control, LoadOutcome& outcome,
                         std::vector<core::Animation>& clips) {
#if SKIN_HAVE_IMPORT
    core::Report report;
    auto scene = importFile(path, control, report);
    std::optional<import::AppliedAnimation> applied;
    if (scene && !report.hasErrors())
        applied = applyConfirmed(*scene, character, path, control, report);
    if (!applied || report.hasErrors()) {
        const QString warnings = outcome.warnings;
        outcome = failureOf(path, report);
        outcome.warnings = warnings;
        return false;
    }
    if (report.hasWarnings()) outcome.warnings += warningsOf(report) + '\n';
    appendReport(outcome, path, scene->report);
    clips = std::move(applied->clips);
    return true;
#else
    (void)character;
    (void)control;
    (void)clips;
    outcome.failedFile = path;
    outcome.message = tr("%1: this build cannot import it").arg(QFileInfo(path).fileName());
    return false;
#endif
}

}  // namespace ui::internal
