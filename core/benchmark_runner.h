#pragma once
// Skinning benchmarks shared by `skinspect-cli bench` and the app's Benchmark dock, so both
// report the same figures for a backend.
//
// For each (backend, vertex count) case: the character is replicated to that many vertices
// (replicateCharacter), the backend is prepared, `warmupFrames` frames are deformed and
// discarded, then `runs` runs of `frames` frames are timed with a steady clock. A frame is
// one call of SkinningBackend::deformInPlace() for the next pose of a fixed pose cycle
// (the clip sampled at evenly spaced times), so every backend deforms the same poses.
// Reported: the median over runs of ms per frame, its spread (fastest and slowest run),
// vertices per second from the median, the ratio to the in-run baseline backend
// (kBaselineBackend, measured in the same run at the same size and thread count) and the
// ratio to the memory-bandwidth bound (copy bandwidth measured with the case's thread count
// / backend bytesPerVertex()).
//
// GPU backends need a current OpenGL context on the calling thread (the caller's job).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/character.h"
#include "core/pose.h"
#include "core/skinning_backend.h"

namespace core {

// The plain scalar GLM loop (blend four mat3x4, transform) every ratio is relative to.
inline constexpr const char* kBaselineBackend = "cpu-lbs-glm-scalar";

struct BenchConfig {
    std::vector<std::string> backends;      // registry names, in the order to run
    std::vector<std::size_t> vertexCounts;  // 0 = the character as loaded
    int threads = 1;                        // SkinningBackend::setThreadCount()
    bool normals = true;                    // deform normals too
    // Length of the normals: Unnormalised is what a renderer draws (deformInPlace()'s
    // default), Unit what export and picking need.
    NormalLength normalLength = NormalLength::Unnormalised;
    int warmupFrames = 10;
    int frames = 50;              // frames per timed run
    int runs = 7;                 // timed runs; the median is reported
    int poseCount = 32;           // size of the pose cycle
    bool includeBaseline = true;  // run kBaselineBackend first when not listed
};

struct BenchResult {
    std::string backend;
    SkinningDevice device = SkinningDevice::Cpu;
    std::string simdTarget;  // SkinningBackend::simdTarget()
    std::size_t vertices = 0;
    int threads = 1;  // SkinningBackend::threadCount() as run
    bool normals = true;
    NormalLength normalLength = NormalLength::Unnormalised;
    int runs = 0;
    int frames = 0;
    double msPerFrame = 0;              // median over runs
    double msPerFrameMin = 0;           // fastest run
    double msPerFrameMax = 0;           // slowest run
    double verticesPerSecond = 0;       // vertices / median seconds per frame
    double ratioToBaseline = 0;         // verticesPerSecond / baseline's; 0 if none
    double copyBytesPerSecond = 0;      // the bound's bandwidth (machine, `threads`)
    double boundVerticesPerSecond = 0;  // copy bandwidth / bytesPerVertex; 0 if n/a
    double ratioToBound = 0;            // verticesPerSecond / bound; 0 if n/a
    std::string error;                  // non-empty: this case failed (others ran)
};

// Memory copy bandwidth measured with `threads` threads copying at once.
struct CopyBandwidth {
    int threads = 1;
    double bytesPerSecond = 0;  // bytes read + written per second, all threads
};

struct BenchMachine {
    std::string cpuModel;  // /proc/cpuinfo "model name", or "unknown"
    int hardwareThreads = 1;
    double copyBytesPerSecond = 0;  // 1 thread: bytes read + written per second by memcpy
    std::vector<CopyBandwidth> copyBandwidths;  // per thread count measured, ascending
    std::string simdTarget;                     // the kernels' SIMD target when described
    bool simdForced = false;                    // forced (simd/kernel_target.h), not the best
    std::string loadAverageStart;               // readLoadAverage() when described
    std::string loadAverageEnd;                 // readLoadAverage() after the run (the caller's)

