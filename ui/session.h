#pragma once
// The editor's state over one Document (Tiled separates its MapDocument, editor and
// preferences the same way; settings live in ui/preferences.h).
//
// The Session owns the Document (the character and clips the user opened, and their
// loading) and holds what the user does with it: the clip shown and the playback clock, the
// selection, pose-mode edits, display options and the skinning backend. Docks and the
// viewport never talk to each other: they read from the Session (and its document()) and
// write to it through its setters. Every setter emits its …Changed signal only when the
// value actually changes, so two widgets showing the same value cannot ping-pong.
//
// The Session hears of the Document's changes first (it connects in its constructor): it
// resets the indices that mean nothing for a new character, then emits its own
// characterChanged() / clipsChanged(), which is what the docks listen to, so that a dock
// never sees the new content with the old selection.

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/animation.h"
#include "core/character.h"
#include "core/pose.h"
#include "core/pose_edit.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"
#include "ui/document.h"
#include "ui/view_overlays.h"
#include "ui/viewport_state.h"

namespace ui {

namespace internal {
class DeformationProbe;
}  // namespace internal
class Comparison;

class Session : public QObject {
    Q_OBJECT
public:
    enum class DisplayMode {
        Shaded,
        Wireframe,
        WeightHeatmap,
        DominantJoint,
        InfluenceCount,
        WeightError,
        Difference,   // |A - B| of the Comparison's two backends per vertex
        VolumeChange  // log2 one-ring area ratio of the active backend's deformation
    };
    Q_ENUM(DisplayMode)

    explicit Session(QObject* parent = nullptr);
    ~Session() override;

    // What the user opened (never null; owned by the Session).
    Document* document() const { return m_document; }
    // Reads the character and every clip again from their files (Document::reload), keeping
    // the current clip, time, playing state, selection and pose edits (indices the new
    // files no longer have are dropped; edits are kept when the joint count is the same).
    void reload();
    int currentClip() const { return m_currentClip; }  // -1 when there is no clip
    const core::Animation* currentAnimation() const;

    // --- Playback -------------------------------------------------------------------
    double time() const { return m_playback.time(); }
    double duration() const { return m_playback.duration(); }
    bool isPlaying() const { return m_playback.isPlaying(); }
    double speed() const { return m_playback.speed(); }
    bool isLooping() const { return m_playback.isLooping(); }
    core::Interpolation interpolation() const { return m_interpolation; }
    // Local (default: each joint's channels, as files and engines mean them) or World (the
    // seed lab's lerp / slerp of world poses between keys, for teaching).
    core::InterpolationSpace interpolationSpace() const { return m_interpolationSpace; }
    // Blending: the pose is the current clip crossfaded in local joint space with clip
    // blendClip() (sampled at the same time) by blendWeight() (0: the current clip alone).
    int blendClip() const { return m_blendClip; }  // -1 for none
    double blendWeight() const { return m_blendWeight; }
    // True while crossfadeTo() ramps the weight.
    bool isCrossfading() const { return m_crossfadeSeconds > 0.0 && m_blendClip >= 0; }
    // The key interval of the current time ({0, 0, 0} without a clip).
    core::KeyInterval keyInterval() const;
    // The pose at the current time (the bind pose without a clip; empty without character).
    const core::Pose& pose() const { return m_pose; }

    // --- Pose mode ------------------------------------------------------------------
    // Rotations typed by hand per joint (core/pose_edit.h: Euler degrees, intrinsic X-Y-Z in
    // the joint's own frame), applied on top of the sampled pose, which pose() then returns:
    // the mesh, the skeleton and every panel follow them through the active backend.
    // Cleared when the character changes; kept across clips and times.
    glm::vec3 jointEdit(int joint) const;  // zero for none or an index out of range
    bool hasPoseEdits() const;
    int editedJointCount() const;
    // True: the edits apply to the bind pose, the clip is ignored. False (default): to the
    // clip's pose at the current time (the bind pose without a clip).
    bool isPoseOnBind() const { return m_poseOnBind; }
    // The pose as it is now (edits applied) as a one-key clip named `name`, for export as
    // a seed .animation or in a glTF file; null without a character.
    std::shared_ptr<const core::Animation> poseAsClip(const std::string& name) const;

