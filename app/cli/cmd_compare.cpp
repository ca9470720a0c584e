// skinspect-cli compare --mesh M [--anim A] [--clip C] --a BACKEND --b BACKEND
//                       [--interp local|world] [--a-space local|world]
//                       [--b-space local|world] [--nearest] [--once] [--allow-partial]
//                       [--time T | --scan] [--threshold MM] [--json]
// How far two backends' deformations of the same character are apart (core/analysis/
// clip_scan.h): at one time (default 0; the bind pose without a clip), or with --scan at
// every scan time of the clip (core::scanTimes: keys and mid-keys) with the collapse
// findings of each side. Both sides are real backends of the registry: a GPU one skins on
// the GPU and reads back (skin()), so CPU vs GPU compares what the devices computed.
// Distances are printed in millimetres. Exit 0; 2 for usage errors, load failures, unknown
// backends and backends that refuse the character or clip (as `skin`); 1 when a backend's
// skin() fails during the comparison.

#include <cmath>
#include <cstdio>

#include "app/cli/backend_set.h"
#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/json.h"
#include "app/cli/scene_loading.h"
#include "app/cli/shared_options.h"
#include "core/analysis/clip_scan.h"
#include "core/analysis/collapse_check.h"
#include "core/analysis/deformation_difference.h"