    // The bandwidth measured with `threads` threads: its copyBandwidths entry, else
    // copyBytesPerSecond for 1 thread, else 0 (no bound for that count).
    double copyBytesPerSecondFor(int threads) const;
};

// Progress: (cases done, cases total, result of the case just done), after every case,
// failed ones included. Return true from `cancelled` (polled between frames) to stop: the
// case under way is dropped and the cases finished so far are returned.
struct BenchCallbacks {
    std::function<void(int done, int total, const BenchResult& last)> progress;
    std::function<bool()> cancelled;
};

// A character with exactly `vertexCount` vertices made of copies of `character`'s mesh
// (0 or the mesh's own count: an equal copy). Triangles are copied with the vertices they
// use; the skeleton and bind pose are shared unchanged.
// Copies are not moved apart: vertex i has vertex (i mod n)'s position, UV and influences,
// so it deforms exactly like it. The last copy may be partial: it keeps only the polygons
// whose vertices are all kept. The mesh must not be empty and vertexCount must fit an int
// (asserted).
Character replicateCharacter(const Character& character, std::size_t vertexCount);

// `count` (>= 1) poses sampled evenly over `clip` (looping, at times i * duration / count),
// or the bind pose repeated without one. The clip's joint count must be the character's
// (asserted: check with checkAnimationFits()).
std::vector<Pose> benchPoses(const Character& character, const Animation* clip, int count);

// Median, fastest and slowest of per-run times (ms per frame). The median of an even
// count is the mean of the two middle values; all zero for no runs.
struct BenchStats {
    double median = 0;
    double min = 0;
    double max = 0;
};
BenchStats summariseRuns(std::vector<double> msPerFrameOfEachRun);

// Measures memcpy bandwidth over a buffer well beyond the caches with `threads` (>= 1)
// threads, each copying its own slice, all at once (best of a few copies): bytes read +
// written per second by all of them together.
double measureCopyBandwidth(int threads = 1);
// The first three fields of /proc/loadavg (load over 1, 5 and 15 minutes), "" where
// unreadable: timing figures are read against it.
std::string readLoadAverage();
// CPU model, hardware threads, the SIMD target in force, readLoadAverage(), and
// measureCopyBandwidth() for each of `bandwidthThreads` (0 = hardwareThreads; 1 is always
// measured, duplicates once) unless `measureBandwidth` is false (bandwidths left 0: the
// caller knows them, or needs no bound).
BenchMachine describeMachine(bool measureBandwidth = true,
                             const std::vector<int>& bandwidthThreads = {1, 2});

// Runs every case of `config` on `character` with backends from `registry`: for each vertex
// count (outer loop, the character replicated once per count), each backend in order, with
// kBaselineBackend first when includeBaseline. A baseline missing from the registry is
// skipped (every ratioToBaseline stays 0). A case that fails (unknown backend, prepare()
// or deformInPlace() returning false) gets a result with `error` set; the others still run.
std::vector<BenchResult> runBenchmark(const BenchConfig& config, const Character& character,
                                      const Animation* clip, const BackendRegistry& registry,
                                      const BenchMachine& machine,
                                      const BenchCallbacks& callbacks = {});

// One BenchConfig per entry of `threadCounts` (in order), copies of `base` with its thread
// count set: the first runs every backend of `base`, the later ones only the CPU backends
// that really use more than one thread (asked of fresh instances), since single-threaded
// ones would only repeat their figures; the baseline is re-measured in each pass (when
// base.includeBaseline). A later pass with no such backend is left out. The CLI's
// --threads list and the Benchmark dock both run these passes.
std::vector<BenchConfig> benchPasses(const BenchConfig& base, const std::vector<int>& threadCounts,
                                     const BackendRegistry& registry);

// CSV with a header row, one row per result (the CLI's --csv and the dock's export). Each
// row's copy_bytes_per_second is its bound's bandwidth; copy_bandwidths lists every one
// measured ("1=3.85e+10;2=5.1e+10", threads=bytes per second).
std::string benchResultsToCsv(const BenchMachine& machine, const std::vector<BenchResult>& results);

}  // namespace core
