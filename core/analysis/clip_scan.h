#pragma once
// A clip scan: two backends (any two of the registry: methods, devices) deform the same
// character at every scan time of a clip (scanTimes(): keys and mid-keys), and their
// difference (deformation_difference.h) and each one's collapse findings
// (collapse_check.h) are collected. What the Compare panel's "Scan clip" and
// `skinspect-cli compare --scan` run.
//
// The backends are the caller's, prepared for the character; GPU backends need their
// OpenGL context current on the calling thread (their skin() reads back what the GPU
// computed). A and B may sample the clip in different interpolation spaces. The scan
// allocates its buffers once, then nothing per time.

#include <functional>
#include <vector>

#include "core/analysis/collapse_check.h"
#include "core/analysis/deformation_difference.h"
#include "core/animation.h"
#include "core/character.h"
#include "core/report.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"

namespace core {

struct ScanSide {
    SkinningBackend* backend = nullptr;  // prepared for the character
    SampleOptions options;               // how the clip is sampled for this side
};

struct ScanRequest {
    const Character* character = nullptr;
    const Animation* clip = nullptr;  // the character's joint count
    ScanSide a;
    ScanSide b;
    std::vector<double> times;  // seconds; usually scanTimes(*clip, options.looping)
    double threshold = 0.001;   // metres, for DifferenceStats::aboveThreshold
};

struct ScanPoint {
    double time = 0.0;
    DifferenceStats stats;
};

struct ScanResult {
    std::vector<ScanPoint> points;           // one per time scanned, in request order
    std::vector<CollapseFinding> collapseA;  // findings for A's method and output
    std::vector<CollapseFinding> collapseB;
    bool cancelled = false;  // stopped early: `points` holds the times done
    bool ok = true;          // false: a backend's skin() failed (message in the report)
};

struct ScanCallbacks {
    std::function<void(int done, int total)> progress;  // after each time
    std::function<bool()> cancelled;                    // polled before each time
};

// Checks the request (non-null parts, joint counts, each method able to deform the clip
// exactly: acceptsClip(), so a seed method refuses a clip that scales joints; both
// backends able to skin: each skins the bind pose once, which an unprepared backend
// refuses), then scans. Errors go to `report` (ok = false, no points): "compare scan: no
// clip", "compare scan: backend cpu-dqs failed to skin at 0.000000 s (is it prepared for
// this character?)", or checkAnimationFits() / acceptsClip()'s own message. A skin()
// failing mid-scan stops the scan with ok = false and the points done so far; the findings
// cover those points.
ScanResult scanClip(const ScanRequest& request, const ScanCallbacks& callbacks, Report& report);

// The difference at one time (the live figures): both sides sample `clip` (nullptr: the
// bind pose) at `time` and skin into `positionsA` / `positionsB` (resized to the vertex
// count). False with a message when a backend is missing or fails, or the clip does not
// fit the character. Sampling reuses per-thread pose buffers: no allocation once warm.
bool compareAt(const Character& character, const Animation* clip, double time, const ScanSide& a,
               const ScanSide& b, double threshold, std::vector<glm::vec3>& positionsA,
               std::vector<glm::vec3>& positionsB, DifferenceStats& stats, Report& report);

}  // namespace core
