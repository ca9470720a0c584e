#include "ui/document.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>

#include "ui/internal/format.h"
#include "ui/internal/import_loading.h"
#include "ui/internal/loading.h"

namespace ui {

namespace {

QString fileNameOf(const QString& path) {
    return QFileInfo(path).fileName();
}

}  // namespace

QString describeCharacter(const core::Character& character) {
    return QStringLiteral("%1 · %2 joints · %3 vertices · %4 triangles")
        .arg(QString::fromStdString(character.name))
        .arg(character.skeleton.jointCount())
        .arg(character.mesh.vertexCount())
        .arg(character.mesh.triangleCount());
}

Document::Document(QObject* parent) : QObject(parent) {}

Document::~Document() {
    // Let running imports stop early; their results are dropped with the watchers.
    for (const auto& control : m_controls) control->cancel.store(true);
}

const core::Animation* Document::animation(int index) const {
    if (index < 0 || index >= static_cast<int>(m_clips.size())) return nullptr;
    return m_clips[static_cast<size_t>(index)].animation.get();
}

void Document::openCharacter(const QString& meshPath, const QStringList& animations) {
    loadCharacter(tr("Loading %1…").arg(fileNameOf(meshPath)), meshPath, animations, {});
}

void Document::loadCharacter(const QString& description, const QString& meshPath,
                             const QStringList& animations, std::function<void()> afterSuccess) {
    ++m_characterRequests;  // a request still running for the old one is dropped on arrival
    startLoad(
        description,
        [meshPath, animations](internal::LoadControl* control) {
            return internal::loadCharacterFiles(meshPath, animations, control);
        },
        std::move(afterSuccess));
}

void Document::openAnimations(const QStringList& paths) {
    if (paths.isEmpty()) return;
    if (!m_character) {
        emit loadFailed(paths.front(), tr("Open a character first: an animation drives the "
                                          "joints of a loaded character."));
        return;
    }
    std::shared_ptr<const core::Character> character = m_character;
    // Clips of files not read again stay: new clips are named apart from them ("Motion (2)").
    QStringList kept;
    for (const Clip& clip : m_clips)
        if (!paths.contains(clip.path)) kept << QString::fromStdString(clip.animation->name());
    startLoad(tr("Loading %1…").arg(fileNameOf(paths.front())),
              [character, paths, kept](internal::LoadControl* control) {
                  return internal::loadAnimationFiles(character, paths, control, kept);
              });
}

void Document::reload(std::function<void()> afterReload) {
    if (!m_character) return;
    QStringList clipPaths;
    for (const Clip& clip : m_clips) clipPaths << clip.path;
    loadCharacter(tr("Reloading %1…").arg(fileNameOf(m_characterPath)), m_characterPath, clipPaths,
                  std::move(afterReload));
}

void Document::startLoad(const QString& description, LoadWork work,
                         std::function<void()> afterSuccess) {
    const int characterRequest = m_characterRequests;
    auto control = std::make_shared<internal::LoadControl>();
    m_controls.push_back(control);
    auto* watcher = new QFutureWatcher<LoadOutcome>(this);
    connect(watcher, &QFutureWatcher<LoadOutcome>::finished, this,
            [this, watcher, characterRequest, afterSuccess, control] {
                watcher->deleteLater();
                std::erase(m_controls, control);
                const bool ok =
                    applyOutcome(watcher->result(), characterRequest, control->cancel.load());
                if (ok && afterSuccess) afterSuccess();
                if (--m_pending == 0) emit loadingChanged(false);
            });
    if (m_pending++ == 0) emit loadingChanged(true);
    emit loadStarted(description);
    // The worker holds its own reference: the control outlives the Document if need be.
    watcher->setFuture(
        QtConcurrent::run([work = std::move(work), control] { return work(control.get()); }));
}

void Document::cancelLoading() {
    for (const auto& control : m_controls) control->cancel.store(true);
}

double Document::loadProgress() const {
    for (auto it = m_controls.rbegin(); it != m_controls.rend(); ++it) {
        const int permille = (*it)->progress.load();
        if (permille >= 0) return permille / 1000.0;
    }
    return -1.0;
}

bool Document::waitForIdle(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (isLoading() && timer.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    return !isLoading();
}

bool Document::applyOutcome(LoadOutcome outcome, int characterRequest, bool cancelled) {
    if (cancelled && outcome.ok) {  // finished before it saw the flag: drop it all the same
        outcome.ok = false;
        outcome.failedFile = outcome.characterPath.isEmpty() && !outcome.clips.empty()
                                 ? outcome.clips.front().path
                                 : outcome.characterPath;
        outcome.message = tr("%1: import cancelled").arg(fileNameOf(outcome.failedFile));
    }
    // A character request overtaken by a newer one is dropped; so are clips read for a
    // character that has been replaced meanwhile (they were checked against the old one).
    if (outcome.character && characterRequest != m_characterRequests) return false;
    if (outcome.ok && !outcome.character && outcome.clipsCheckedAgainst != m_character) {
        outcome.ok = false;
        outcome.failedFile = outcome.clips.empty() ? QString() : outcome.clips.front().path;
        outcome.message =
            tr("The character changed while the animation was loading; open it again.");
    }
    if (!outcome.ok) {
        emit loadFailed(outcome.failedFile, outcome.message);
        return false;
    }
    // The report is this load's before anyone hears of the load (MainWindow offers it).
    m_lastImportReport = outcome.importReport;
    if (outcome.character) {
        const QString description = describeCharacter(*outcome.character);
        applyCharacter(outcome);
        emit loadSucceeded(description, outcome.warnings);
    } else {
        const int count = static_cast<int>(outcome.clips.size());
        emit clipsChanged(mergeClips(std::move(outcome.clips)));
        emit loadSucceeded(tr("%1 loaded").arg(countOf(count, tr("clip"), tr("clips"))),
                           outcome.warnings);
    }
    if (!m_lastImportReport.isEmpty()) emit importReportReady(m_lastImportReport);
    return true;
}

void Document::applyCharacter(LoadOutcome& outcome) {
    m_character = std::move(outcome.character);
    m_characterPath = outcome.characterPath;
    m_texture = std::move(outcome.texture);
    m_texturePath = outcome.texturePath;
    m_clips = std::move(outcome.clips);
    emit characterChanged();
}

int Document::mergeClips(std::vector<Clip> clips) {
    // A path already loaded is replaced by its new read (an imported file gives several
    // clips: all of its old ones go, the new ones take the place of the first).
    int firstNew = -1;
    size_t i = 0;
    while (i < clips.size()) {
        const QString path = clips[i].path;
        size_t end = i;
        while (end < clips.size() && clips[end].path == path) ++end;
        auto same = std::find_if(m_clips.begin(), m_clips.end(),
                                 [&](const Clip& c) { return c.path == path; });
        const auto at = same - m_clips.begin();
        if (same != m_clips.end())
            std::erase_if(m_clips, [&](const Clip& c) { return c.path == path; });
        m_clips.insert(m_clips.begin() + at,
                       std::make_move_iterator(clips.begin() + static_cast<std::ptrdiff_t>(i)),
                       std::make_move_iterator(clips.begin() + static_cast<std::ptrdiff_t>(end)));
        if (firstNew < 0) firstNew = static_cast<int>(at);
        i = end;
    }
    return firstNew;
}

}  // namespace ui
