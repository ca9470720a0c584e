#include "ui/session.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

#include "core/analysis/vertex_derivation.h"
#include "render/gpu_backends.h"
#include "ui/comparison.h"
#include "ui/internal/deformation_probe.h"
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

Session::Session(QObject* parent) : QObject(parent) {
    m_backendName = QStringLiteral("cpu-lbs-seed");
    m_clock.start();
    m_playTimer.setInterval(kPlayTimerMs);
    m_playTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_playTimer, &QTimer::timeout, this, &Session::onPlayTimer);
    m_overlays = new ViewOverlays(this);
    m_comparison = new Comparison(this);  // last: it reads the state above
}

Session::~Session() {
    // Let running imports stop early; their results are dropped with the watchers.
    for (const auto& control : m_controls) control->cancel.store(true);
}

const core::BackendRegistry& Session::backends() const {
    return render::allBackends();
}

internal::DeformationProbe& Session::deformationProbe() {
    if (!m_probe) m_probe = std::make_unique<internal::DeformationProbe>(backends());
    m_probe->setCharacter(m_character);
    return *m_probe;
}

double Session::now() const {
    if (m_wallClock) return m_wallClock();
    return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
}

void Session::setWallClock(std::function<double()> clock) {
    m_wallClock = std::move(clock);
}

// --- Loading ----------------------------------------------------------------------------

void Session::openCharacter(const QString& meshPath, const QStringList& animations) {
    ++m_characterRequests;
    startLoad(tr("Loading %1…").arg(fileNameOf(meshPath)),
              [meshPath, animations](internal::LoadControl* control) {
                  return internal::loadCharacterFiles(meshPath, animations, control);
              });
}