    // --- Deformed mesh (CPU, the current backend's method) ---------------------------
    // Vertex positions / normals of the character at the current pose, computed on first
    // use after a change by the CPU backend of the chosen backend's method module
    // (cpu-lbs-seed for gpu-lbs-seed, cpu-dqs for gpu-dqs), so export, picking and the weights
    // panel match the image without a GL context. Empty without a character.
    // (Skinning the whole mesh: for what needs every vertex, picking by ray and export.)
    // When that CPU backend refuses the character they hold the bind pose, and the backend
    // notice says so.
    std::span<const glm::vec3> deformedPositions();
    std::span<const glm::vec3> deformedNormals();
    // One vertex at the current pose, by the chosen backend's method (its double-precision
    // formula, core::deriveVertex): what the viewport's marker and the weights panel follow
    // while playing, without skinning the mesh every frame. The bind position for an
    // index out of range or without a character.
    glm::vec3 deformedVertex(int vertex) const;
    // How many times the whole mesh was skinned on the CPU for deformedPositions() (tests:
    // playing with a vertex selected must not do it every frame).
    int wholeMeshSkinCount() const { return m_wholeMeshSkins; }

    // --- Selection and display ------------------------------------------------------
    int selectedJoint() const { return m_selectedJoint; }    // -1 for none
    int selectedVertex() const { return m_selectedVertex; }  // -1 for none
    int heatmapJoint() const { return m_heatmapJoint; }
    DisplayMode displayMode() const { return m_displayMode; }
    bool isSkeletonVisible() const { return m_skeletonVisible; }
    // The orientation aids drawn over the character (grid, axes, joint names; never null).
    ViewOverlays* overlays() const { return m_overlays; }

    // --- Backends -------------------------------------------------------------------
    // The registry every backend is created from: render::allBackends(), the application's
    // one registry (CPU and GPU backends).
    const core::BackendRegistry& backends() const;
    QString backendName() const { return m_backendName; }
    // Deforms the current character with any backend of backends() and returns what that
    // backend computed (GPU backends: read back from the GPU, in an offscreen context of the
    // probe's own): for comparing backends and devices. Follows the character.
    internal::DeformationProbe& deformationProbe();
    // The Compare panel's state and live difference (owned by the Session, never null).
    Comparison* comparison() const { return m_comparison; }
    // Why the backend was last replaced (a seed-formula backend refused a clip that scales
    // joints, and the matrix palette of the same device took over); empty when it was not.
    QString backendNotice() const { return m_backendNotice; }
    // Why the renderer refused the backend `name` for this character (its context lacks
    // what it needs, ...), or empty. Refusals last until the character changes.
    QString backendRefusal(const QString& name) const { return m_refusals.value(name); }
    // The viewport could not prepare the backend `name` and keeps running `running` (empty:
    // none yet): `name` is marked refused with `reason`, the selection goes to `running`
    // (else to the first backend not refused, preferring gpu-lbs-seed and cpu-lbs-palette)
    // and the backend notice says what happened.
    void refuseBackend(const QString& name, const QString& reason, const QString& running);
    // How the viewport makes its frames and what it reports of them (never null).
    ViewportState* viewportState() const { return m_viewportState; }

    bool isFrameDriven() const { return m_frameDriven; }
    static constexpr int kFrameStallMs = 250;
    static constexpr int kPlayTimerMs = 15;  // the timer's period when no viewport drives
    // How many times the clock was advanced (tick()), and how many of those the Session's
    // timer did while frame-driven (a stall), for tests of the one-clock rule.
    int tickCount() const { return m_ticks; }
    int stallTickCount() const { return m_stallTicks; }

    // For tests: the wall clock the playback runs on (seconds, monotonic).
    void setWallClock(std::function<double()> clock);

public slots:
    void setCurrentClip(int index);
    void setTime(double seconds);
    void setPlaying(bool playing);
    void togglePlaying() { setPlaying(!isPlaying()); }
    void setSpeed(double speed);
    void setLooping(bool looping);
    void setInterpolation(core::Interpolation interpolation);
    void setInterpolationSpace(core::InterpolationSpace space);
    // -1 (or the current clip, or an index out of range) ends blending.
    void setBlendClip(int index);
    void setBlendWeight(double weight);  // clamped to [0, 1]
    // Ramps the blend weight to 1 over `seconds` of wall time (playing or not; from the
    // current weight when already blending with `index`, else from 0), then
    // makes `index` the current clip at the same time and ends blending. seconds <= 0
    // switches at once.
    void crossfadeTo(int index, double seconds);
    void stepKey(int delta);  // pauses, then moves to the previous / next key frame
    void goToKey(int key);    // pauses, then moves to that key frame (clamped to the clip)
    void goToFirstKey();
    void goToLastKey();
    // Advances the clock to now: the pose, and every …Changed it implies. Called before each
    // frame by the viewport that drives the clock (setFrameDriven), else by the Session's
    // own timer while playing or crossfading.
    void tick();
    // One clock: true while a viewport draws continuously during playback and calls tick()
    // before each frame. The Session's timer then ticks only when no tick came for
    // kFrameStallMs (the viewport hidden, minimised or covered), so the pose and the docks
    // are updated once per drawn frame, never twice.
    void setFrameDriven(bool driven);

