// skinspect-kernel-bench: Google Benchmark micro-benchmarks of the CPU skinning kernels.
//
// Two data sets (--data=body,4inf): "body", the shipped character (data_skinning/, 24,327
// vertices, 62 joints, 4 slots but 1.98 non-zero influences per vertex on average), and
// "4inf", the same with exactly 4 non-zero influences per vertex
// (core::withInfluenceCount(body, 4)), each replicated to 10k / 100k / 1M / 4M vertices
// (--sizes=, core::replicateCharacter). Every benchmark deforms it with
// SkinningBackend::deformInPlace() over a cycle of 32 poses of the walk clip
// (core::benchPoses, as skinspect-cli bench) and reports vertices per second (items/s).
// Cases per data set (kernel_cases.h): the plain GLM loop (cpu-lbs-glm-scalar, the
// baseline) positions / normals; the palette SIMD kernel (cpu-lbs-palette) positions,
// normals (unnormalised, as drawn) and unit normals on 1 and 2 threads; the 4-slot palette
// (makeCpuLbsPaletteBackend(false)) positions / normals; the seed formula scalar
// (cpu-lbs-seed-scalar), SIMD (cpu-lbs-seed) and 4-slot SIMD (makeCpuLbsSeedBackend(false))
// positions / normals, 2 threads too where threaded; dual quaternion skinning (cpu-dqs) on 1
// and 2 threads. Names: DATA/BACKEND/positions|normals|unit-normals/threads:T/N.
// glm-native/* (on body): the baseline's loop
// compiled -O3 -march=native (bench/native_glm_loop.h), positions, normals and unit normals,
// against the baseline (its unit-normals case too); goal: baseline >= 0.90x native.
// After the runs a summary (kernel_summary.h) gives the machine (CPU, SIMD target, memcpy
// bandwidth on 1 and 2 threads, /proc/loadavg at the start and the end), then per data set
// and size M vertices/s, the ratio to the baseline, to the memory-bandwidth bound (memcpy
// bytes/s with the case's thread count / bytesPerVertex) and to 1 thread, and the targets.
//
// Targets (the issue's; 1 thread unless said, normals unnormalised), each printed "met" or
// "NOT met" per data set and size:
//   palette / baseline: positions >= 2.6x, normals >= 2.3x (defined on 4inf at 1M);
//   palette / 4-slot palette, normals, on body: >= 1.8x;
//   palette 2 threads / 1 thread: >= 1.8x from 100k vertices;
//   palette positions on 2 threads: >= 60 % of the 2-thread copy bound at 4M;
//   seed SIMD / seed scalar: >= 2x;
//   palette positions + unnormalised normals cost / positions cost: <= 1.3x.
// Usage: skinspect-kernel-bench [--data=body,4inf] [--sizes=N,N,...] [--simd=TARGET]
//        [Google Benchmark flags, e.g. --benchmark_filter=palette]
// --simd (or the SKINSPECT_SIMD environment variable; --simd wins) runs the SIMD kernels on
// another target this CPU supports (AVX2, SSE4, SSSE3, SCALAR: what other machines would
// run) instead of the best one; a name it lacks is an error listing the available ones.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/kernel_cases.h"
#include "bench/kernel_summary.h"
#include "bench/native_glm_loop.h"
#include "core/benchmark_runner.h"
#include "core/character.h"
#include "core/influence_spread.h"
#include "core/io/animation_io.h"
#include "core/simd/kernel_target.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/palette_mesh.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"

