#include "ui/internal/import_loading.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "ui/internal/loading.h"

#if SKIN_HAVE_IMPORT
#include "import/apply_animation.h"
#include "import/import_report.h"
#include "import/import_scene.h"
#endif

namespace ui::internal {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ui::Session", text); }

QString patterns(const QStringList& extensions) {
    QStringList out;
    for (const QString& e : extensions) out << QStringLiteral("*.") + e;
    return out.join(' ');
}

#if SKIN_HAVE_IMPORT
std::optional<import::ImportedScene> importFile(const QString& path, LoadControl* control,
                                                core::Report& report) {
    import::ImportOptions options;
    if (control) {
        options.cancel = &control->cancel;
        options.progress = [control](float fraction) {
            control->progress.store(static_cast<int>(fraction * 1000.0f));
            return !control->cancel.load();
        };
    }
    auto scene = import::importScene(toPath(path), options, report);
    if (control) control->progress.store(-1);
    return scene;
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
    return isImportFile(path) && (suffix == QLatin1String("bvh") || suffix == QLatin1String("md5anim"));
}

QString characterFileFilter() {
    const QStringList imported = importExtensions();
    QStringList filters;
    if (imported.isEmpty()) {
        filters << tr("Skinned meshes (*.basemesh)");
    } else {
        filters << tr("All supported (*.basemesh %1)").arg(patterns(imported))
                << tr("Skinned meshes (*.basemesh)") << tr("Imported scenes (%1)").arg(patterns(imported));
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
                << tr("Animations (*.animation)") << tr("Imported scenes (%1)").arg(patterns(imported));
    }
    return (filters << tr("All files (*)")).join(QStringLiteral(";;"));
}

bool importCharacterFile(const QString& path, LoadControl* control, LoadOutcome& outcome) {
#if SKIN_HAVE_IMPORT
    core::Report report;
    auto scene = importFile(path, control, report);
    if (scene && !scene->character)
        report.error(QFileInfo(path).fileName().toStdString(), 0,
                     "holds animation only: open a character first, then open this file as an animation");
    if (!scene || report.hasErrors()) {
        outcome = failureOf(path, report);
        return false;
    }
    outcome.warnings += warningsOf(report);
    appendReport(outcome, path, scene->report);
    const QString absolute = QFileInfo(path).absoluteFilePath();
    for (core::Animation& clip : scene->clips)
        outcome.clips.push_back({std::make_shared<const core::Animation>(std::move(clip)), absolute});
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

bool importAnimationFile(const core::Character& character, const QString& path, LoadControl* control,
                         LoadOutcome& outcome) {
#if SKIN_HAVE_IMPORT
    core::Report report;
    auto scene = importFile(path, control, report);
    std::optional<import::AppliedAnimation> applied;
    if (scene && !report.hasErrors()) {
        if (scene->clips.empty())
            report.error(QFileInfo(path).fileName().toStdString(), 0, "no animation in this file");
        else
            applied = import::applyAnimation(*scene, character, report, QFileInfo(path).fileName().toStdString());
    }
    if (!applied || report.hasErrors()) {
        const QString warnings = outcome.warnings;
        outcome = failureOf(path, report);
        outcome.warnings = warnings;
        return false;
    }
    if (report.hasWarnings()) outcome.warnings += warningsOf(report) + '\n';
    appendReport(outcome, path, scene->report);
    const QString absolute = QFileInfo(path).absoluteFilePath();
    for (core::Animation& clip : applied->clips)
        outcome.clips.push_back({std::make_shared<const core::Animation>(std::move(clip)), absolute});
    return true;
#else
    (void)character;
    (void)control;
    outcome.failedFile = path;
    outcome.message = tr("%1: this build cannot import it").arg(QFileInfo(path).fileName());
    return false;
#endif
}

}  // namespace ui::internal
