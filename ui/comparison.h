#pragma once
// The Compare panel's state (Tiled-style, like the Session it belongs to): two backends A and
// B of the Session's registry, the interpolation space each samples the clip in, the
// threshold and legend range of the difference heatmap and the ghost wireframe; and, from
// them, the live difference of the two deformations at the Session's current time.
//
// Both deformations come from the backends themselves through Session::deformationProbe():
// a GPU backend's positions are what the GPU computed, read back, never a CPU recomputation.
//
// The pose each side deforms (the blending rule): when both sides sample in the Session's
// interpolation space, both deform the Session's own pose (blend included), so the
// difference is the methods' alone. When a side's space differs, both sides sample the
// current clip alone (no blend: blendIgnored() says so) at the Session's time, looping and
// interpolation, each in its own space. Without a clip: the bind pose.
//
// The work is done only while someone needs it (isActive(): the Compare dock is shown, the
// display mode is Difference, or the ghost is on). A change of pose, clip, character,
// backend or setting marks the results stale; they are recomputed on the next read of a
// result (the viewport's paint) or from the event loop, whichever comes first, and
// resultsChanged() follows once per recomputation. Setters emit their …Changed signal only
// on a real change.
//
// The volume change field (display mode VolumeChange) lives here too: the log2 one-ring
// area ratio (core::VolumeMeter) of the Session's deformed positions (the active method, on
// the CPU), recomputed on read after a pose, backend or character change.

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/analysis/deformation_difference.h"
#include "core/pose.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"

namespace ui {

class Session;

namespace internal {
class VolumeField;
}

class Comparison : public QObject {
    Q_OBJECT
public:
    static constexpr double kDefaultThresholdMm = 1.0;
    static constexpr double kDefaultRangeMaxMm = 10.0;
    // The auto range never goes below this (metres): identical backends give 0..1 nm, not a
    // degenerate ramp.
    static constexpr double kMinimumRangeMetres = 1e-9;
    // The volume heatmap's range, in log2 of the ring area ratio: ½× .. 2×.
    static constexpr float kVolumeRangeLog2 = 1.0f;

    // Owned by `session` (its child); follows its signals.
    explicit Comparison(Session* session);
    ~Comparison() override;
    Session* session() const { return m_session; }

    // --- Settings ----------------------------------------------------------------------
    // Backend names of Session::backends(). A starts as the Session's backend and B as
    // partnerOf(A); both follow the Session's backend until setBackendA/B() is called.
    QString backendA() const { return m_backendA; }
    QString backendB() const { return m_backendB; }
    core::InterpolationSpace spaceA() const { return m_spaceA; }
    core::InterpolationSpace spaceB() const { return m_spaceB; }
    // Millimetres: vertices farther apart count in DifferenceStats::aboveThreshold.
    double thresholdMm() const { return m_thresholdMm; }
    // Auto: the heatmap spans 0 .. the current largest distance; else 0 .. rangeMaxMm()
    // (larger distances in the clamp colour).
    bool isAutoRange() const { return m_autoRange; }
    double rangeMaxMm() const { return m_rangeMaxMm; }
    // The viewport draws B's deformation as a wireframe over the mesh.
    bool isGhostVisible() const { return m_ghost; }
    // Whether the Compare dock is shown (it tells: QDockWidget::visibilityChanged).
    bool isPanelVisible() const { return m_panelVisible; }
    // True while the results are kept up to date (see the header comment).
    bool isActive() const;

    // The other method of the same device: a linear blend backend's partner is that
    // device's first dual quaternion backend, any other's its first linear blend backend
    // (cpu-lbs-seed → cpu-dqs, gpu-dqs → gpu-lbs-seed). `name` itself when there is none.
    static QString partnerOf(const core::BackendRegistry& registry, const QString& name);