namespace {

const std::string kData = SKIN_DATA_DIR;
std::vector<std::size_t> g_sizes = {10'000, 100'000, 1'000'000, 4'000'000};
std::vector<std::string> g_dataSets = {bench::kBodyData, bench::kFourInfluencesData};
constexpr int kPoseCount = 32;

core::Character loadShipped() {
    core::Report report;
    std::optional<core::Character> c = core::loadCharacter(kData + "/mesh/body.basemesh", report);
    if (!c) {
        std::fprintf(stderr, "cannot load the shipped character: %s\n", report.text().c_str());
        std::exit(1);
    }
    return std::move(*c);
}

const core::Character& shipped() {
    static const core::Character character = loadShipped();
    return character;
}

// The data set `data` replicated to `count` vertices. Only the last one asked for is kept
// (4M vertices take about 600 MB): the cases are registered data set by data set, size by
// size, so each is built once.
const core::Character& characterOf(const std::string& data, std::size_t count) {
    static std::string cachedData;
    static std::size_t cachedCount = 0;
    static std::unique_ptr<core::Character> cached;
    if (cached && cachedData == data && cachedCount == count) return *cached;
    cached.reset();
    if (data == bench::kFourInfluencesData) {
        static const core::Character four = core::withInfluenceCount(shipped(), 4);
        cached = std::make_unique<core::Character>(core::replicateCharacter(four, count));
    } else {
        cached = std::make_unique<core::Character>(core::replicateCharacter(shipped(), count));
    }
    cachedData = data;
    cachedCount = count;
    return *cached;
}

const core::Character& characterOf(std::size_t count) {
    return characterOf(bench::kBodyData, count);
}

const std::vector<core::Pose>& walkPoses() {
    static const std::vector<core::Pose> poses = [] {
        core::Report report;
        std::optional<core::Animation> walk = core::io::readAnimationFile(
            kData + "/anim/walk.animation", shipped().skeleton.jointCount(), report);
        if (!walk) {
            std::fprintf(stderr, "cannot load walk.animation: %s\n", report.text().c_str());
            std::exit(1);
        }
        return core::benchPoses(shipped(), &*walk, kPoseCount);  // as skinspect-cli bench
    }();
    return poses;
}

// CPU, SIMD target, load and memcpy bytes (read + written) per second on 1 and 2 threads
// (core::describeMachine(), as the CLI), measured once before the runs.
core::BenchMachine& machine() {
    static core::BenchMachine described = core::describeMachine(true, {1, 2});
    return described;
}

double copyBandwidth(int threads) {
    return machine().copyBytesPerSecondFor(threads);
}

void runCase(benchmark::State& state, const bench::KernelCase& c, std::size_t vertices) {
    std::unique_ptr<core::SkinningBackend> backend = bench::makeKernelBackend(c.backend);
    core::Report report;
    if (!backend || !backend->prepare(characterOf(c.data, vertices), report)) {
        state.SkipWithError(("prepare failed: " + report.text()).c_str());
        return;
    }
    backend->setThreadCount(c.threads);
    const std::vector<core::Pose>& poses = walkPoses();
    std::size_t frame = 0;
    for (int i = 0; i < 3; ++i)
        backend->deformInPlace(poses[frame++ % poses.size()], c.normals, c.length);
    for (auto _ : state) {
        if (!backend->deformInPlace(poses[frame++ % poses.size()], c.normals, c.length)) {
            state.SkipWithError("deformInPlace failed");
            return;
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
    const double bytes = static_cast<double>(backend->bytesPerVertex(c.normals));
    state.counters["bytes_per_vertex"] = bytes;
    state.counters["bound_vertices_per_s"] = copyBandwidth(backend->threadCount()) / bytes;
    state.counters["threads"] = backend->threadCount();
    state.SetLabel(backend->simdTarget());
}

// The baseline against its -O3 -march=native copy (bench/native_glm_loop.h): the same loop
// body, data and poses. The copy gets the form from core::buildPaletteMesh() and its joint
// data from core::computePaletteJointData() every frame, as cpu-lbs-glm-scalar does.
struct GlmCase {
    bool native = false;  // false: the cpu-lbs-glm-scalar backend
    bool normals = false;
    core::NormalLength length = core::NormalLength::Unnormalised;
};

std::string nameOf(const GlmCase& c, std::size_t vertices) {
    const char* what = !c.normals                                     ? "/positions"
                       : c.length == core::NormalLength::Unnormalised ? "/normals"
                                                                      : "/unit-normals";
    return std::string(bench::kBodyData) + "/" +
           (c.native ? std::string("glm-native") : std::string(core::kBaselineBackend)) + what +
           "/threads:1/" + std::to_string(vertices);
}

// One frame of the native copy for `pose` into its own outputs (as deformInPlace()).
struct NativeGlmLoop {
    explicit NativeGlmLoop(const core::Character& c, bool normals, core::NormalLength length)
        : character(c) {
        core::Report report;
        std::optional<core::PaletteMesh> built = core::buildPaletteMesh(c, report);
        if (!built) return;
        mesh = std::move(*built);
        jointData.assign(static_cast<std::size_t>(mesh.jointCount) * core::kMatrixFloats, 0.0f);
        positions.assign(static_cast<std::size_t>(mesh.vertexCount), glm::vec3(0.0f));
        if (normals) normalsOut.assign(positions.size(), glm::vec3(0.0f));
        job.mesh = &mesh;
        job.palette = {reinterpret_cast<const glm::mat4*>(jointData.data()),
                       static_cast<std::size_t>(mesh.jointCount)};
        job.outPositions = positions;
        job.outNormals = normalsOut;
        job.renormalise = length == core::NormalLength::Unit;
    }
    bool frame(const core::Pose& pose) {
        return core::computePaletteJointData(character.bindPose, pose, jointData) &&
               bench::runNativeGlmLoop(job);
    }
    const core::Character& character;
    core::PaletteMesh mesh;
    core::simd::AlignedVector<float> jointData;
    core::simd::AlignedVector<glm::vec3> positions, normalsOut;
    core::GlmPaletteJob job;
};

void runGlmCase(benchmark::State& state, const GlmCase& c, std::size_t vertices) {
    const core::Character& character = characterOf(vertices);
    std::unique_ptr<core::SkinningBackend> backend;
    std::unique_ptr<NativeGlmLoop> native;
    core::Report report;
    if (c.native) {
        native = std::make_unique<NativeGlmLoop>(character, c.normals, c.length);
    } else {
        core::BackendRegistry registry;
        core::registerCpuBackends(registry);
        backend = registry.create(core::kBaselineBackend);
        if (!backend || !backend->prepare(character, report)) {
            state.SkipWithError(("prepare failed: " + report.text()).c_str());
            return;
        }
    }
    const std::vector<core::Pose>& poses = walkPoses();
    std::size_t frame = 0;
    auto step = [&] {
        const core::Pose& pose = poses[frame++ % poses.size()];
        return native ? native->frame(pose) : backend->deformInPlace(pose, c.normals, c.length);
    };
    for (int i = 0; i < 3; ++i) step();
    for (auto _ : state) {
        if (!step()) {
            state.SkipWithError("skinning failed");
            return;
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
    state.SetLabel(native ? "-march=native" : backend->simdTarget());
}

// Collects items/s per benchmark name for the summary, and prints as the console does.
class SummaryReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            // One repetition: its iteration run; several: their median.
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            if (run.error_occurred || (run.run_type != Run::RT_Iteration && !median)) continue;
            const auto items = run.counters.find("items_per_second");
            const auto bound = run.counters.find("bound_vertices_per_s");
            if (items != run.counters.end()) rate[run.run_name.function_name] = items->second;
            if (bound != run.counters.end()) boundRate[run.run_name.function_name] = bound->second;
            cpuTime[run.run_name.function_name] = run.GetAdjustedCPUTime();
        }
        ConsoleReporter::ReportRuns(runs);
    }
    std::map<std::string, double> rate;
    std::map<std::string, double> boundRate;
    std::map<std::string, double> cpuTime;  // CPU time per iteration, in the run's unit
};

// Baseline (dispatched target) over its -march=native copy: should be >= 0.90. "ratio" is
// of vertices/s (wall clock), "cpu ratio" of CPU time: on a machine shared with other work
// the wall clock also counts the time the process waited for a core, the CPU time does not,
// so the goal is checked on the CPU time.
void printGlmSummary(const SummaryReporter& r, const std::vector<GlmCase>& cases) {
    std::printf("\n%s (target %s) over its -O3 -march=native copy (goal >= 0.90)\n",
                core::kBaselineBackend, core::glmLoopTargetName().c_str());
    std::printf("%-32s %12s %12s %7s %9s\n", "case", "base Mvert/s", "nat. Mvert/s", "ratio",
                "cpu ratio");
    for (const GlmCase& c : cases) {
        if (!c.native) continue;
        for (std::size_t n : g_sizes) {
            const std::string baseName = nameOf(GlmCase{false, c.normals, c.length}, n);
            const auto base = r.rate.find(baseName);
            const auto native = r.rate.find(nameOf(c, n));
            if (base == r.rate.end() || native == r.rate.end()) continue;
            const double ratio = base->second / native->second;
            const double cpuRatio = r.cpuTime.at(nameOf(c, n)) / r.cpuTime.at(baseName);
            const std::string name = nameOf(c, n).substr(std::string("body/glm-native/").size());
            std::printf("%-32s %12.1f %12.1f %7.3f %9.3f%s\n", name.c_str(), base->second / 1e6,
                        native->second / 1e6, ratio, cpuRatio,
                        cpuRatio < 0.90 ? "  BELOW GOAL" : "");
        }
    }
}

}  // namespace

// The comma-separated items of `text`, empty ones left out.
static std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        if (comma > at) items.push_back(text.substr(at, comma - at));
        at = comma + 1;
    }
    return items;
}