void Session::openAnimations(const QStringList& paths) {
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

void Session::reload() {
    if (!m_character) return;
    QStringList clipPaths;
    for (const Clip& clip : m_clips) clipPaths << clip.path;
    const int clip = m_currentClip;
    const double t = time();
    const bool playing = isPlaying();
    const int joint = m_selectedJoint;
    const int vertex = m_selectedVertex;
    const int heatmap = m_heatmapJoint;
    const std::vector<glm::vec3> edits = m_jointEdits;
    ++m_characterRequests;
    const QString mesh = m_characterPath;
    startLoad(
        tr("Reloading %1…").arg(fileNameOf(mesh)),
        [mesh, clipPaths](internal::LoadControl* control) {
            return internal::loadCharacterFiles(mesh, clipPaths, control);
        },
        [this, clip, t, playing, joint, vertex, heatmap, edits] {
            // The same file read again: keep what the user was looking at (out of range
            // indices, if the file changed, are dropped by the setters).
            setCurrentClip(clip);
            setTime(t);
            setPlaying(playing);
            setSelectedJoint(joint);
            setHeatmapJoint(heatmap);  // after the joint, which moves the heatmap with it
            setSelectedVertex(vertex);
            if (m_character && !edits.empty() &&
                static_cast<int>(edits.size()) == m_character->skeleton.jointCount()) {
                m_jointEdits = edits;  // kept when the skeleton kept its joint count
                updatePose();
                emit poseEditsChanged();
            }
        });
}

void Session::startLoad(const QString& description, LoadWork work,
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
    // The worker holds its own reference: the control outlives the Session if need be.
    watcher->setFuture(
        QtConcurrent::run([work = std::move(work), control] { return work(control.get()); }));
}

void Session::cancelLoading() {
    for (const auto& control : m_controls) control->cancel.store(true);
}

double Session::loadProgress() const {
    for (auto it = m_controls.rbegin(); it != m_controls.rend(); ++it) {
        const int permille = (*it)->progress.load();
        if (permille >= 0) return permille / 1000.0;
    }
    return -1.0;
}

bool Session::waitForIdle(int timeoutMs) {
    QElapsedTimer timer;
    timer.start();
    while (isLoading() && timer.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    return !isLoading();
}

bool Session::applyOutcome(LoadOutcome outcome, int characterRequest, bool cancelled) {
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
        mergeClips(std::move(outcome.clips));
        emit loadSucceeded(tr("%1 loaded").arg(countOf(count, tr("clip"), tr("clips"))),
                           outcome.warnings);
    }
    if (!m_lastImportReport.isEmpty()) emit importReportReady(m_lastImportReport);
    return true;
}

void Session::applyCharacter(LoadOutcome& outcome) {
    m_character = std::move(outcome.character);
    m_characterPath = outcome.characterPath;
    m_texture = std::move(outcome.texture);
    m_texturePath = outcome.texturePath;
    m_clips = std::move(outcome.clips);
    m_currentClip = m_clips.empty() ? -1 : 0;
    const bool blended = m_blendClip >= 0;
    clearBlend();
    // Indices of the old character mean nothing for the new one: reset them before anyone
    // hears of the change.
    m_selectedJoint = -1;
    m_selectedVertex = -1;
    m_heatmapJoint = 0;
    const bool edited = !m_jointEdits.empty();
    m_jointEdits.clear();  // they were typed for the old skeleton
    const bool refused = !m_refusals.isEmpty();
    m_refusals.clear();  // a backend refused for the old character may take the new one
    const bool wasPlaying = isPlaying();
    prepareCpuBackend();
    syncPlaybackClip();
    if (!currentAnimation()) m_playback.pause(now());  // nothing to play
    checkBackendFitsClip();
    updatePose();
    emit characterChanged();
    if (refused) emit backendRefusalsChanged();
    if (edited) emit poseEditsChanged();
    if (blended) emit blendChanged();
    emit clipsChanged();
    emit currentClipChanged(m_currentClip);
    emit timeChanged(time());
    emit selectedJointChanged(-1);
    emit selectedVertexChanged(-1);
    emit heatmapJointChanged(0);
    if (isPlaying() != wasPlaying) afterClockChange(time(), wasPlaying);
}

void Session::mergeClips(std::vector<Clip> clips) {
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
    if (m_currentClip >= static_cast<int>(m_clips.size()))
        m_currentClip = static_cast<int>(m_clips.size()) - 1;
    if (m_blendClip >= 0) {  // indices moved
        clearBlend();
        emit blendChanged();
    }
    emit clipsChanged();
    // Show the first clip of the request (restarting it if it was already current).
    if (firstNew == m_currentClip) {
        syncPlaybackClip();
        checkBackendFitsClip();
        updatePose();
        emit currentClipChanged(m_currentClip);
        emit timeChanged(time());
    } else {
        setCurrentClip(firstNew);
    }
}

const core::Animation* Session::currentAnimation() const {
    if (m_currentClip < 0 || m_currentClip >= static_cast<int>(m_clips.size())) return nullptr;
    return m_clips[static_cast<size_t>(m_currentClip)].animation.get();
}

// --- Deformed mesh ----------------------------------------------------------------------

void Session::prepareCpuBackend() {
    m_cpuBackend.reset();
    m_deformedDirty = true;
    if (!m_character) return;
    // The CPU twin of the chosen backend: same method, so picking and export match the image.
    const core::BackendInfo* chosen = backends().find(m_backendName.toStdString());
    std::string name = "cpu-lbs-seed";
    for (const core::BackendInfo& info : backends().list())
        if (chosen && info.device == core::SkinningDevice::Cpu && info.module == chosen->module) {
            name = info.name;
            break;
        }
    m_cpuBackend = backends().create(name);
    core::Report report;
    if (m_cpuBackend && !m_cpuBackend->prepare(*m_character, report)) {
        m_cpuBackend.reset();
        // Said, not swallowed: picking by ray and export fall back to the bind pose.
        m_backendNotice =
            tr("Picking and export use the bind pose: %1 refused this character "
               "(%2)")
                .arg(QString::fromStdString(name), QString::fromStdString(report.text()).trimmed());
        emit backendNoticeChanged(m_backendNotice);
    }
}

glm::vec3 Session::deformedVertex(int vertex) const {
    if (!m_character || vertex < 0 || vertex >= m_character->mesh.vertexCount()) return {};
    const core::BackendInfo* chosen = backends().find(m_backendName.toStdString());
    const glm::vec3 bind = m_character->mesh.positions()[static_cast<size_t>(vertex)];
    if (!chosen || !chosen->module || m_pose.jointCount() != m_character->skeleton.jointCount())
        return bind;
    return glm::vec3(core::deriveVertex(*m_character, m_pose, *chosen->module, vertex).position);
}

void Session::ensureDeformed() {
    if (!m_deformedDirty) return;
    m_deformedDirty = false;
    if (!m_character) {
        m_deformedPositions.clear();
        m_deformedNormals.clear();
        return;
    }
    const auto n = static_cast<size_t>(m_character->mesh.vertexCount());
    ++m_wholeMeshSkins;
    m_deformedPositions.resize(n);
    m_deformedNormals.resize(n);
    if (!m_cpuBackend || !m_cpuBackend->skin(m_pose, m_deformedPositions, m_deformedNormals)) {
        std::copy_n(m_character->mesh.positions().begin(), n, m_deformedPositions.begin());
        std::copy_n(m_character->mesh.normals().begin(), n, m_deformedNormals.begin());
    }
}

std::span<const glm::vec3> Session::deformedPositions() {
    ensureDeformed();
    return m_deformedPositions;
}

std::span<const glm::vec3> Session::deformedNormals() {
    ensureDeformed();
    return m_deformedNormals;
}

// --- Selection, display, backend ----------------------------------------------------------

void Session::setSelectedJoint(int joint) {
    const int count = m_character ? m_character->skeleton.jointCount() : 0;
    if (joint < -1 || joint >= count) joint = -1;
    if (joint >= 0) setHeatmapJoint(joint);
    if (joint == m_selectedJoint) return;
    m_selectedJoint = joint;
    emit selectedJointChanged(joint);
}

void Session::setSelectedVertex(int vertex) {
    const int count = m_character ? m_character->mesh.vertexCount() : 0;
    if (vertex < -1 || vertex >= count) vertex = -1;
    if (vertex == m_selectedVertex) return;
    m_selectedVertex = vertex;
    emit selectedVertexChanged(vertex);
}

void Session::setHeatmapJoint(int joint) {
    const int count = m_character ? m_character->skeleton.jointCount() : 0;
    if (joint < 0 || joint >= count || joint == m_heatmapJoint) return;
    m_heatmapJoint = joint;
    emit heatmapJointChanged(joint);
}

void Session::setDisplayMode(DisplayMode mode) {
    if (mode == m_displayMode) return;
    m_displayMode = mode;
    emit displayModeChanged(mode);
}

void Session::setSkeletonVisible(bool visible) {
    if (visible == m_skeletonVisible) return;
    m_skeletonVisible = visible;
    emit skeletonVisibleChanged(visible);
}

void Session::setBackendName(const QString& name) {
    if (name == m_backendName || !backends().find(name.toStdString())) return;
    m_backendName = name;
    if (!m_backendNotice.isEmpty()) {
        m_backendNotice.clear();
        emit backendNoticeChanged(m_backendNotice);
    }
    prepareCpuBackend();
    emit backendNameChanged(name);
    checkBackendFitsClip();  // may switch on to the palette, and say so
}

void Session::refuseBackend(const QString& name, const QString& reason, const QString& running) {
    m_refusals.insert(name, reason);
    QString next = running;
    if (next.isEmpty() || m_refusals.contains(next)) {
        next.clear();
        QStringList candidates = {QStringLiteral("gpu-lbs-seed"),
                                  QStringLiteral("cpu-lbs-palette")};
        for (const core::BackendInfo& info : backends().list())
            candidates << QString::fromStdString(info.name);
        for (const QString& candidate : candidates)
            if (!m_refusals.contains(candidate) && backends().find(candidate.toStdString())) {
                next = candidate;
                break;
            }
    }
    m_backendNotice = next.isEmpty() ? tr("%1 refused: %2").arg(name, reason)
                                     : tr("%1 refused: %2 — running %3.").arg(name, reason, next);
    emit backendRefusalsChanged();
    if (!next.isEmpty() && next != m_backendName) {
        m_backendName = next;
        prepareCpuBackend();
        emit backendNameChanged(next);
    }
    emit backendNoticeChanged(m_backendNotice);
}

void Session::setVsync(bool on) {
    if (on == m_vsync) return;
    m_vsync = on;
    emit vsyncChanged(on);
}

void Session::setAntialiasing(int samples) {
    samples = samples < 0 ? kAutoAntialiasing : (samples < 2 ? 0 : samples);
    if (samples == m_antialiasing) return;
    m_antialiasing = samples;
    emit antialiasingChanged(samples);
}

void Session::setFrameStats(const render::FrameStats& stats) {
    if (stats == m_frameStats) return;
    m_frameStats = stats;
    emit frameStatsChanged();
}

void Session::setRendererInfo(const QString& info) {
    if (info == m_rendererInfo) return;
    m_rendererInfo = info;
    emit rendererInfoChanged(info);
}

}  // namespace ui
