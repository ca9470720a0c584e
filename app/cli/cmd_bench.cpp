// skinspect-cli bench [--mesh M] [--anim FILE] [--clip NAME|INDEX] [--vertices N,...]
//                     [--backends A,B,...] [--frames F] [--runs R] [--warmup W]
//                     [--threads T,...] [--bandwidth GBPS] [--positions-only] [--unit-normals]
//                     [--simd TARGET] [--influences K] [--json | --csv]
// Times the skinning backends with core::runBenchmark() (the figures the app's Benchmark
// dock shows) on the character replicated to each vertex count, and prints the machine
// (CPU, hardware threads, SIMD target, memcpy bandwidth per thread count, load average at
// the start and the end) and one row per (backend, size, threads).
// Progress goes to stderr, one line per case. Exit 0, 1 when a case failed, 2 on bad
// arguments or files.

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/bench_output.h"
#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/scene_loading.h"
#include "app/cli/shared_options.h"
#include "core/benchmark_runner.h"
#include "core/influence_spread.h"
#include "core/simd/kernel_target.h"
#include "core/skinning_backend.h"
#if SKIN_HAVE_RENDER
#include "app/cli/gl_session.h"
#include "render/gpu_backends.h"
#include "render/offscreen.h"
#endif

namespace cli {
namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-cli bench: %s\n", message.c_str());
    return 2;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        items.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return items;
}

// "4000", "10k", "1.5M" or "mesh" (0: the character as loaded). False when malformed.
bool parseVertexCount(const std::string& text, std::size_t& out) {
    if (text == "mesh") {
        out = 0;
        return true;
    }
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr == text.data()) return false;
    const std::string suffix(ptr, end);
    if (suffix == "k" || suffix == "K")
        value *= 1e3;
    else if (suffix == "m" || suffix == "M")
        value *= 1e6;
    else if (!suffix.empty())
        return false;
    if (!std::isfinite(value) || value < 1 || value > INT_MAX || value != std::floor(value))
        return false;
    out = static_cast<std::size_t>(value);
    return true;
}

bool parseInt(const std::string& text, int& out) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

// --name as an int >= minimum into `out` (unchanged when absent). Empty string on success.
std::string intOption(const Options& o, const std::string& name, int minimum, int& out) {
    const auto text = o.value(name);
    if (!text) return {};
    if (!parseInt(*text, out) || out < minimum)
        return "--" + name + ": expected an integer >= " + std::to_string(minimum) + ", got '" +
               *text + "'";
    return {};
}

// The shipped data_skinning/: beside the executable (installed or in a build tree), else the
// source tree this was built from. Empty when not found.
std::filesystem::path findShippedData() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec).parent_path();
    std::vector<fs::path> candidates;
    if (!ec)
        candidates = {exe / "data_skinning", exe / ".." / "data_skinning",
                      exe / ".." / ".." / "data_skinning",
                      exe / ".." / "share" / "skinspect" / "data_skinning"};
    candidates.push_back(fs::path(SKIN_SOURCE_DIR) / "data_skinning");
    for (const fs::path& dir : candidates)
        if (fs::exists(dir / "mesh" / "body.basemesh", ec)) return dir.lexically_normal();
    return {};
}

// Everything the command line sets, parsed and checked.
struct BenchRequest {
    core::BenchConfig config;  // everything but threads (one run per entry below)
    std::vector<int> threadCounts{1};
    double copyBytesPerSecond = 0;  // --bandwidth; 0: measure it
    int influences = 0;             // --influences; 0: as loaded
    bool backendsGiven = false;     // --backends: GPU ones must run, not be skipped
    BenchFormat format = BenchFormat::Table;
};

