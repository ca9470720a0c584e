#include "ui/internal/loading.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "core/clip_names.h"
#include "core/io/animation_io.h"
#include "ui/internal/import_loading.h"

namespace ui::internal {

namespace {

QString toQString(const std::string& s) {
    return QString::fromStdString(s);
}

// Reads each animation for `character`; appends to outcome.clips. False on the first error.
bool readClips(const core::Character& character, const QStringList& paths, LoadControl* control,
               LoadOutcome& outcome, const QStringList& keptClipNames) {
    const int jointCount = character.skeleton.jointCount();
    for (const QString& path : paths) {
        std::vector<core::Animation> clips;
        if (isImportFile(path)) {
            if (!importAnimationFile(character, path, control, outcome, clips)) return false;
            appendClips(outcome, std::move(clips), QFileInfo(path).absoluteFilePath(),
                        keptClipNames);
            continue;
        }
        core::Report report;
        std::optional<core::Animation> animation = core::io::readAnimationFile(
            toPath(path), jointCount, report, character.skeleton.parents());
        if (animation) core::checkAnimationFits(character, *animation, path.toStdString(), report);
        if (!animation || report.hasErrors()) {
            const QString warnings = outcome.warnings;
            outcome = failureOf(path, report);
            outcome.warnings = warnings;
            return false;
        }
        if (report.hasWarnings()) outcome.warnings += warningsOf(report) + '\n';
        clips.push_back(std::move(*animation));
        appendClips(outcome, std::move(clips), QFileInfo(path).absoluteFilePath(), keptClipNames);
    }
    return true;
}

}  // namespace

void appendClips(LoadOutcome& outcome, std::vector<core::Animation> clips, const QString& path,
                 const QStringList& keptClipNames) {
    std::vector<std::string> used;
    for (const QString& name : keptClipNames) used.push_back(name.toStdString());
    for (const Clip& clip : outcome.clips) used.push_back(clip.animation->name());
    for (core::Animation& clip : clips) {
        clip.setName(core::uniqueClipName(used, clip.name()));
        used.push_back(clip.name());
        outcome.clips.push_back({std::make_shared<const core::Animation>(std::move(clip)), path});
    }
}

// Fills the outcome's failure fields from `report` (which holds an error).
LoadOutcome failureOf(const QString& file, const core::Report& report) {
    LoadOutcome outcome;
    outcome.failedFile = file;
    QStringList errors;
    for (const core::Diagnostic& d : report.items())
        if (d.severity == core::Severity::Error) errors << toQString(d.text());
    outcome.message = errors.join('\n');
    return outcome;
}

QString warningsOf(const core::Report& report) {
    QStringList warnings;
    for (const core::Diagnostic& d : report.items())
        if (d.severity == core::Severity::Warning) warnings << toQString(d.text());
    return warnings.join('\n');
}

QString findTexture(const QString& meshPath) {
    const QFileInfo mesh(meshPath);
    const QString stem = mesh.completeBaseName();
    const QDir dir = mesh.absoluteDir();
    for (const QString& candidate :
         {stem + ".png", QStringLiteral("texture.png"), "../texture/" + stem + ".png",
          QStringLiteral("../texture/texture.png")}) {
        const QString path = QDir::cleanPath(dir.filePath(candidate));
        if (QFileInfo(path).isFile()) return path;
    }
    return {};
}

std::filesystem::path toPath(const QString& path) {
    return std::filesystem::path(QFile::encodeName(path).toStdString());
}

LoadOutcome loadCharacterFiles(const QString& meshPath, const QStringList& animations,
                               LoadControl* control) {
    LoadOutcome outcome;
    std::shared_ptr<const core::Character> shared;
    if (isImportFile(meshPath)) {
        if (!importCharacterFile(meshPath, control, outcome)) return outcome;
        if (!outcome.warnings.isEmpty()) outcome.warnings += '\n';
        shared = std::move(outcome.character);
    } else {
        core::Report report;
        std::optional<core::Character> character = core::loadCharacter(toPath(meshPath), report);
        if (!character) return failureOf(meshPath, report);
        outcome.warnings = report.hasWarnings() ? warningsOf(report) + '\n' : QString();
        shared = std::make_shared<const core::Character>(std::move(*character));
    }
    // The scene's own clips come with it (a reload lists its path among the clips).
    QStringList others;
    const QString absolute = QFileInfo(meshPath).absoluteFilePath();
    for (const QString& path : animations)
        if (QFileInfo(path).absoluteFilePath() != absolute && !others.contains(path))
            others << path;
    if (!readClips(*shared, others, control, outcome, {})) return outcome;
    outcome.character = std::move(shared);
    outcome.characterPath = absolute;
    if (outcome.texture.isNull())
        outcome.texturePath = findTexture(meshPath);  // imports bring their own
    if (outcome.texture.isNull() && !outcome.texturePath.isEmpty() &&
        !outcome.texture.load(outcome.texturePath)) {
        outcome.warnings =
            (outcome.warnings + '\n' +
             QStringLiteral("%1: not a readable image, drawing a checker").arg(outcome.texturePath))
                .trimmed();
        outcome.texturePath.clear();
    }
    outcome.ok = true;
    outcome.warnings = outcome.warnings.trimmed();
    return outcome;
}

LoadOutcome loadAnimationFiles(std::shared_ptr<const core::Character> character,
                               const QStringList& animations, LoadControl* control,
                               const QStringList& keptClipNames) {
    LoadOutcome outcome;
    QStringList unique;
    for (const QString& path : animations)
        if (!unique.contains(path)) unique << path;
    if (!readClips(*character, unique, control, outcome, keptClipNames)) return outcome;
    outcome.clipsCheckedAgainst = std::move(character);
    outcome.ok = true;
    outcome.warnings = outcome.warnings.trimmed();
    return outcome;
}

}  // namespace ui::internal
