// skinspect-kernel-bench: Google Benchmark micro-benchmarks of the CPU skinning kernels.
//
// The shipped character (data_skinning/, 24,327 vertices, 4 influences, 62 joints) is
// replicated to 10k / 100k / 1M vertices (core::replicateCharacter); every benchmark deforms
// it with SkinningBackend::deformInPlace() over a cycle of 32 poses of the walk clip
// (core::benchPoses, as skinspect-cli bench) and reports
// vertices per second (items/s). Cases: the plain scalar GLM loop (cpu-lbs-glm-scalar, the
// baseline), the palette SIMD kernel (cpu-lbs-palette) positions only / with normals, on 1
// and 2 threads, the seed formula scalar (cpu-lbs-seed-scalar) / SIMD (cpu-lbs-seed), and
// dual quaternion skinning (cpu-dqs) on 1 and 2 threads.
// After the runs a summary gives M vertices/s, the ratio to the baseline, the ratio to the
// memory-bandwidth bound (memcpy bytes/s / bytesPerVertex) and the 2-thread scaling.
//
// Goals (single thread unless said, 4 influences): palette positions >= 2.6x the baseline,
// with normals >= 2.2x, >= 50 % of the bandwidth bound; 2 threads >= 1.8x 1 thread from
// 100k vertices; seed SIMD >= 2x seed scalar; cpu-dqs with normals >= 60 % of cpu-lbs-palette
// with normals (the "x palette" column), 2 threads >= 1.8x 1 thread.
// Usage: skinspect-kernel-bench [--sizes=N,N,...] [--simd=TARGET] [Google Benchmark flags,
//        e.g. --benchmark_filter=palette]
// --simd runs the SIMD kernels on another target this CPU supports (AVX2, SSE4, SSSE3,
// SCALAR: what other machines would run) instead of the best one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/benchmark_runner.h"
#include "core/character.h"
#include "core/skinning/seed_form.h"
#include "core/io/animation_io.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning_backend.h"