std::string parseRequest(const Options& o, BenchRequest& request) {
    core::BenchConfig& c = request.config;
    if (o.has("json") && o.has("csv")) return "--json and --csv exclude each other";
    request.format = o.has("json")  ? BenchFormat::Json
                     : o.has("csv") ? BenchFormat::Csv
                                    : BenchFormat::Table;
    c.normals = !o.has("positions-only");
    c.normalLength =
        o.has("unit-normals") ? core::NormalLength::Unit : core::NormalLength::Unnormalised;
    c.vertexCounts = {0, 10'000, 100'000, 1'000'000, 4'000'000};
    if (const auto text = o.value("vertices")) {
        c.vertexCounts.clear();
        for (const std::string& item : splitList(*text)) {
            std::size_t count = 0;
            if (!parseVertexCount(item, count))
                return "--vertices: expected counts like 4000, 10k, 1M or 'mesh', got '" + item +
                       "'";
            c.vertexCounts.push_back(count);
        }
    }
    if (const auto text = o.value("threads")) {
        request.threadCounts.clear();
        for (const std::string& item : splitList(*text)) {
            int threads = 0;
            if (!parseInt(item, threads) || threads < 0)
                return "--threads: expected thread counts >= 0 (0 = all), got '" + item + "'";
            request.threadCounts.push_back(threads);
        }
    }
    if (const auto text = o.value("backends")) {
        request.backendsGiven = true;
        c.backends = splitList(*text);
    }
    std::string error;
    if (const std::optional<double> gbps = o.number("bandwidth", error); gbps && *gbps <= 0)
        return "--bandwidth: expected GB/s > 0, got '" + *o.value("bandwidth") + "'";
    else if (gbps)
        request.copyBytesPerSecond = *gbps * 1e9;
    if (error.empty()) error = intOption(o, "frames", 1, c.frames);
    if (error.empty()) error = intOption(o, "runs", 1, c.runs);
    if (error.empty()) error = intOption(o, "warmup", 0, c.warmupFrames);
    if (error.empty()) error = intOption(o, "influences", 1, request.influences);
    if (error.empty() && request.influences > core::kMaxSyntheticInfluences)
        error = "--influences: expected 1.." + std::to_string(core::kMaxSyntheticInfluences) +
                ", got '" + *o.value("influences") + "'";
    if (const auto simd = o.value("simd");
        error.empty() && simd && !core::simd::forceKernelTarget(*simd, &error))
        error = "--simd: " + error;
    return error;
}

// Backends to run: the listed ones (each must exist), or every registered one.
std::string chooseBackends(const core::BackendRegistry& registry, BenchRequest& request) {
    std::vector<std::string>& names = request.config.backends;
    if (!request.backendsGiven) {
        for (const core::BackendInfo& info : registry.list())
            if (info.name != core::kBaselineBackend) names.push_back(info.name);
        return {};
    }
    for (const std::string& name : names) {
        if (registry.find(name)) continue;
        std::string available;
        for (const core::BackendInfo& info : registry.list()) available += " " + info.name;
        return "unknown backend '" + name + "' (available:" + available + ")";
    }
    return {};
}

// Loads the character (default: the shipped one, walking) and its clip.
std::string loadInputs(const Options& options, std::optional<LoadedCharacter>& loaded,
                       std::vector<core::Animation>& storage, const core::Animation*& clip) {
    Options o = options;
    if (!o.value("mesh")) {
        const std::filesystem::path data = findShippedData();
        if (data.empty())
            return "no --mesh given and the shipped character (data_skinning/) was not found";
        o.values["mesh"] = (data / "mesh" / "body.basemesh").string();
        if (!o.value("anim") && std::filesystem::exists(data / "anim" / "walk.animation"))
            o.values["anim"] = (data / "anim" / "walk.animation").string();
    }
    core::Report report;
    loaded = loadAnyCharacter(*o.value("mesh"), report);
    if (!loaded) return report.text();
    if (loaded->character.mesh.vertexCount() == 0)
        return *o.value("mesh") + ": the mesh has no vertex";
    std::string error;
    if (!chooseClip(o, *loaded, storage, clip, error)) return error;
    return {};
}

