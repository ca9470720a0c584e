// MainWindow: the file dialogs, export, screenshots and the help boxes (the window's
// construction, menus and settings are in main_window.cpp).

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>

#include "core/io/obj_writer.h"
#if SKIN_HAVE_IMPORT
#include "import/export_gltf.h"
#endif
#include "ui/internal/import_loading.h"
#include "ui/internal/loading.h"
#include "ui/main_window.h"
#include "ui/preferences.h"

#include "core/io/atomic_file.h"
#include "render/offscreen.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace ui {

namespace {

void setError(QString* error, const QString& text) {
    if (error) *error = text;
}

}  // namespace

QString MainWindow::dialogDirectory() const {
    const QString last = prefs::read(prefs::kOpenDirectory);
    if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
    if (!m_dataDirectory.isEmpty()) return m_dataDirectory;
    return QStandardPaths::writableLocation(QStandardPaths::HomeLocation);
}

void MainWindow::rememberDirectory(const QString& file) {
    prefs::write(prefs::kOpenDirectory, QFileInfo(file).absolutePath());
}

QString MainWindow::suggestedName(prefs::SaveKind kind, const QString& suffix) const {
    const auto character = m_session->document()->character();
    QString name =
        character ? QString::fromStdString(character->name) : QStringLiteral("skinspect");
    if (const core::Animation* clip = m_session->currentAnimation())
        name += QStringLiteral("_%1_%2s")
                    .arg(QString::fromStdString(clip->name()))
                    .arg(m_session->time(), 0, 'f', 2);
    return QDir(prefs::saveDirectory(kind)).filePath(name + suffix);
}

void MainWindow::openCharacterDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Character"), dialogDirectory(),
                                                      internal::characterFileFilter());
    if (!path.isEmpty()) openCharacterFile(path);
}

void MainWindow::openCharacterFile(const QString& path) {
    if (!internal::isMotionFile(path) || !m_session->document()->hasCharacter())
        return openFiles({path});
    // Motion capture has a skeleton and its motion but no mesh: as a character it is a stick
    // figure; it can also drive the character already open. Ask, rather than pick silently.
    const QString name = QFileInfo(path).fileName();
    const QString current = QString::fromStdString(m_session->document()->character()->name);
    auto* box =
        new QMessageBox(QMessageBox::Question, tr("Open %1").arg(name),
                        tr("%1 is motion capture: a skeleton and its motion, no mesh.").arg(name),
                        QMessageBox::NoButton, this);
    box->setObjectName(QStringLiteral("motionFileDialog"));
    box->setInformativeText(
        tr("Open it as its own character (a stick figure), or add its motion to %1 as a clip "
           "(joints matched by name)?")
            .arg(current));
    QPushButton* own = box->addButton(tr("Open as Character"), QMessageBox::AcceptRole);
    own->setObjectName(QStringLiteral("openAsCharacterButton"));
    QPushButton* add = box->addButton(tr("Add to %1").arg(current), QMessageBox::ActionRole);
    add->setObjectName(QStringLiteral("addAsClipButton"));
    box->addButton(QMessageBox::Cancel);
    box->setDefaultButton(own);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    connect(box, &QMessageBox::buttonClicked, this, [this, path, own, add](QAbstractButton* b) {
        rememberDirectory(path);
        m_pendingRecent = {path};
        if (b == own)
            m_session->document()->openCharacter(path, {});
        else if (b == add)
            m_session->document()->openAnimations({path});
        else
            m_pendingRecent.clear();
    });
    box->open();
}

void MainWindow::openAnimationDialog() {
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, tr("Open Animation"), dialogDirectory(), internal::animationFileFilter());
    if (!paths.isEmpty()) openFiles(paths);
}

void MainWindow::exportDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Deformed Mesh"), suggestedName(prefs::SaveKind::DeformedMesh, ".obj"),
        tr("Wavefront OBJ (*.obj)"));
    if (path.isEmpty()) return;
    prefs::rememberSaveDirectory(prefs::SaveKind::DeformedMesh, path);
    QString error;
    if (exportDeformedMesh(path, &error))
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 6000);
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

void MainWindow::exportGltfDialog() {
    const auto character = m_session->document()->character();
    const QString name =
        character ? QString::fromStdString(character->name) : QStringLiteral("skinspect");
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Character as glTF"),
        QDir(prefs::saveDirectory(prefs::SaveKind::Gltf)).filePath(name + ".glb"),
        tr("glTF 2.0 binary (*.glb);;glTF 2.0 (*.gltf)"));
    if (path.isEmpty()) return;
    prefs::rememberSaveDirectory(prefs::SaveKind::Gltf, path);
    QString error;
    if (exportCharacterGltf(path, &error))  // `error` then holds the warnings, if any
        statusBar()->showMessage(
            tr("Exported %1 %2").arg(QDir::toNativeSeparators(path), error).trimmed(), 10000);
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

void MainWindow::screenshotDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save Screenshot"), suggestedName(prefs::SaveKind::Screenshot, ".png"),
        tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    prefs::rememberSaveDirectory(prefs::SaveKind::Screenshot, path);
    QString error;
    if (saveScreenshot(path, &error))
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 6000);
    else
        QMessageBox::warning(this, tr("Screenshot failed"), error);
}