    // Also sets the heatmap joint when joint >= 0 (a joint chosen in the tree is shown).
    // Pose mode. Indices out of range and non-finite angles are ignored.
    void setJointEdit(int joint, const glm::vec3& degrees);
    void resetJointEdit(int joint) { setJointEdit(joint, glm::vec3(0.0f)); }
    void resetAllEdits();
    // Turns `joint` by `worldRotation` (about its own position, world space) on top of how it
    // is posed now, through its edit (core::editAfterWorldRotation): the viewport's drag.
    void turnJoint(int joint, const glm::quat& worldRotation);
    void setPoseOnBind(bool onBind);

    void setSelectedJoint(int joint);
    void setSelectedVertex(int vertex);
    void setHeatmapJoint(int joint);
    void setDisplayMode(ui::Session::DisplayMode mode);
    void setSkeletonVisible(bool visible);
    // Unknown names are ignored (returns without a change).
    void setBackendName(const QString& name);

signals:
    // The document's character was replaced and the editor state reset for it (selection,
    // edits, refusals; the first clip current).
    void characterChanged();
    // Clips were added to the document; the current clip is valid for the new list.
    void clipsChanged();
    void currentClipChanged(int index);
    void timeChanged(double seconds);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void loopingChanged(bool looping);
    void interpolationChanged(core::Interpolation interpolation);
    void interpolationSpaceChanged(core::InterpolationSpace space);
    void blendChanged();  // blend clip or weight
    void backendNoticeChanged(const QString& notice);
    void backendRefusalsChanged();
    void poseChanged();
    void poseEditsChanged();  // a joint's edit, or all of them, changed
    void poseOnBindChanged(bool onBind);
    void selectedJointChanged(int joint);
    void selectedVertexChanged(int vertex);
    void heatmapJointChanged(int joint);
    void displayModeChanged(ui::Session::DisplayMode mode);
    void skeletonVisibleChanged(bool visible);
    void backendNameChanged(const QString& name);

private:
    void onCharacterReplaced();
    void onClipsAdded(int firstNew);
    const core::Character* character() const { return m_document->character().get(); }
    const std::vector<Clip>& clips() const { return m_document->clips(); }
    void syncPlaybackClip();
    void afterClockChange(double previousTime, bool previouslyPlaying);
    void updatePose();
    void applyPoseEdits();  // session_pose.cpp
    const core::Animation* blendAnimation() const;
    void advanceCrossfade();
    void onPlayTimer();
    void clearBlend();
    void checkBackendFitsClip();
    void prepareCpuBackend();
    void ensureDeformed();
    double now() const;

    Document* m_document = nullptr;  // child QObject
    int m_currentClip = -1;

    core::Playback m_playback;
    core::Interpolation m_interpolation = core::Interpolation::Slerp;
    core::InterpolationSpace m_interpolationSpace = core::InterpolationSpace::Local;
    int m_blendClip = -1;
    double m_blendWeight = 0.0;
    double m_crossfadeSeconds = 0.0;  // > 0 while crossfading
    double m_crossfadeStart = 0.0;    // wall time
    double m_crossfadeFrom = 0.0;     // the weight the crossfade started from
    core::Pose m_pose;
    std::vector<glm::vec3> m_jointEdits;   // pose mode, degrees; empty: no edit
    core::JointEditScratch m_editScratch;  // applyJointEdits' arrays, kept across frames
    bool m_poseOnBind = false;
    core::Pose m_clipPose;   // the current clip's sample, while blending
    core::Pose m_blendPose;  // the blend clip's sample
    QElapsedTimer m_clock;
    std::function<double()> m_wallClock;
    QTimer m_playTimer;
    bool m_frameDriven = false;
    double m_lastTick = -1.0;  // wall time of the last tick()
    int m_ticks = 0;
    int m_stallTicks = 0;

    std::unique_ptr<core::SkinningBackend> m_cpuBackend;  // for picking, inspector, export
    std::unique_ptr<internal::DeformationProbe> m_probe;  // made on first use
    Comparison* m_comparison = nullptr;                   // child QObject
    ViewOverlays* m_overlays = nullptr;                   // child QObject
    ViewportState* m_viewportState = nullptr;             // child QObject
    std::vector<glm::vec3> m_deformedPositions;
    int m_wholeMeshSkins = 0;
    std::vector<glm::vec3> m_deformedNormals;
    bool m_deformedDirty = true;

    int m_selectedJoint = -1;
    int m_selectedVertex = -1;
    int m_heatmapJoint = 0;
    DisplayMode m_displayMode = DisplayMode::Shaded;
    bool m_skeletonVisible = true;
    QString m_backendName;
    QString m_backendNotice;
    QHash<QString, QString> m_refusals;  // backend name -> why the renderer refused it
};

}  // namespace ui