namespace {

const std::string kData = SKIN_DATA_DIR;
std::vector<std::size_t> g_sizes = {10'000, 100'000, 1'000'000};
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

const core::Character& characterOf(std::size_t count) {
    static std::map<std::size_t, std::unique_ptr<core::Character>> cache;
    std::unique_ptr<core::Character>& c = cache[count];
    if (!c) c = std::make_unique<core::Character>(core::replicateCharacter(shipped(), count));
    return *c;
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

// memcpy bytes (read + written) per second (core::measureCopyBandwidth(), as the CLI).
double copyBandwidth() {
    static const double bandwidth = core::measureCopyBandwidth();
    return bandwidth;
}

struct Case {
    std::string backend;
    bool normals = false;
    int threads = 1;
};

void runCase(benchmark::State& state, const Case& c, std::size_t vertices) {
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    std::unique_ptr<core::SkinningBackend> backend = registry.create(c.backend);
    core::Report report;
    if (!backend || !backend->prepare(characterOf(vertices), report)) {
        state.SkipWithError(("prepare failed: " + report.text()).c_str());
        return;
    }
    backend->setThreadCount(c.threads);
    const std::vector<core::Pose>& poses = walkPoses();
    std::size_t frame = 0;
    for (int i = 0; i < 3; ++i) backend->deformInPlace(poses[frame++ % poses.size()], c.normals);
    for (auto _ : state) {
        if (!backend->deformInPlace(poses[frame++ % poses.size()], c.normals)) {
            state.SkipWithError("deformInPlace failed");
            return;
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
    const double bytes = static_cast<double>(backend->bytesPerVertex(c.normals));
    state.counters["bytes_per_vertex"] = bytes;
    state.counters["bound_vertices_per_s"] = copyBandwidth() / bytes;
    state.counters["threads"] = backend->threadCount();
    state.SetLabel(backend->simdTarget());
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
        }
        ConsoleReporter::ReportRuns(runs);
    }
    std::map<std::string, double> rate;
    std::map<std::string, double> boundRate;
};

std::string nameOf(const Case& c, std::size_t vertices) {
    return c.backend + (c.normals ? "/normals" : "/positions") + "/threads:" +
           std::to_string(c.threads) + "/" + std::to_string(vertices);
}

void printSummary(const SummaryReporter& r, const std::vector<Case>& cases) {
    auto get = [](const std::map<std::string, double>& m, const std::string& key) {
        const auto it = m.find(key);
        return it == m.end() ? 0.0 : it->second;
    };
    std::printf("\nmemcpy bandwidth %.1f GB/s (read + written); kernels: %s\n", copyBandwidth() / 1e9,
                core::simd::dispatchedTargetName().c_str());
    std::printf("%-44s %9s %8s %8s %8s %9s\n", "case", "Mvert/s", "x base", "x bound", "x 1thr", "x palette");
    for (const Case& c : cases) {
        for (std::size_t n : g_sizes) {
            const std::string name = nameOf(c, n);
            const double v = get(r.rate, name);
            if (v == 0) continue;
            const double base = get(r.rate, nameOf({core::kBaselineBackend, c.normals, 1}, n));
            const double bound = get(r.boundRate, name);
            const double one = get(r.rate, nameOf({c.backend, c.normals, 1}, n));
            std::printf("%-44s %9.1f %8.2f %8.2f", name.c_str(), v / 1e6, base > 0 ? v / base : 0.0,
                        bound > 0 ? v / bound : 0.0);
            if (c.threads > 1 && one > 0)
                std::printf(" %8.2f", v / one);
            else
                std::printf(" %8s", "");
            const double palette = get(r.rate, nameOf({"cpu-lbs-palette", c.normals, c.threads}, n));
            if (c.backend == std::string("cpu-dqs") && palette > 0) std::printf(" %9.2f", v / palette);
            std::printf("\n");
        }
    }
}

}  // namespace

// Takes --sizes=N,N,... (the vertex counts to run instead of the defaults) and
// --simd=TARGET out of argv; returns the SIMD target asked for ("" for the best).
static std::string parseOwnFlags(int& argc, char** argv) {
    const std::string flag = "--sizes=", simdFlag = "--simd=";
    std::string simd;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind(simdFlag, 0) == 0) {
            simd = arg.substr(simdFlag.size());
            continue;
        }
        if (arg.rfind(flag, 0) != 0) {
            argv[out++] = argv[i];
            continue;
        }
        g_sizes.clear();
        for (std::size_t at = flag.size(); at < arg.size();) {
            const std::size_t comma = std::min(arg.find(',', at), arg.size());
            const unsigned long long n = std::strtoull(arg.substr(at, comma - at).c_str(), nullptr, 10);
            if (n > 0) g_sizes.push_back(static_cast<std::size_t>(n));
            at = comma + 1;
        }
    }
    argc = out;
    return simd;
}

int main(int argc, char** argv) {
    const std::string simd = parseOwnFlags(argc, argv);
    std::unique_ptr<core::simd::ScopedKernelTarget> forced;
    if (!simd.empty()) {
        for (const core::simd::KernelTarget& t : core::simd::availableKernelTargets())
            if (t.name == simd) forced = std::make_unique<core::simd::ScopedKernelTarget>(t.bits);
        if (!forced) {
            std::fprintf(stderr, "SIMD target %s is not available here; available:", simd.c_str());
            for (const core::simd::KernelTarget& t : core::simd::availableKernelTargets())
                std::fprintf(stderr, " %s", t.name.c_str());
            std::fprintf(stderr, "\n");
            return 1;
        }
    }
    const std::vector<Case> cases = {
        {core::kBaselineBackend, false, 1}, {core::kBaselineBackend, true, 1},
        {"cpu-lbs-palette", false, 1},      {"cpu-lbs-palette", true, 1},
        {"cpu-lbs-palette", false, 2},      {"cpu-lbs-palette", true, 2},
        {"cpu-lbs-seed-scalar", false, 1},  {"cpu-lbs-seed", false, 1},
        {"cpu-lbs-seed-scalar", true, 1},   {"cpu-lbs-seed", true, 1},
        {"cpu-dqs", false, 1},              {"cpu-dqs", true, 1},
        {"cpu-dqs", false, 2},              {"cpu-dqs", true, 2},
    };
    for (const Case& c : cases)
        for (std::size_t n : g_sizes)
            benchmark::RegisterBenchmark(nameOf(c, n).c_str(),
                                         [c, n](benchmark::State& s) { runCase(s, c, n); })
                ->Unit(benchmark::kMicrosecond)
                ->UseRealTime()
                ->MinTime(0.2);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    copyBandwidth();
    SummaryReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    printSummary(reporter, cases);
    benchmark::Shutdown();
    return 0;
}