namespace cli {
namespace {

void printError(std::string message) {
    while (!message.empty() && message.back() == '\n') message.pop_back();  // Report::text()'s
    std::fprintf(stderr, "skinspect-cli compare: %s\n", message.c_str());
}

int fail(const std::string& message) {
    printError(message);
    return 2;
}

struct Side {
    const core::BackendInfo* info = nullptr;
    core::ScanSide scan;
    std::string space;  // "local" or "world", as given
};

struct Setup {
    std::optional<LoadedCharacter> loaded;
    std::vector<core::Animation> storage;   // clips read from --anim
    const core::Animation* clip = nullptr;  // null: the bind pose
    Side a, b;
    std::string interpolation;  // "slerp" or "nearest"
    double thresholdMm = 1.0;
    double time = 0.0;
    BackendSet backends;  // owns a and b's backends (and the GL context, if any)
};

// --a-space / --b-space (name "a-space" / "b-space") into side.scan.options.space; without
// it the side takes --interp (as skin and render read it), else local.
bool readSpace(const Options& o, const char* name, Side& side, std::string& error) {
    const char* given = o.value(name) ? name : "interp";
    side.space = o.value(given).value_or("local");
    if (side.space != "local" && side.space != "world") {
        error = std::string("--") + given + ": expected local or world, got '" + side.space + "'";
        return false;
    }
    side.scan.options.space =
        side.space == "world" ? core::InterpolationSpace::World : core::InterpolationSpace::Local;
    return true;
}

// Everything that comes from the flags alone (--mesh, --a and --b are given).
bool readFlags(const Options& o, Setup& s, std::string& error) {
    if (o.has("scan") && o.value("time")) {
        error = "--time and --scan exclude each other";
        return false;
    }
    s.interpolation = o.has("nearest") ? "nearest" : "slerp";
    for (Side* side : {&s.a, &s.b}) {
        side->scan.options.looping = !o.has("once");
        side->scan.options.interpolation =
            o.has("nearest") ? core::Interpolation::Nearest : core::Interpolation::Slerp;
    }
    if (!readSpace(o, "a-space", s.a, error) || !readSpace(o, "b-space", s.b, error)) return false;
    s.time = o.number("time", error).value_or(0.0);
    s.thresholdMm = o.number("threshold", error).value_or(1.0);
    if (error.empty() && !(s.thresholdMm >= 0.0))
        error = "--threshold: expected a distance >= 0 in millimetres";
    return error.empty();
}

// Looks both backends up, checks they accept the clip, then creates and prepares them.
bool prepareSides(const Options& o, Setup& s, std::string& error) {
    const core::Character& character = s.loaded->character;
    for (auto [side, name] : {std::pair{&s.a, "a"}, std::pair{&s.b, "b"}}) {
        side->info = findBackend(*o.value(name), error);
        if (!side->info) return false;
        core::Report report;
        if (s.clip && !core::acceptsClip(*side->info->module, character, *s.clip, report)) {
            error = report.text();
            return false;
        }
    }
    for (Side* side : {&s.a, &s.b}) {
        side->scan.backend = s.backends.add(*side->info, character, error);
        if (!side->scan.backend) return false;
    }
    return true;
}

double toMm(double metres) {
    return metres * 1000.0;
}

double percentOfSize(const core::Character& c, double metres) {
    const double size = c.mesh.size();
    return size > 0.0 ? 100.0 * metres / size : 0.0;
}

void printStats(const Setup& s, double time, const core::DifferenceStats& d) {
    std::printf(
        "time %.4f s: max %.6f mm, RMS %.6f mm, %.4g %% of model size, worst vertex %d, %d of %d "
        "vertices above %g mm\n",
        time, toMm(d.maxDistance), toMm(d.rmsDistance),
        percentOfSize(s.loaded->character, d.maxDistance), d.worstVertex, d.aboveThreshold,
        d.vertexCount, s.thresholdMm);
}

void addStats(Json& j, const Setup& s, double time, const core::DifferenceStats& d) {
    j["time"] = time;
    j["maxMm"] = toMm(d.maxDistance);
    j["rmsMm"] = toMm(d.rmsDistance);
    j["percentOfSize"] = percentOfSize(s.loaded->character, d.maxDistance);
    j["worstVertex"] = d.worstVertex;
    j["aboveThreshold"] = d.aboveThreshold;
}

Json sideJson(const Side& side) {
    Json j;
    j["backend"] = side.info->name;
    j["method"] = side.info->module->id;
    j["device"] = core::toString(side.info->device);
    j["space"] = side.space;
    return j;
}

Json headerJson(const Setup& s) {
    const core::Character& c = s.loaded->character;
    Json j;
    j["character"] = c.name;
    j["vertices"] = c.mesh.vertexCount();
    j["modelSize"] = c.mesh.size();
    j["clip"] = s.clip ? s.clip->name() : std::string();
    j["interpolation"] = s.interpolation;
    j["looping"] = s.a.scan.options.looping;
    j["thresholdMm"] = s.thresholdMm;
    j["a"] = sideJson(s.a);
    j["b"] = sideJson(s.b);
    return j;
}

int runAt(Setup& s, bool json) {
    std::vector<glm::vec3> positionsA, positionsB;
    core::DifferenceStats stats;
    core::Report report;
    if (!core::compareAt(s.loaded->character, s.clip, s.time, s.a.scan, s.b.scan,
                         s.thresholdMm / 1000.0, positionsA, positionsB, stats, report)) {
        printError(report.text());
        return 1;
    }
    if (!json) {
        printStats(s, s.clip ? s.time : 0.0, stats);
        return 0;
    }
    Json j = headerJson(s);
    addStats(j, s, s.clip ? s.time : 0.0, stats);
    printJson(j);
    return 0;
}

// The scan's figures over all its times.
struct Summary {
    core::ScanPoint worst;     // the time and stats of the largest max
    double rmsDistance = 0.0;  // sqrt(mean over times of the squared RMS)
};

Summary summarize(const core::ScanResult& r) {
    Summary sum;
    double squares = 0.0;
    for (const core::ScanPoint& p : r.points) {
        if (sum.worst.stats.worstVertex < 0 || p.stats.maxDistance > sum.worst.stats.maxDistance)
            sum.worst = p;
        squares += p.stats.rmsDistance * p.stats.rmsDistance;
    }
    if (!r.points.empty()) sum.rmsDistance = std::sqrt(squares / double(r.points.size()));
    return sum;
}

std::string sideText(const Side& side) {
    return side.info->name + ", " + side.info->module->label + ", " + side.space + " space";
}

void printFindings(const Setup& s, const char* which, const Side& side,
                   const std::vector<core::CollapseFinding>& findings) {
    std::printf("collapse under %s (%s):%s\n", which, sideText(side).c_str(),
                findings.empty() ? " none" : "");
    for (const core::CollapseFinding& f : findings)
        std::printf("  %s\n", core::formatFinding(s.loaded->character, f).c_str());
}

void printScan(const Setup& s, const core::ScanResult& r) {
    for (const core::ScanPoint& p : r.points) printStats(s, p.time, p.stats);
    const Summary sum = summarize(r);
    std::printf(
        "overall: max %.6f mm at %.4f s (vertex %d), %.4g %% of model size; RMS %.6f mm over %zu "
        "times\n",
        toMm(sum.worst.stats.maxDistance), sum.worst.time, sum.worst.stats.worstVertex,
        percentOfSize(s.loaded->character, sum.worst.stats.maxDistance), toMm(sum.rmsDistance),
        r.points.size());
    printFindings(s, "A", s.a, r.collapseA);
    printFindings(s, "B", s.b, r.collapseB);
}

const char* kindText(core::CollapseKind kind) {
    return kind == core::CollapseKind::Twist ? "twist" : "volume";
}

Json findingsJson(const core::Character& c, const std::vector<core::CollapseFinding>& findings) {
    Json list = Json::array();
    for (const core::CollapseFinding& f : findings) {
        Json j;
        j["joint"] = c.skeleton.name(f.joint);
        j["jointIndex"] = f.joint;
        j["kind"] = kindText(f.kind);
        j["time"] = f.time;
        j["twistDegrees"] = f.twistDegrees;
        j["volumeLoss"] = f.volumeLoss;
        j["otherJoint"] = f.otherJoint >= 0 ? c.skeleton.name(f.otherJoint) : std::string();
        j["text"] = core::formatFinding(c, f);
        list.push_back(std::move(j));
    }
    return list;
}

void writeScanJson(const Setup& s, const core::ScanResult& r) {
    Json j = headerJson(s);
    j["times"] = Json::array();
    for (const core::ScanPoint& p : r.points) {
        Json point;
        addStats(point, s, p.time, p.stats);
        j["times"].push_back(std::move(point));
    }
    const Summary sum = summarize(r);
    Json summary;
    summary["maxMm"] = toMm(sum.worst.stats.maxDistance);
    summary["time"] = sum.worst.time;
    summary["worstVertex"] = sum.worst.stats.worstVertex;
    summary["percentOfSize"] = percentOfSize(s.loaded->character, sum.worst.stats.maxDistance);
    summary["rmsMm"] = toMm(sum.rmsDistance);
    summary["times"] = r.points.size();
    j["summary"] = std::move(summary);
    j["collapseA"] = findingsJson(s.loaded->character, r.collapseA);
    j["collapseB"] = findingsJson(s.loaded->character, r.collapseB);
    printJson(j);
}

int runScan(Setup& s, bool json) {
    if (!s.clip) return fail("--scan needs a clip: --anim A, or a mesh file with its own clips");
    core::ScanRequest request;
    request.character = &s.loaded->character;
    request.clip = s.clip;
    request.a = s.a.scan;
    request.b = s.b.scan;
    request.times = core::scanTimes(*s.clip, s.a.scan.options.looping);
    request.threshold = s.thresholdMm / 1000.0;
    core::Report report;
    const core::ScanResult result = core::scanClip(request, {}, report);
    if (!result.ok) {
        printError(report.text());
        return 1;
    }
    if (json)
        writeScanJson(s, result);
    else
        printScan(s, result);
    return 0;
}

}  // namespace

const CommandSpec& compareCommand() {
    static const CommandSpec spec{
        "compare",
        "how far two backends' deformations of a character are apart (mm): max, RMS, % of the "
        "model size, worst vertex; with --scan at every key and mid-key of the clip",
        "skinspect-cli compare --mesh M [--anim A] [--clip NAME|INDEX] --a BACKEND --b BACKEND\n"
        "                      [--interp local|world] [--a-space local|world] "
        "[--b-space local|world]\n"
        "                      [--nearest] [--once] [--time T | --scan] [--threshold MM]\n"
        "                      [--allow-partial] [--json]",
        "",
        "",
        {kMeshOption,
         {"a", "BACKEND", "Side A: a backend of skinspect-cli backends (CPU or GPU)."},
         {"b", "BACKEND", "Side B, likewise."},
         kAnimOption,
         kClipOption,
         {"time", "T", "Seconds from the clip's start (default 0; the bind pose without a clip)."},
         {"scan", nullptr,
          "Compare at every scan time of the clip (each key and mid-key) and list each side's "
          "collapse findings; excludes --time."},
         {"interp", "local|world",
          "Between keys, both sides: each joint's local channels (default) or the keys' world "
          "poses blended."},
         {"a-space", "local|world", "Side A's interpolation space (default: --interp's)."},
         {"b-space", "local|world", "Side B's interpolation space (default: --interp's)."},
         kNearestOption,
         kOnceOption,
         {"threshold", "MM",
          "Count the vertices further apart than this many millimetres (default 1)."},
         kAllowPartialOption,
         kJsonOption},
        "Exit code 0; 2 for usage errors, files that do not load, unknown backends and "
        "backends that refuse the character or clip; 1 when a backend fails while comparing."};
    return spec;
}

int runCompare(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(compareCommand(), args, o))
        return *handled;
    if (!o.positional.empty())
        return usageError(compareCommand(), "unexpected argument '" + o.positional.front() + "'");
    if (!o.value("mesh") || !o.value("a") || !o.value("b"))
        return usageError(compareCommand(), "--mesh, --a and --b are required");
    Setup s;
    std::string error;
    if (!readFlags(o, s, error)) return fail(error);
    core::Report report;
    s.loaded = loadAnyCharacter(*o.value("mesh"), report);
    if (!s.loaded) return fail(report.text());
    if (!chooseClip(o, *s.loaded, s.storage, s.clip, error) || !prepareSides(o, s, error))
        return fail(error);
    return o.has("scan") ? runScan(s, o.has("json")) : runAt(s, o.has("json"));
}

}  // namespace cli
