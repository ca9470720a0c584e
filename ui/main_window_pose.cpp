// MainWindow: File ▸ Export Pose (the pose shown, pose mode's hand rotations included, as a
// one-key clip).
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>

#include "core/io/animation_io.h"
#if SKIN_HAVE_IMPORT
#include "import/export_gltf.h"
#endif
#include "ui/internal/loading.h"
#include "ui/main_window.h"
#include "ui/preferences.h"
#include "ui/session.h"

namespace ui {

namespace {

QString poseFilters() {
#if SKIN_HAVE_IMPORT
    return QObject::tr(
        "Seed animation, one key (*.animation);;glTF 2.0 binary (*.glb);;glTF 2.0 (*.gltf)");
#else
    return QObject::tr("Seed animation, one key (*.animation)");
#endif
}

}  // namespace

void MainWindow::exportPoseDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Pose"), suggestedName(prefs::SaveKind::Pose, ".animation"), poseFilters());
    if (path.isEmpty()) return;
    prefs::rememberSaveDirectory(prefs::SaveKind::Pose, path);
    QString error;
    if (exportPose(path, &error))
        statusBar()->showMessage(
            tr("Exported the pose to %1 %2").arg(QDir::toNativeSeparators(path), error).trimmed(),
            8000);
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

bool MainWindow::exportPose(const QString& path, QString* error) {
    auto fail = [error](const QString& text) {
        if (error) *error = text;
        return false;
    };
    const auto character = m_session->document()->character();
    if (!character) return fail(tr("No character is loaded."));
    const QString suffix = QFileInfo(path).suffix().toLower();
    const bool gltf = suffix == QLatin1String("gltf") || suffix == QLatin1String("glb");
    if (suffix != QLatin1String("animation") && !gltf)
        return fail(tr("%1: the file name must end in .animation, .gltf or .glb.")
                        .arg(QDir::toNativeSeparators(path)));
    if (refusesToOverwriteAnInput(path, error)) return false;
    const auto clip = m_session->poseAsClip(QFileInfo(path).completeBaseName().toStdString());
    if (!clip) return fail(tr("The pose could not be made into a clip."));
    core::Report report;
    if (!gltf) {
        if (!core::io::writeAnimationFile(internal::toPath(path), *clip, report))
            return fail(QString::fromStdString(report.text()).trimmed());
        if (error) error->clear();
        return true;
    }
#if SKIN_HAVE_IMPORT
    if (refusesToOverwriteAnInput(
            QString::fromStdString(internal::toPath(path).replace_extension(".bin").string()),
            error))
        return false;
    const std::vector<const core::Animation*> clips{clip.get()};
    const bool ok = ::import::exportGltf(internal::toPath(path), *character, clips, report);
    if (error) *error = QString::fromStdString(report.text()).trimmed();
    return ok;
#else
    return fail(tr("This build has no glTF export (it was built without Assimp)."));
#endif
}

}  // namespace ui
