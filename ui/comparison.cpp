#include "ui/comparison.h"

#include <QTimer>
#include <atomic>
#include <cmath>

#include "ui/internal/deformation_probe.h"
#include "ui/internal/volume_field.h"
#include "ui/session.h"

namespace ui {

namespace {

// Versions are unique across every Comparison and both fields: the renderer keeps one
// upload per kind of data and compares only the number (DrawOptions::scalarVersion), so
// the difference and the volume field, or two sessions, must never share one.
std::uint64_t nextVersion() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

using Mode = Session::DisplayMode;

}  // namespace

Comparison::Comparison(Session* session)
    : QObject(session), m_session(session), m_volume(std::make_unique<internal::VolumeField>()) {
    m_backendA = session->backendName();
    m_backendB = partnerOf(session->backends(), m_backendA);
    m_spaceA = m_spaceB = session->interpolationSpace();
    connect(session, &Session::poseChanged, this, [this] {
        invalidate();
        m_volume->invalidate();
        emit volumeChanged();
    });
    // The spaces, looping and interpolation reach the poses the sides sample; the pose of
    // the Session itself changes too, but not when only a side's space decides.
    connect(session, &Session::interpolationSpaceChanged, this, &Comparison::invalidate);
    connect(session, &Session::loopingChanged, this, &Comparison::invalidate);
    connect(session, &Session::interpolationChanged, this, &Comparison::invalidate);
    connect(session, &Session::blendChanged, this, &Comparison::invalidate);
    connect(session, &Session::characterChanged, this, &Comparison::onCharacterChanged);
    connect(session, &Session::backendNameChanged, this, &Comparison::onSessionBackendChanged);
    connect(session, &Session::displayModeChanged, this, &Comparison::updateActive);
}

Comparison::~Comparison() = default;

QString Comparison::partnerOf(const core::BackendRegistry& registry, const QString& name) {
    const core::BackendInfo* info = registry.find(name.toStdString());
    if (!info) return name;
    const core::SkinningMethod wanted = info->method() == core::SkinningMethod::LinearBlend
                                            ? core::SkinningMethod::DualQuaternion
                                            : core::SkinningMethod::LinearBlend;
    for (const core::BackendInfo& other : registry.list())
        if (other.device == info->device && other.method() == wanted)
            return QString::fromStdString(other.name);
    return name;
}

// --- Settings ---------------------------------------------------------------------------

void Comparison::onSessionBackendChanged() {
    // The active backend also decides the volume field (Session::deformedPositions()).
    m_volume->invalidate();
    emit volumeChanged();
    if (!m_followSession) return;
    const QString a = m_session->backendName();
    const QString b = partnerOf(m_session->backends(), a);
    if (a != m_backendA) {
        m_backendA = a;
        emit backendAChanged(a);
    }
    if (b != m_backendB) {
        m_backendB = b;
        emit backendBChanged(b);
    }
    invalidate();
}

void Comparison::setBackendA(const QString& name) {
    if (!m_session->backends().find(name.toStdString())) return;
    m_followSession = false;
    if (name == m_backendA) return;
    m_backendA = name;
    emit backendAChanged(name);
    invalidate();
}

void Comparison::setBackendB(const QString& name) {
    if (!m_session->backends().find(name.toStdString())) return;
    m_followSession = false;
    if (name == m_backendB) return;
    m_backendB = name;
    emit backendBChanged(name);
    invalidate();
}

void Comparison::setSpaceA(core::InterpolationSpace space) {
    if (space == m_spaceA) return;
    m_spaceA = space;
    emit spaceAChanged(space);
    invalidate();
}

void Comparison::setSpaceB(core::InterpolationSpace space) {
    if (space == m_spaceB) return;
    m_spaceB = space;
    emit spaceBChanged(space);
    invalidate();
}

void Comparison::setThresholdMm(double mm) {
    if (std::isnan(mm)) return;
    mm = std::max(mm, 0.0);
    if (mm == m_thresholdMm) return;
    m_thresholdMm = mm;
    emit thresholdChanged(mm);
    // Only the count above the threshold changes: no new deformation.
    if (!m_dirty && !m_distances.empty()) {
        m_stats = core::differenceStats(m_distances, m_thresholdMm / 1000.0);
        m_announcePending = true;
        QTimer::singleShot(0, this, &Comparison::announce);
    }
}

void Comparison::setAutoRange(bool on) {
    if (on == m_autoRange) return;
    m_autoRange = on;
    emit autoRangeChanged(on);
}

void Comparison::setRangeMaxMm(double mm) {
    if (!(mm > 0.0) || !std::isfinite(mm) || mm == m_rangeMaxMm) return;
    m_rangeMaxMm = mm;
    emit rangeMaxChanged(mm);
}

void Comparison::setGhostVisible(bool on) {
    if (on == m_ghost) return;
    m_ghost = on;
    emit ghostVisibleChanged(on);
    updateActive();
}

void Comparison::setPanelVisible(bool visible) {
    if (visible == m_panelVisible) return;
    m_panelVisible = visible;
    updateActive();
}

bool Comparison::isActive() const {
    return m_panelVisible || m_ghost || m_session->displayMode() == Mode::Difference;
}

void Comparison::updateActive() {
    const bool active = isActive();
    if (active == m_wasActive) return;
    m_wasActive = active;
    if (active && m_dirty) QTimer::singleShot(0, this, &Comparison::ensureFresh);
    emit activeChanged(active);
}

// --- Recomputation ------------------------------------------------------------------------

void Comparison::onCharacterChanged() {
    m_volume->setCharacter(m_session->document()->character());
    emit volumeChanged();
    invalidate();
}

void Comparison::invalidate() {
    const bool wasDirty = m_dirty;
    m_dirty = true;
    // One recomputation per burst of changes, from the event loop (unless a read comes
    // first); nothing while nobody looks.
    if (!wasDirty && isActive()) QTimer::singleShot(0, this, &Comparison::ensureFresh);
}

void Comparison::ensureFresh() {
    if (m_dirty && isActive()) recompute();
    announce();
}

void Comparison::refresh() {
    ensureFresh();
}

void Comparison::announce() {
    if (!m_announcePending) return;
    m_announcePending = false;
    emit resultsChanged();
}

void Comparison::clearResults() {
    m_positionsA.clear();
    m_positionsB.clear();
    m_distances.clear();
    m_stats = core::DifferenceStats{};
}

bool Comparison::choosePoses(const core::Pose*& poseA, const core::Pose*& poseB) {
    const core::Animation* clip = m_session->currentAnimation();
    const core::InterpolationSpace own = m_session->interpolationSpace();
    const bool blending = m_session->blendClip() >= 0 && m_session->blendWeight() > 0.0;
    if (!clip || (m_spaceA == own && m_spaceB == own)) {
        poseA = poseB = &m_session->pose();  // the Session's, blend included
        return false;
    }
    // A side in another space: both sample the current clip alone, each in its space.
    core::SampleOptions options{m_session->isLooping(), m_session->interpolation(), m_spaceA};
    core::sample(*clip, m_session->time(), options, m_poseA);
    options.space = m_spaceB;
    core::sample(*clip, m_session->time(), options, m_poseB);
    poseA = &m_poseA;
    poseB = &m_poseB;
    return blending;
}

bool Comparison::deformSide(const QString& name, const core::Pose& pose,
                            std::vector<glm::vec3>& out) {
    QString why;
    if (m_session->deformationProbe().deform(name.toStdString(), pose, out, nullptr, &why))
        return true;
    m_error = tr("%1: %2").arg(name, why);
    return false;
}

void Comparison::recompute() {
    m_dirty = false;
    m_announcePending = true;
    m_version = nextVersion();
    m_error.clear();
    m_blendIgnored = false;
    if (!m_session->document()->character()) return clearResults();
    const core::Pose* poseA = nullptr;
    const core::Pose* poseB = nullptr;
    m_blendIgnored = choosePoses(poseA, poseB);
    if (!deformSide(m_backendA, *poseA, m_positionsA) ||
        !deformSide(m_backendB, *poseB, m_positionsB))
        return clearResults();
    m_distances.resize(m_positionsA.size());
    core::vertexDistances(m_positionsA, m_positionsB, m_distances);
    m_stats = core::differenceStats(m_distances, m_thresholdMm / 1000.0);
}

// --- Results ------------------------------------------------------------------------------

const core::DifferenceStats& Comparison::stats() {
    if (m_dirty && isActive()) recompute();
    return m_stats;
}

std::span<const float> Comparison::distances() {
    if (m_dirty && isActive()) recompute();
    return m_distances;
}

std::span<const glm::vec3> Comparison::positionsA() {
    if (m_dirty && isActive()) recompute();
    return m_positionsA;
}

std::span<const glm::vec3> Comparison::positionsB() {
    if (m_dirty && isActive()) recompute();
    return m_positionsB;
}

QString Comparison::errorString() {
    if (m_dirty && isActive()) recompute();
    return m_error;
}

bool Comparison::blendIgnored() {
    if (m_dirty && isActive()) recompute();
    return m_blendIgnored;
}

std::uint64_t Comparison::resultVersion() {
    if (m_dirty && isActive()) recompute();
    return m_version;
}

double Comparison::displayMaxMetres() {
    if (!m_autoRange) return m_rangeMaxMm / 1000.0;
    return std::max(stats().maxDistance, kMinimumRangeMetres);
}

double Comparison::modelSize() const {
    const auto character = m_session->document()->character();
    return character ? static_cast<double>(character->mesh.size()) : 0.0;
}

std::span<const float> Comparison::volumeLogRatio() {
    if (!m_volume->isDirty()) return m_volume->values({}, 0);
    return m_volume->values(m_session->deformedPositions(), nextVersion());
}

std::uint64_t Comparison::volumeVersion() {
    volumeLogRatio();
    return m_volume->version();
}

}  // namespace ui