    // --- Results (recomputed on read when stale and active) ----------------------------
    // The summary at the current time; default (vertexCount 0) without character or on
    // error. Distances in metres.
    const core::DifferenceStats& stats();
    // |A − B| per vertex in metres (vertexCount entries; empty without result).
    std::span<const float> distances();
    // The two deformations (vertexCount entries each; empty without result).
    std::span<const glm::vec3> positionsA();
    std::span<const glm::vec3> positionsB();
    // Why there is no result: a backend refused the character or failed to deform; empty
    // when there is one (or no character).
    QString errorString();
    // True when the sides sample the clip alone although the Session blends two clips.
    bool blendIgnored();
    // Changes with every recomputation (process-wide unique, never 0): the viewport's
    // render::DrawOptions::scalarVersion / ghostVersion.
    std::uint64_t resultVersion();
    // The heatmap's upper end in metres: the range setting, or in auto the largest
    // distance (at least kMinimumRangeMetres).
    double displayMaxMetres();
    // The character's size (SkinnedMesh::size(), bind bounds diagonal, metres); 0 without.
    double modelSize() const;
    // Recomputes now when stale and active (tests; the getters do it themselves).
    void refresh();

    // --- Volume change (display mode VolumeChange) --------------------------------------
    // log2(ring area in the pose / in the bind shape) per vertex of the Session's deformed
    // positions; empty without character.
    std::span<const float> volumeLogRatio();
    std::uint64_t volumeVersion();  // as resultVersion(), for volumeLogRatio()

public slots:
    void setBackendA(const QString& name);  // unknown names are ignored
    void setBackendB(const QString& name);
    void setSpaceA(core::InterpolationSpace space);
    void setSpaceB(core::InterpolationSpace space);
    void setThresholdMm(double mm);  // clamped to >= 0; NaN ignored
    void setAutoRange(bool on);
    void setRangeMaxMm(double mm);  // > 0 (smaller values are ignored)
    void setGhostVisible(bool on);
    void setPanelVisible(bool visible);

signals:
    void backendAChanged(const QString& name);
    void backendBChanged(const QString& name);
    void spaceAChanged(core::InterpolationSpace space);
    void spaceBChanged(core::InterpolationSpace space);
    void thresholdChanged(double mm);
    void autoRangeChanged(bool on);
    void rangeMaxChanged(double mm);
    void ghostVisibleChanged(bool on);
    void activeChanged(bool active);
    // The live results were recomputed (or cleared): read them again.
    void resultsChanged();
    // The volume field is stale (pose, backend or character changed): redraw to read it.
    void volumeChanged();

private:
    void onSessionBackendChanged();
    void onCharacterChanged();
    void invalidate();
    void updateActive();
    void ensureFresh();
    void recompute();
    bool choosePoses(const core::Pose*& poseA, const core::Pose*& poseB);
    bool deformSide(const QString& name, const core::Pose& pose, std::vector<glm::vec3>& out);
    void clearResults();
    void announce();

    Session* m_session;
    QString m_backendA;
    QString m_backendB;
    bool m_followSession = true;  // A and B follow the Session's backend until chosen
    core::InterpolationSpace m_spaceA = core::InterpolationSpace::Local;
    core::InterpolationSpace m_spaceB = core::InterpolationSpace::Local;
    double m_thresholdMm = kDefaultThresholdMm;
    bool m_autoRange = true;
    double m_rangeMaxMm = kDefaultRangeMaxMm;
    bool m_ghost = false;
    bool m_panelVisible = false;
    bool m_wasActive = false;

    bool m_dirty = true;
    bool m_announcePending = false;
    core::Pose m_poseA;  // sampled when a side's space differs from the Session's
    core::Pose m_poseB;
    std::vector<glm::vec3> m_positionsA;
    std::vector<glm::vec3> m_positionsB;
    std::vector<float> m_distances;
    core::DifferenceStats m_stats;
    QString m_error;
    bool m_blendIgnored = false;
    std::uint64_t m_version = 0;
    std::unique_ptr<internal::VolumeField> m_volume;
};

}  // namespace ui
