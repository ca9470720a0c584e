// Skinning benchmarks: replicated characters, a fixed pose cycle, steady-clock timing of
// SkinningBackend::deformInPlace(), and the machine figures the results are read against.
//
// Method after the usual micro-benchmark practice (warm-up discarded, several timed runs,
// the median reported with its spread, because the median is robust to the odd run hit by
// an interrupt or a frequency change) and the roofline model's memory bound: S. Williams,
// A. Waterman and D. Patterson, "Roofline: an insightful visual performance model for
// multicore architectures" (CACM 2009). Skinning streams every vertex's inputs once per
// frame, so its ceiling on large meshes is memory bandwidth / bytes per vertex.
#include "core/benchmark_runner.h"

#include <algorithm>
#include <barrier>
#include <charconv>
#include <chrono>
#include <climits>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "core/assert.h"
#include "core/sampling.h"
#include "core/simd/kernel_target.h"
#include "core/simd/skinning_kernels.h"

namespace core {
namespace {

using Clock = std::chrono::steady_clock;

// Appends the polygons of `mesh` whose vertices are all below `kept`, indices shifted by
// `offset` (the first vertex of this copy).
void appendFaces(const SkinnedMesh& mesh, std::uint32_t offset, std::size_t kept, RawMesh& raw) {
    const std::span<const std::uint32_t> sizes = mesh.faceSizes();
    const std::span<const std::uint32_t> indices = mesh.faceIndices();
    const std::span<const std::uint32_t> starts = mesh.faceOffsets();
    if (kept == static_cast<std::size_t>(mesh.vertexCount())) {  // a whole copy: every polygon
        raw.faceSizes.insert(raw.faceSizes.end(), sizes.begin(), sizes.end());
        const std::size_t at = raw.faceIndices.size();
        raw.faceIndices.insert(raw.faceIndices.end(), indices.begin(), indices.end());
        for (std::size_t i = at; i < raw.faceIndices.size(); ++i) raw.faceIndices[i] += offset;
        return;
    }
    for (std::size_t f = 0; f < sizes.size(); ++f) {
        const std::uint32_t* first = indices.data() + starts[f];
        const std::uint32_t* last = first + sizes[f];
        if (!std::all_of(first, last, [&](std::uint32_t i) { return i < kept; })) continue;
        raw.faceSizes.push_back(sizes[f]);
        for (const std::uint32_t* i = first; i != last; ++i) raw.faceIndices.push_back(*i + offset);
    }
}

// Shortest round-trip text of a number (locale independent).
std::string numberText(double value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("0");
}

// RFC 4180 field: quoted when it holds a comma, quote or line break.
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

bool isCancelled(const BenchCallbacks& callbacks) {
    return callbacks.cancelled && callbacks.cancelled();
}

enum class FramesOutcome { Done, Failed, Cancelled };

// `frames` calls of deformInPlace() on the pose cycle from `nextPose` on, polling for cancel
// before each one.
FramesOutcome deformFrames(SkinningBackend& backend, const std::vector<Pose>& poses,
                           std::size_t& nextPose, int frames, const BenchConfig& config,
                           const BenchCallbacks& callbacks) {
    for (int f = 0; f < frames; ++f) {
        if (isCancelled(callbacks)) return FramesOutcome::Cancelled;
        if (!backend.deformInPlace(poses[nextPose], config.normals, config.normalLength))
            return FramesOutcome::Failed;
        nextPose = (nextPose + 1) % poses.size();
    }
    return FramesOutcome::Done;
}

// What one case needs besides the backend's name.
struct CaseInputs {
    const BenchConfig& config;
    const Character& character;
    const std::vector<Pose>& poses;
    const BackendRegistry& registry;
    const BenchMachine& machine;
    const BenchCallbacks& callbacks;
};

// Times `backend` (prepared) into `result`. False when cancelled.
bool timeBackend(SkinningBackend& backend, const CaseInputs& in, BenchResult& result) {
    const BenchConfig& config = in.config;
    std::size_t nextPose = 0;
    FramesOutcome outcome =
        deformFrames(backend, in.poses, nextPose, config.warmupFrames, config, in.callbacks);
    std::vector<double> msPerRun;
    msPerRun.reserve(static_cast<std::size_t>(config.runs));
    for (int r = 0; r < config.runs && outcome == FramesOutcome::Done; ++r) {
        const Clock::time_point start = Clock::now();
        outcome = deformFrames(backend, in.poses, nextPose, config.frames, config, in.callbacks);
        const std::chrono::duration<double, std::milli> elapsed = Clock::now() - start;
        msPerRun.push_back(elapsed.count() / config.frames);
    }
    if (outcome == FramesOutcome::Cancelled) return false;
    if (outcome == FramesOutcome::Failed) {
        result.error = "deformInPlace() failed";
        return true;
    }
    const BenchStats stats = summariseRuns(std::move(msPerRun));
    result.msPerFrame = stats.median;
    result.msPerFrameMin = stats.min;
    result.msPerFrameMax = stats.max;
    if (stats.median > 0)
        result.verticesPerSecond = static_cast<double>(result.vertices) / (stats.median / 1000.0);
    const std::size_t bytes = backend.bytesPerVertex(config.normals);
    result.copyBytesPerSecond = in.machine.copyBytesPerSecondFor(result.threads);
    if (bytes > 0 && result.copyBytesPerSecond > 0) {
        result.boundVerticesPerSecond = result.copyBytesPerSecond / static_cast<double>(bytes);
        result.ratioToBound = result.verticesPerSecond / result.boundVerticesPerSecond;
    }
    return true;
}

// One (backend, size) case. nullopt when cancelled.
std::optional<BenchResult> runCase(const std::string& name, const CaseInputs& in) {
    BenchResult result;
    result.backend = name;
    result.vertices = static_cast<std::size_t>(in.character.mesh.vertexCount());
    result.threads = in.config.threads;
    result.normals = in.config.normals;
    result.normalLength = in.config.normalLength;
    result.runs = in.config.runs;
    result.frames = in.config.frames;
    if (const BackendInfo* info = in.registry.find(name)) result.device = info->device;
    std::unique_ptr<SkinningBackend> backend = in.registry.create(name);
    if (!backend) {
        result.error = "unknown backend '" + name + "'";
        return result;
    }
    result.simdTarget = backend->simdTarget();
    Report report;
    if (!backend->prepare(in.character, report)) {
        result.error = "prepare() failed: " + report.firstError();
        return result;
    }
    backend->setThreadCount(in.config.threads);
    result.threads = backend->threadCount();
    if (!timeBackend(*backend, in, result)) return std::nullopt;
    return result;
}

// config.backends with the baseline moved (or, with includeBaseline, added) to the front
// when the registry has it.
std::vector<std::string> backendOrder(const BenchConfig& config, const BackendRegistry& registry) {
    std::vector<std::string> order;
    const bool listed = std::find(config.backends.begin(), config.backends.end(),
                                  kBaselineBackend) != config.backends.end();
    const bool known = registry.find(kBaselineBackend) != nullptr;
    if (known && (listed || config.includeBaseline)) order.push_back(kBaselineBackend);
    for (const std::string& name : config.backends)
        if (!known || name != kBaselineBackend) order.push_back(name);
    return order;
}

std::string trimmed(const std::string& text) {
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

Character replicateCharacter(const Character& character, std::size_t vertexCount) {
    const SkinnedMesh& mesh = character.mesh;
    const std::size_t n = static_cast<std::size_t>(mesh.vertexCount());
    SKIN_ASSERT(n > 0, "core::replicateCharacter(): the mesh has no vertex");
    if (vertexCount == 0) vertexCount = n;
    SKIN_ASSERT(vertexCount <= static_cast<std::size_t>(INT_MAX),
                "core::replicateCharacter(): more vertices than an int holds");
    const std::size_t k = static_cast<std::size_t>(mesh.influencesPerVertex());
    const std::size_t copies = (vertexCount + n - 1) / n;

    RawMesh raw;
    raw.influencesPerVertex = mesh.influencesPerVertex();
    // Reserved, then appended copy by copy: each byte is written once.
    raw.positions.reserve(vertexCount);
    raw.uvs.reserve(vertexCount);
    raw.influences.reserve(vertexCount * k);
    raw.faceSizes.reserve(copies * mesh.faceSizes().size());
    raw.faceIndices.reserve(copies * mesh.faceIndices().size());
    for (std::size_t start = 0; start < vertexCount; start += n) {
        const std::size_t kept = std::min(n, vertexCount - start);
        const auto keptOf = [kept](auto span, std::size_t per) {
            return span.subspan(0, kept * per);
        };
        const std::span<const glm::vec3> positions = keptOf(mesh.positions(), 1);
        const std::span<const glm::vec2> uvs = keptOf(mesh.uvs(), 1);
        const std::span<const Influence> influences = keptOf(mesh.influences(), k);
        raw.positions.insert(raw.positions.end(), positions.begin(), positions.end());
        raw.uvs.insert(raw.uvs.end(), uvs.begin(), uvs.end());
        raw.influences.insert(raw.influences.end(), influences.begin(), influences.end());
        appendFaces(mesh, static_cast<std::uint32_t>(start), kept, raw);
    }

    return withRebuiltMesh(character, std::move(raw),
                           "core::replicateCharacter(): the copy does not rebuild");
}

std::vector<Pose> benchPoses(const Character& character, const Animation* clip, int count) {
    SKIN_ASSERT(count >= 1, "core::benchPoses(): count must be >= 1");
    if (!clip) return std::vector<Pose>(static_cast<std::size_t>(count), character.bindPose);
    SKIN_ASSERT(clip->jointCount() == character.skeleton.jointCount(),
                "core::benchPoses(): the clip's joint count differs from the character's");
    std::vector<Pose> poses(static_cast<std::size_t>(count));
    const double duration = clip->duration(true);
    for (int i = 0; i < count; ++i)
        sample(*clip, duration * i / count, SampleOptions{}, poses[static_cast<std::size_t>(i)]);
    return poses;
}

BenchStats summariseRuns(std::vector<double> ms) {
    BenchStats stats;
    if (ms.empty()) return stats;
    std::sort(ms.begin(), ms.end());
    const std::size_t mid = ms.size() / 2;
    stats.median = ms.size() % 2 ? ms[mid] : (ms[mid - 1] + ms[mid]) / 2;
    stats.min = ms.front();
    stats.max = ms.back();
    return stats;
}

double BenchMachine::copyBytesPerSecondFor(int threads) const {
    for (const CopyBandwidth& b : copyBandwidths)
        if (b.threads == threads) return b.bytesPerSecond;
    return threads == 1 ? copyBytesPerSecond : 0.0;
}

double measureCopyBandwidth(int threads) {
    SKIN_ASSERT(threads >= 1, "core::measureCopyBandwidth(): threads must be >= 1");
    // 256 MiB each way: far beyond any last-level cache, so the copy runs from DRAM.
    constexpr std::size_t kBytes = std::size_t(256) << 20;
    constexpr int kCopies = 5;
    const std::unique_ptr<char[]> source(new char[kBytes]);
    const std::unique_ptr<char[]> target(new char[kBytes]);
    const std::size_t slice = kBytes / static_cast<std::size_t>(threads);
    // Every worker touches its own slices first (page faults untimed, and on NUMA machines
    // the pages land near the thread that copies them), then copies once per round between
    // two barriers. Each worker times its own copy; a round lasts from the first start to the
    // last end. (Timing from the main thread overstated the bandwidth: with more threads
    // than cores it could be scheduled late, after the copies had begun.)
    std::barrier sync(threads + 1);
    std::vector<Clock::time_point> starts(static_cast<std::size_t>(threads));
    std::vector<Clock::time_point> ends(static_cast<std::size_t>(threads));
    std::vector<std::jthread> workers;
    for (int t = 0; t < threads; ++t) {
        workers.emplace_back([&, t] {
            const std::size_t begin = static_cast<std::size_t>(t) * slice;
            const std::size_t size = t + 1 == threads ? kBytes - begin : slice;
            std::memset(source.get() + begin, 0x5a, size);
            std::memset(target.get() + begin, 0, size);
            for (int i = 0; i < kCopies; ++i) {
                sync.arrive_and_wait();  // start
                starts[static_cast<std::size_t>(t)] = Clock::now();
                std::memcpy(target.get() + begin, source.get() + begin, size);
                ends[static_cast<std::size_t>(t)] = Clock::now();
                sync.arrive_and_wait();  // done
            }
        });
    }
    double best = 0;
    volatile char sink = 0;
    for (int i = 0; i < kCopies; ++i) {
        sync.arrive_and_wait();
        sync.arrive_and_wait();
        const std::chrono::duration<double> elapsed =
            *std::max_element(ends.begin(), ends.end()) -
            *std::min_element(starts.begin(), starts.end());
        sink = sink + target[static_cast<std::size_t>(i) * 4099];  // keeps the copy observable
        if (elapsed.count() > 0) best = std::max(best, 2.0 * kBytes / elapsed.count());
    }
    return best;
}

std::string readLoadAverage() {
    std::ifstream file("/proc/loadavg");
    std::string one, five, fifteen;
    if (!(file >> one >> five >> fifteen)) return {};
    return one + " " + five + " " + fifteen;
}

BenchMachine describeMachine(bool measureBandwidth, const std::vector<int>& bandwidthThreads) {
    BenchMachine machine;
    machine.cpuModel = "unknown";
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        const std::size_t colon = line.find(':');
        if (colon == std::string::npos || trimmed(line.substr(0, colon)) != "model name") continue;
        const std::string model = trimmed(line.substr(colon + 1));
        if (!model.empty()) machine.cpuModel = model;
        break;
    }
    machine.hardwareThreads = std::max(1u, std::thread::hardware_concurrency());
    machine.simdTarget = simd::dispatchedTargetName();
    machine.simdForced = !simd::forcedKernelTarget().empty();
    machine.loadAverageStart = readLoadAverage();
    if (!measureBandwidth) return machine;
    std::vector<int> counts{1};
    for (const int t : bandwidthThreads) counts.push_back(t == 0 ? machine.hardwareThreads : t);
    std::sort(counts.begin(), counts.end());
    counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
    for (const int t : counts)
        if (t >= 1) machine.copyBandwidths.push_back({t, measureCopyBandwidth(t)});
    machine.copyBytesPerSecond = machine.copyBandwidths.front().bytesPerSecond;
    return machine;
}

std::vector<BenchResult> runBenchmark(const BenchConfig& config, const Character& character,
                                      const Animation* clip, const BackendRegistry& registry,
                                      const BenchMachine& machine,
                                      const BenchCallbacks& callbacks) {
    SKIN_ASSERT(
        config.frames >= 1 && config.runs >= 1 && config.warmupFrames >= 0 && config.poseCount >= 1,
        "core::runBenchmark(): frames, runs and poseCount must be >= 1, warmupFrames >= 0");
    const std::vector<std::string> order = backendOrder(config, registry);
    const std::vector<Pose> poses = benchPoses(character, clip, config.poseCount);
    const int total = static_cast<int>(order.size() * config.vertexCounts.size());
    std::vector<BenchResult> results;
    for (const std::size_t count : config.vertexCounts) {
        if (isCancelled(callbacks)) return results;
        const bool asLoaded =
            count == 0 || count == static_cast<std::size_t>(character.mesh.vertexCount());
        std::optional<Character> replicated;
        if (!asLoaded) replicated = replicateCharacter(character, count);
        const CaseInputs in{config,   asLoaded ? character : *replicated, poses, registry, machine,
                            callbacks};
        double baselineRate = 0;  // this size's baseline vertices per second, once measured
        for (const std::string& name : order) {
            std::optional<BenchResult> result = runCase(name, in);
            if (!result) return results;
            if (name == kBaselineBackend && result->error.empty())
                baselineRate = result->verticesPerSecond;
            if (baselineRate > 0)
                result->ratioToBaseline = result->verticesPerSecond / baselineRate;
            results.push_back(std::move(*result));
            if (callbacks.progress)
                callbacks.progress(static_cast<int>(results.size()), total, results.back());
        }
    }
    return results;
}

std::vector<BenchConfig> benchPasses(const BenchConfig& base, const std::vector<int>& threadCounts,
                                     const BackendRegistry& registry) {
    std::vector<std::string> threaded;
    for (const std::string& name : base.backends) {
        const BackendInfo* info = registry.find(name);
        if (!info || info->device != SkinningDevice::Cpu) continue;
        const std::unique_ptr<SkinningBackend> backend = registry.create(name);
        if (!backend) continue;
        backend->setThreadCount(2);  // cheap on an unprepared backend
        if (backend->threadCount() > 1) threaded.push_back(name);
    }
    std::vector<BenchConfig> passes;
    for (const int threads : threadCounts) {
        BenchConfig config = base;
        config.threads = threads;
        if (!passes.empty()) {
            if (threaded.empty()) continue;
            config.backends = threaded;
        }
        passes.push_back(std::move(config));
    }
    return passes;
}

std::string benchResultsToCsv(const BenchMachine& machine,
                              const std::vector<BenchResult>& results) {
    std::string csv =
        "backend,device,simd_target,vertices,threads,normals,runs,frames,ms_per_frame_median,"
        "ms_per_frame_min,ms_per_frame_max,vertices_per_second,ratio_to_baseline,"
        "bound_vertices_per_second,ratio_to_bound,error,cpu_model,hardware_threads,"
        "copy_bytes_per_second,normal_length,copy_bandwidths,simd_in_force,load_average_start,"
        "load_average_end\n";
    std::string bandwidths;  // "1=3.85e+10;2=5.1e+10"
    for (const CopyBandwidth& b : machine.copyBandwidths)
        bandwidths += (bandwidths.empty() ? "" : ";") + std::to_string(b.threads) + "=" +
                      numberText(b.bytesPerSecond);
    const std::string simd = machine.simdTarget + (machine.simdForced ? " (forced)" : "");
    for (const BenchResult& r : results) {
        const std::string fields[] = {csvField(r.backend),
                                      toString(r.device),
                                      csvField(r.simdTarget),
                                      std::to_string(r.vertices),
                                      std::to_string(r.threads),
                                      r.normals ? "1" : "0",
                                      std::to_string(r.runs),
                                      std::to_string(r.frames),
                                      numberText(r.msPerFrame),
                                      numberText(r.msPerFrameMin),
                                      numberText(r.msPerFrameMax),
                                      numberText(r.verticesPerSecond),
                                      numberText(r.ratioToBaseline),
                                      numberText(r.boundVerticesPerSecond),
                                      numberText(r.ratioToBound),
                                      csvField(r.error),
                                      csvField(machine.cpuModel),
                                      std::to_string(machine.hardwareThreads),
                                      numberText(r.copyBytesPerSecond),
                                      toString(r.normalLength),
                                      bandwidths,
                                      csvField(simd),
                                      machine.loadAverageStart,
                                      machine.loadAverageEnd};
        for (std::size_t i = 0; i < std::size(fields); ++i) csv += (i ? "," : "") + fields[i];
        csv += '\n';
    }
    return csv;
}

}  // namespace core