// Takes --sizes=N,N,... (the vertex counts to run instead of the defaults),
// --data=body,4inf (the data sets) and --simd=TARGET out of argv; returns the SIMD target
// asked for ("" for the best), or sets `error`.
static std::string parseOwnFlags(int& argc, char** argv, std::string& error) {
    const std::string flag = "--sizes=", simdFlag = "--simd=", dataFlag = "--data=";
    std::string simd;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind(simdFlag, 0) == 0) {
            simd = arg.substr(simdFlag.size());
            continue;
        }
        if (arg.rfind(dataFlag, 0) == 0) {
            g_dataSets = splitList(arg.substr(dataFlag.size()));
            for (const std::string& d : g_dataSets)
                if (d != bench::kBodyData && d != bench::kFourInfluencesData)
                    error = "--data: unknown data set '" + d + "' (available: body, 4inf)";
            if (g_dataSets.empty()) error = "--data: no data set (available: body, 4inf)";
            continue;
        }
        if (arg.rfind(flag, 0) != 0) {
            argv[out++] = argv[i];
            continue;
        }
        g_sizes.clear();
        for (std::size_t at = flag.size(); at < arg.size();) {
            const std::size_t comma = std::min(arg.find(',', at), arg.size());
            const unsigned long long n =
                std::strtoull(arg.substr(at, comma - at).c_str(), nullptr, 10);
            if (n > 0) g_sizes.push_back(static_cast<std::size_t>(n));
            at = comma + 1;
        }
    }
    argc = out;
    return simd;
}