// --influences K: the loaded character with exactly K non-zero influences per vertex.
std::string spreadInfluences(int influences, LoadedCharacter& loaded) {
    if (influences == 0) return {};
    const int joints = loaded.character.skeleton.jointCount();
    if (influences > joints)
        return "--influences " + std::to_string(influences) + ": the character has only " +
               std::to_string(joints) + " joints";
    loaded.character = core::withInfluenceCount(loaded.character, influences);
    return {};
}

// The machine, with the copy bandwidth for every thread count the passes use (as given by
// --bandwidth, or measured).
core::BenchMachine measureMachine(const BenchRequest& request) {
    const bool measure = request.copyBytesPerSecond == 0;
    if (measure) std::fprintf(stderr, "bench: measuring memory copy bandwidth...\n");
    core::BenchMachine machine = core::describeMachine(measure, request.threadCounts);
    if (measure) return machine;
    std::vector<int> counts{1};
    for (const int t : request.threadCounts) counts.push_back(t == 0 ? machine.hardwareThreads : t);
    std::sort(counts.begin(), counts.end());
    counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
    for (const int t : counts) machine.copyBandwidths.push_back({t, request.copyBytesPerSecond});
    machine.copyBytesPerSecond = request.copyBytesPerSecond;
    return machine;
}

// Runs the benchmark once per thread count into report.results, one progress line per
// case on stderr.
void runAllCases(core::BenchConfig config, const std::vector<int>& threadCounts,
                 const LoadedCharacter& loaded, const core::Animation* clip,
                 const core::BackendRegistry& registry, BenchReport& report) {
    const std::vector<core::BenchConfig> passes = core::benchPasses(config, threadCounts, registry);
    int total = 0;
    for (const core::BenchConfig& pass : passes) {
        const bool addsBaseline = pass.includeBaseline && registry.find(core::kBaselineBackend) &&
                                  std::find(pass.backends.begin(), pass.backends.end(),
                                            core::kBaselineBackend) == pass.backends.end();
        total += static_cast<int>((pass.backends.size() + (addsBaseline ? 1 : 0)) *
                                  pass.vertexCounts.size());
    }
    int finished = 0;  // cases of the earlier passes
    for (const core::BenchConfig& pass : passes) {
        core::BenchCallbacks callbacks;
        callbacks.progress = [&](int done, int, const core::BenchResult& r) {
            std::string outcome =
                r.error.empty() ? formatMs(r.msPerFrame) + " ms/frame" : "error: " + r.error;
            std::fprintf(stderr, "bench [%d/%d] %s, %zu vertices, %d thread%s: %s\n",
                         finished + done, total, r.backend.c_str(), r.vertices, r.threads,
                         r.threads == 1 ? "" : "s", outcome.c_str());
        };
        std::vector<core::BenchResult> results =
            core::runBenchmark(pass, loaded.character, clip, registry, report.machine, callbacks);
        finished += static_cast<int>(results.size());
        report.results.insert(report.results.end(), results.begin(), results.end());
    }
}

}  // namespace

