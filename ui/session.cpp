#include "ui/session.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/vertex_derivation.h"
#include "render/gpu_backends.h"
#include "ui/comparison.h"
#include "ui/internal/deformation_probe.h"

namespace ui {

Session::Session(QObject* parent) : QObject(parent) {
    m_document = new Document(this);
    // First to hear: the editor state fits the new content before any dock hears of it.
    connect(m_document, &Document::characterChanged, this, &Session::onCharacterReplaced);
    connect(m_document, &Document::clipsChanged, this, &Session::onClipsAdded);
    m_backendName = QStringLiteral("cpu-lbs-seed");
    m_clock.start();
    m_playTimer.setInterval(kPlayTimerMs);
    m_playTimer.setTimerType(Qt::PreciseTimer);
    connect(&m_playTimer, &QTimer::timeout, this, &Session::onPlayTimer);
    m_overlays = new ViewOverlays(this);
    m_viewportState = new ViewportState(this);
    m_comparison = new Comparison(this);  // last: it reads the state above
}

Session::~Session() = default;

const core::BackendRegistry& Session::backends() const {
    return render::allBackends();
}

internal::DeformationProbe& Session::deformationProbe() {
    if (!m_probe) m_probe = std::make_unique<internal::DeformationProbe>(backends());
    m_probe->setCharacter(m_document->character());
    return *m_probe;
}

double Session::now() const {
    if (m_wallClock) return m_wallClock();
    return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
}

void Session::setWallClock(std::function<double()> clock) {
    m_wallClock = std::move(clock);
}

// --- The document's changes --------------------------------------------------------------

void Session::reload() {
    if (!m_document->hasCharacter()) return;
    const int clip = m_currentClip;
    const double t = time();
    const bool playing = isPlaying();
    const int joint = m_selectedJoint;
    const int vertex = m_selectedVertex;
    const int heatmap = m_heatmapJoint;
    const std::vector<glm::vec3> edits = m_jointEdits;
    m_document->reload([this, clip, t, playing, joint, vertex, heatmap, edits] {
        // The same file read again: keep what the user was looking at (out of range
        // indices, if the file changed, are dropped by the setters).
        setCurrentClip(clip);
        setTime(t);
        setPlaying(playing);
        setSelectedJoint(joint);
        setHeatmapJoint(heatmap);  // after the joint, which moves the heatmap with it
        setSelectedVertex(vertex);
        if (character() && !edits.empty() &&
            static_cast<int>(edits.size()) == character()->skeleton.jointCount()) {
            m_jointEdits = edits;  // kept when the skeleton kept its joint count
            updatePose();
            emit poseEditsChanged();
        }
    });
}

void Session::onCharacterReplaced() {
    m_currentClip = clips().empty() ? -1 : 0;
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

void Session::onClipsAdded(int firstNew) {
    if (m_currentClip >= static_cast<int>(clips().size()))
        m_currentClip = static_cast<int>(clips().size()) - 1;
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
    return m_document->animation(m_currentClip);
}

// --- Deformed mesh ----------------------------------------------------------------------

void Session::prepareCpuBackend() {
    m_cpuBackend.reset();
    m_deformedDirty = true;
    if (!character()) return;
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
    if (m_cpuBackend && !m_cpuBackend->prepare(*character(), report)) {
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
    if (!character() || vertex < 0 || vertex >= character()->mesh.vertexCount()) return {};
    const core::BackendInfo* chosen = backends().find(m_backendName.toStdString());
    const glm::vec3 bind = character()->mesh.positions()[static_cast<size_t>(vertex)];
    if (!chosen || !chosen->module || m_pose.jointCount() != character()->skeleton.jointCount())
        return bind;
    return glm::vec3(core::deriveVertex(*character(), m_pose, *chosen->module, vertex).position);
}

void Session::ensureDeformed() {
    if (!m_deformedDirty) return;
    m_deformedDirty = false;
    if (!character()) {
        m_deformedPositions.clear();
        m_deformedNormals.clear();
        return;
    }
    const auto n = static_cast<size_t>(character()->mesh.vertexCount());
    ++m_wholeMeshSkins;
    m_deformedPositions.resize(n);
    m_deformedNormals.resize(n);
    if (!m_cpuBackend || !m_cpuBackend->skin(m_pose, m_deformedPositions, m_deformedNormals)) {
        std::copy_n(character()->mesh.positions().begin(), n, m_deformedPositions.begin());
        std::copy_n(character()->mesh.normals().begin(), n, m_deformedNormals.begin());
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
    const int count = character() ? character()->skeleton.jointCount() : 0;
    if (joint < -1 || joint >= count) joint = -1;
    if (joint >= 0) setHeatmapJoint(joint);
    if (joint == m_selectedJoint) return;
    m_selectedJoint = joint;
    emit selectedJointChanged(joint);
}

void Session::setSelectedVertex(int vertex) {
    const int count = character() ? character()->mesh.vertexCount() : 0;
    if (vertex < -1 || vertex >= count) vertex = -1;
    if (vertex == m_selectedVertex) return;
    m_selectedVertex = vertex;
    emit selectedVertexChanged(vertex);
}

void Session::setHeatmapJoint(int joint) {
    const int count = character() ? character()->skeleton.jointCount() : 0;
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

}  // namespace ui