bool MainWindow::refusesToOverwriteAnInput(const QString& path, QString* error) const {
    std::vector<std::filesystem::path> inputs;
    if (!m_session->document()->characterPath().isEmpty()) {
        inputs.push_back(internal::toPath(m_session->document()->characterPath()));
        inputs.push_back(core::skeletonPathFor(inputs.back()));
    }
    for (const Clip& clip : m_session->document()->clips())
        if (!clip.path.isEmpty()) inputs.push_back(internal::toPath(clip.path));
    if (!m_session->document()->texturePath().isEmpty())
        inputs.push_back(internal::toPath(m_session->document()->texturePath()));
    if (!core::io::isSameFile(internal::toPath(path), inputs)) return false;
    setError(
        error,
        tr("%1 is one of the open files (the character, a clip or the texture): choose another "
           "name. Nothing was written.")
            .arg(QDir::toNativeSeparators(path)));
    return true;
}

bool MainWindow::exportDeformedMesh(const QString& path, QString* error) {
    const auto character = m_session->document()->character();
    if (!character) {
        setError(error, tr("No character is loaded."));
        return false;
    }
    const core::Animation* clip = m_session->currentAnimation();
    const std::string comment =
        QStringLiteral("%1 deformed by Skinspect (%2) at %3")
            .arg(QString::fromStdString(character->name), m_session->backendName(),
                 clip ? QStringLiteral("clip %1, t = %2 s")
                            .arg(QString::fromStdString(clip->name()))
                            .arg(m_session->time(), 0, 'f', 4)
                      : QStringLiteral("the bind pose"))
            .toStdString();
    if (refusesToOverwriteAnInput(path, error)) return false;
    core::Report report;
    const bool ok = core::io::writeObjFile(internal::toPath(path), character->mesh,
                                           m_session->deformedPositions(),
                                           m_session->deformedNormals(), comment, report);
    if (!ok) setError(error, QString::fromStdString(report.text()));
    return ok;
}

bool MainWindow::exportCharacterGltf(const QString& path, QString* error) {
    const auto character = m_session->document()->character();
    if (!character) {
        setError(error, tr("No character is loaded."));
        return false;
    }
#if SKIN_HAVE_IMPORT
    if (!import::isGltfExportPath(internal::toPath(path))) {
        setError(
            error,
            tr("%1: the file name must end in .gltf or .glb.").arg(QDir::toNativeSeparators(path)));
        return false;
    }
    if (refusesToOverwriteAnInput(path, error) ||
        refusesToOverwriteAnInput(
            QString::fromStdString(internal::toPath(path).replace_extension(".bin").string()),
            error))
        return false;
    std::vector<const core::Animation*> clips;
    for (const Clip& clip : m_session->document()->clips()) clips.push_back(clip.animation.get());
    core::Report report;
    const bool ok = import::exportGltf(internal::toPath(path), *character, clips, report);
    if (!ok || report.hasWarnings())
        setError(error, QString::fromStdString(report.text()).trimmed());
    return ok;
#else
    setError(error, tr("This build has no glTF export (it was built without Assimp)."));
    return false;
#endif
}

QImage MainWindow::grabWindow() {
    QImage window = grab().toImage();
    const QImage view = m_viewport->grabFramebuffer();
    if (view.isNull()) return window;
    QPainter painter(&window);
    const QRect target(m_viewport->mapTo(this, QPoint(0, 0)), m_viewport->size());
    painter.drawImage(target, view);
    return window;
}

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
    const QImage image = m_viewport->grabFramebuffer();
    if (image.isNull()) {
        setError(error, tr("The viewport has no image (OpenGL is not available)."));
        return false;
    }
    QString why;
    if (refusesToOverwriteAnInput(path, error)) return false;
    if (!render::savePng(image, path, &why)) {
        setError(error, why);
        return false;
    }
    return true;
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About Skinspect"),
        tr("<h3>Skinspect %1</h3><p>An inspector for skinned animated characters: skeleton, "
           "skin weights and skinning backends (CPU and GPU), frame by frame.</p>"
           "<p>Qt %2, OpenGL: %3</p>")
            .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion()),
                 m_session->viewportState()->rendererInfo().toHtmlEscaped()));
}

void MainWindow::showControls() {
    QMessageBox::information(
        this, tr("Mouse and Keyboard"),
        tr("<table cellpadding=3>"
           "<tr><td><b>Left drag</b></td><td>orbit</td></tr>"
           "<tr><td><b>Right or middle drag, Shift+left drag</b></td><td>pan</td></tr>"
           "<tr><td><b>Ctrl+left drag</b></td><td>turn the selected joint about the view axis "
           "(pose mode)</td></tr>"
           "<tr><td><b>Wheel</b></td><td>zoom</td></tr>"
           "<tr><td><b>Click</b></td><td>pick the joint or bone under the cursor, else the "
           "vertex</td></tr>"
           "<tr><td><b>F</b></td><td>frame the character</td></tr>"
           "<tr><td><b>Shift+F</b></td><td>frame the selected joint (with the joints under "
           "it) or vertex</td></tr>"
           "<tr><td><b>Space</b></td><td>play / pause</td></tr>"
           "<tr><td><b>← / →</b></td><td>previous / next key frame</td></tr>"
           "<tr><td><b>Home / End</b></td><td>first / last key frame</td></tr>"
           "<tr><td><b>L</b></td><td>loop on / off</td></tr>"
           "<tr><td><b>Ctrl+1 … Ctrl+6</b></td><td>display modes</td></tr>"
           "<tr><td><b>Ctrl+K</b></td><td>skeleton overlay</td></tr>"
           "<tr><td><b>Esc</b></td><td>clear the joint and vertex selection</td></tr>"
           "</table><p>Drop .basemesh and .animation files (or any format the importer reads, such "
           "as "
           "glTF, FBX, Collada or BVH) on the window to open them.</p>"));
}

}  // namespace ui