const CommandSpec& benchCommand() {
    static const CommandSpec spec{
        "bench",
        "time the skinning backends: ms per frame, vertices/s, x the scalar baseline, % of "
        "the memory-bandwidth bound",
        "skinspect-cli bench [--mesh M] [--anim FILE] [--clip NAME|INDEX] [--vertices N,...]\n"
        "                    [--backends A,B,...] [--frames F] [--runs R] [--warmup W] "
        "[--threads T,...]\n"
        "                    [--bandwidth GBPS] [--positions-only] [--unit-normals] "
        "[--simd TARGET]\n"
        "                    [--influences K] [--allow-partial] [--json | --csv]",
        "",
        "",
        {{"mesh", "M", "The character (default: the shipped one, data_skinning/)."},
         {"anim", "FILE",
          "The clip whose poses each frame cycles through (default: the mesh's own, or the "
          "shipped walk with the shipped character; else the bind pose)."},
         kClipOption,
         {"vertices", "N,...",
          "Vertex counts: the character replicated to each. A count with an optional k or M "
          "suffix (10k, 1.5M), or 'mesh' for the character as loaded (default: "
          "mesh,10k,100k,1M,4M)."},
         {"backends", "A,B,...",
          "Backends to time (skinspect-cli backends; default: every one, GPU ones skipped "
          "without a display)."},
         {"frames", "F", "Frames per timed run (>= 1)."},
         {"runs", "R", "Timed runs; the median is reported with the min and max (>= 1)."},
         {"warmup", "W", "Untimed frames before the runs (>= 0)."},
         {"threads", "T,...",
          "Thread counts, one pass each; 0 = every hardware thread (default 1)."},
         {"bandwidth", "GBPS",
          "Memory copy bandwidth (GB/s, read + written) for the bound, for every thread "
          "count, instead of measuring it."},
         {"positions-only", nullptr, "Skin positions only, no normals."},
         {"unit-normals", nullptr,
          "Renormalise the normals (default: unnormalised, as a renderer draws them)."},
         {"simd", "TARGET",
          "The SIMD target the CPU kernels run: AVX3, AVX2, SSE4, SSSE3 or SCALAR, as this CPU "
          "supports (default: SKINSPECT_SIMD, else the best)."},
         {"influences", "K",
          "1..8: every vertex gets exactly K non-zero influences (synthetic: its largest ones, "
          "then the nearest joints with small weights)."},
         kAllowPartialOption,
         {"json", nullptr, "Print the machine, the settings and every result as one JSON object."},
         {"csv", nullptr, "Print the results as CSV (the notes go to stderr)."}},
        "Progress goes to stderr, one line per case. Exit code 0; 1 when a case failed; 2 for "
        "bad arguments or files."};
    return spec;
}

int runBench(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(benchCommand(), args, o))
        return *handled;
    if (!o.positional.empty())
        return usageError(benchCommand(), "unexpected argument '" + o.positional.front() + "'");
    BenchRequest request;
    if (const std::string error = parseRequest(o, request); !error.empty()) return fail(error);

    std::optional<LoadedCharacter> loaded;
    std::vector<core::Animation> clipStorage;
    const core::Animation* clip = nullptr;
    if (const std::string error = loadInputs(o, loaded, clipStorage, clip); !error.empty())
        return fail(error);
    if (const std::string error = spreadInfluences(request.influences, *loaded); !error.empty())
        return fail(error);

    const core::BackendRegistry& registry = backendRegistry();
    if (const std::string error = chooseBackends(registry, request); !error.empty())
        return fail(error);

    BenchReport report;
    report.character = &loaded->character;
    report.clip = clip;
    report.threadCounts = request.threadCounts;
    report.influences = request.influences;
    report.baselineAvailable = registry.find(core::kBaselineBackend) != nullptr;
#if SKIN_HAVE_RENDER
    // GPU backends skin in a context current on this thread; it outlives every backend.
    std::unique_ptr<render::OffscreenContext> context;
    std::vector<std::string> gpu, cpu;
    for (const std::string& name : request.config.backends)
        (registry.find(name)->device == core::SkinningDevice::Gpu ? gpu : cpu).push_back(name);
    if (!gpu.empty()) {
        std::string why;
        context = makeOffscreenContext(why);
        if (context) {
            report.glDescription = context->description().toStdString();
        } else if (request.backendsGiven) {
            return fail(why);
        } else {
            for (const std::string& name : gpu) report.skipped.push_back({name, why});
            request.config.backends = cpu;
        }
    }
#endif
    report.config = request.config;

    report.machine = measureMachine(request);
    runAllCases(request.config, request.threadCounts, *loaded, clip, registry, report);
    report.machine.loadAverageEnd = core::readLoadAverage();
    printBenchReport(report, request.format);
    for (const core::BenchResult& r : report.results)
        if (!r.error.empty()) return 1;
    return 0;
}

}  // namespace cli