// SKINSPECT_SIMD, then --simd=TARGET over it. False (message printed) on a bad name.
static bool chooseSimdTarget(const std::string& simd) {
    std::string error;
    if (!core::simd::applyKernelTargetFromEnvironment(&error) ||
        (!simd.empty() && !core::simd::forceKernelTarget(simd, &error))) {
        std::fprintf(stderr, "skinspect-kernel-bench: %s\n", error.c_str());
        return false;
    }
    return true;
}

int main(int argc, char** argv) {
    std::string flagError;
    const std::string simd = parseOwnFlags(argc, argv, flagError);
    if (!flagError.empty()) {
        std::fprintf(stderr, "skinspect-kernel-bench: %s\n", flagError.c_str());
        return 1;
    }
    if (!chooseSimdTarget(simd)) return 1;
    // Data set by data set, size by size: characterOf() then builds each replica once.
    const std::vector<bench::KernelCase> cases = bench::kernelCases(g_dataSets);
    for (const std::string& data : g_dataSets)
        for (std::size_t n : g_sizes)
            for (const bench::KernelCase& c : cases)
                if (c.data == data)
                    benchmark::RegisterBenchmark(bench::caseName(c, n).c_str(),
                                                 [c, n](benchmark::State& s) { runCase(s, c, n); })
                        ->Unit(benchmark::kMicrosecond)
                        ->UseRealTime()
                        ->MinTime(0.2);
    // The baseline with unit normals and the native copy (the baseline's positions and
    // unnormalised normals are the cases above).
    const core::NormalLength unnormalised = core::NormalLength::Unnormalised;
    const core::NormalLength unit = core::NormalLength::Unit;
    std::vector<GlmCase> glmCases = {{false, true, unit},
                                     {true, false, unnormalised},
                                     {true, true, unnormalised},
                                     {true, true, unit}};
    if (std::find(g_dataSets.begin(), g_dataSets.end(), bench::kBodyData) == g_dataSets.end())
        glmCases.clear();  // they run on body
    for (const GlmCase& c : glmCases)
        for (std::size_t n : g_sizes)
            benchmark::RegisterBenchmark(nameOf(c, n).c_str(),
                                         [c, n](benchmark::State& s) { runGlmCase(s, c, n); })
                ->Unit(benchmark::kMicrosecond)
                ->UseRealTime()
                ->MinTime(0.2);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    machine();  // measured before any case runs
    SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    machine().loadAverageEnd = core::readLoadAverage();
    bench::printKernelSummary({reporter.rate, reporter.boundRate}, cases, g_dataSets, g_sizes,
                              machine());
    printGlmSummary(reporter, glmCases);
    benchmark::Shutdown();
    return 0;
}
