#include "core/analysis/clip_scan.h"

#include <optional>
#include <string>

namespace core {

namespace {

const char* const kScan = "compare scan";

std::string backendName(const ScanSide& side) {
    return side.backend ? side.backend->info().name : std::string("(none)");
}

// Skins `pose` with one side into `positions` (sized by the caller). False with a message
// naming the backend when its skin() refuses (unprepared, or another character's size).
bool skinSide(const ScanSide& side, const Pose& pose, std::span<glm::vec3> positions, double time,
              Report& report) {
    if (side.backend->skin(pose, positions, {})) return true;
    report.error({}, 0,
                 std::string(kScan) + ": backend " + backendName(side) + " failed to skin at " +
                     std::to_string(time) + " s (is it prepared for this character?)");
    return false;
}

bool sidesPresent(const ScanSide& a, const ScanSide& b, Report& report) {
    if (a.backend && b.backend) return true;
    report.error({}, 0,
                 std::string(kScan) + ": backend " + (a.backend ? "B" : "A") + " is missing");
    return false;
}

// The request's parts, and that each backend's method can deform the clip exactly (a seed
// method refuses a clip that scales joints: acceptsClip()).
bool validRequest(const ScanRequest& request, Report& report) {
    if (!request.character || !request.clip) {
        report.error({}, 0,
                     std::string(kScan) + ": no " + (request.character ? "clip" : "character"));
        return false;
    }
    if (!sidesPresent(request.a, request.b, report)) return false;
    const Character& character = *request.character;
    if (!checkAnimationFits(character, *request.clip, request.clip->name(), report)) return false;
    for (const ScanSide* side : {&request.a, &request.b})
        if (!acceptsClip(*side->backend->info().module, character, *request.clip, report))
            return false;
    return true;
}

struct ScanBuffers {
    Pose poseA, poseB;
    std::vector<glm::vec3> positionsA, positionsB;
};

// Skins the bind pose with both sides: a backend that is not prepared for the character
// fails here, before any time is scanned.
bool bothCanSkin(const ScanRequest& request, ScanBuffers& buffers, Report& report) {
    const std::size_t vertices = std::size_t(request.character->mesh.vertexCount());
    buffers.positionsA.resize(vertices);
    buffers.positionsB.resize(vertices);
    const Pose& bind = request.character->bindPose;
    return skinSide(request.a, bind, buffers.positionsA, 0.0, report) &&
           skinSide(request.b, bind, buffers.positionsB, 0.0, report);
}

}  // namespace

ScanResult scanClip(const ScanRequest& request, const ScanCallbacks& callbacks, Report& report) {
    ScanResult result;
    ScanBuffers buffers;
    if (!validRequest(request, report) || !bothCanSkin(request, buffers, report)) {
        result.ok = false;
        return result;
    }
    const Character& character = *request.character;
    CollapseTracker trackerA(character, *request.a.backend->info().module);
    CollapseTracker trackerB(character, *request.b.backend->info().module);
    const int total = int(request.times.size());
    result.points.reserve(request.times.size());
    for (int i = 0; i < total; ++i) {
        if (callbacks.cancelled && callbacks.cancelled()) {
            result.cancelled = true;
            break;
        }
        const double t = request.times[std::size_t(i)];
        sample(*request.clip, t, request.a.options, buffers.poseA);
        sample(*request.clip, t, request.b.options, buffers.poseB);
        if (!skinSide(request.a, buffers.poseA, buffers.positionsA, t, report) ||
            !skinSide(request.b, buffers.poseB, buffers.positionsB, t, report)) {
            result.ok = false;
            break;
        }
        result.points.push_back(
            {t, differenceStats(buffers.positionsA, buffers.positionsB, request.threshold)});
        trackerA.add(t, buffers.poseA, buffers.positionsA);
        trackerB.add(t, buffers.poseB, buffers.positionsB);
        if (callbacks.progress) callbacks.progress(i + 1, total);
    }
    result.collapseA = trackerA.findings();
    result.collapseB = trackerB.findings();
    return result;
}

bool compareAt(const Character& character, const Animation* clip, double time, const ScanSide& a,
               const ScanSide& b, double threshold, std::vector<glm::vec3>& positionsA,
               std::vector<glm::vec3>& positionsB, DifferenceStats& stats, Report& report) {
    if (!sidesPresent(a, b, report)) return false;
    if (clip && !checkAnimationFits(character, *clip, clip->name(), report)) return false;
    // Per-thread poses: the live figures run every frame, so they reuse their buffers.
    thread_local Pose poseA, poseB;
    if (clip) {
        sample(*clip, time, a.options, poseA);
        sample(*clip, time, b.options, poseB);
    }
    const Pose& pa = clip ? poseA : character.bindPose;
    const Pose& pb = clip ? poseB : character.bindPose;
    positionsA.resize(std::size_t(character.mesh.vertexCount()));
    positionsB.resize(std::size_t(character.mesh.vertexCount()));
    if (!skinSide(a, pa, positionsA, time, report) || !skinSide(b, pb, positionsB, time, report))
        return false;
    stats = differenceStats(positionsA, positionsB, threshold);
    return true;
}

}  // namespace core
