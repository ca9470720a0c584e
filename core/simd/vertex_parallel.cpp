#include "core/simd/vertex_parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace core::simd {

namespace {

// How long a worker keeps polling for the next job after finishing one, and how long the
// calling thread polls for the workers to finish, before each falls back to sleeping on a
// futex (std::atomic::wait). Waking a sleeping worker cost about 10 us on a 2-vCPU virtual
// machine, which at 100k vertices (80 us of work per thread) is a tenth of the frame;
// back-to-back frames (a benchmark, a scrub, a playing clip on a large mesh) find it still
// polling. Polling 200 us after each frame costs a 60 Hz viewport about 1 % of a core.
constexpr std::chrono::microseconds kPollBeforeSleep{200};

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

using Clock = std::chrono::steady_clock;

// Polls `value` until it differs from `old` for at most `poll` (none when oversubscribed:
// a polling thread would take the core from the one doing the work), then sleeps on it.
template <class T>
T awaitChange(const std::atomic<T>& value, T old, bool poll) {
    if (poll) {
        const Clock::time_point deadline = Clock::now() + kPollBeforeSleep;
        for (int spins = 0;; ++spins) {
            const T now = value.load(std::memory_order_acquire);
            if (now != old) return now;
            cpuRelax();
            if (spins % 64 == 63 && Clock::now() > deadline) break;
        }
    }
    for (;;) {
        value.wait(old, std::memory_order_acquire);
        const T now = value.load(std::memory_order_acquire);
        if (now != old) return now;
    }
}

}  // namespace

// One persistent thread per extra part. A job is published by bumping `generation` after
// writing its fields (release); worker i runs part i + 1 (if the job has it) and then counts
// `remaining` down, every worker for every job, so that no worker is still reading a job
// when the next one is written; the calling thread runs part 0 and then waits for
// `remaining` to reach 0. Nothing is allocated per job.
struct VertexParallel::Arena {
    explicit Arena(int threads)
        : poll(static_cast<unsigned>(threads) <=
               std::max(1u, std::thread::hardware_concurrency())) {
        workers.reserve(static_cast<std::size_t>(threads - 1));
        for (int i = 0; i + 1 < threads; ++i)
            workers.emplace_back([this, i] { workerLoop(static_cast<std::size_t>(i) + 1); });
    }
    ~Arena() {
        stop.store(true, std::memory_order_relaxed);
        generation.fetch_add(1, std::memory_order_release);
        generation.notify_all();
        for (std::thread& w : workers) w.join();
    }

    void runPart(std::size_t part) const {
        const std::size_t begin = std::min(count, part * step);
        const std::size_t end = part + 1 == parts ? count : std::min(count, begin + step);
        if (begin < end) function(context, begin, end);
    }

    void workerLoop(std::size_t part) {
        std::uint64_t seen = 0;
        for (;;) {
            seen = awaitChange(generation, seen, poll);
            if (stop.load(std::memory_order_relaxed)) return;
            if (part < parts) runPart(part);  // a small job may have fewer parts than threads
            if (remaining.fetch_sub(1, std::memory_order_acq_rel) == 1) remaining.notify_one();
        }
    }

    void run(std::size_t n, std::size_t partCount, std::size_t partStep, RangeFunction f,
             const void* c) {
        count = n;
        parts = partCount;
        step = partStep;
        function = f;
        context = c;
        remaining.store(static_cast<int>(workers.size()), std::memory_order_relaxed);
        generation.fetch_add(1, std::memory_order_release);
        generation.notify_all();
        runPart(0);
        for (int left = remaining.load(std::memory_order_acquire); left != 0;)
            left = awaitChange(remaining, left, poll);
    }

    const bool poll;
    std::vector<std::thread> workers;
    std::atomic<std::uint64_t> generation{0};
    std::atomic<int> remaining{0};
    std::atomic<bool> stop{false};
    // The job, written by run() before `generation` moves.
    std::size_t count = 0, parts = 0, step = 0;
    RangeFunction function = nullptr;
    const void* context = nullptr;
};

VertexParallel::VertexParallel() = default;
VertexParallel::~VertexParallel() = default;

void VertexParallel::setThreadCount(int threads) {
    int resolved = threads;
    if (threads == 0)
        resolved = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    resolved = std::max(1, resolved);
    if (resolved == m_threads) return;
    m_threads = resolved;
    m_arena.reset();  // the next run() starts the new count's workers
}

void VertexParallel::run(std::size_t count, RangeFunction function, const void* context) {
    if (count == 0) return;
    const std::size_t useful = std::max<std::size_t>(1, count / kMinVerticesPerThread);
    const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(m_threads), useful);
    if (parts <= 1) {
        function(context, 0, count);
        return;
    }
    if (!m_arena) m_arena = std::make_unique<Arena>(m_threads);
    // Equal ranges rounded to kRangeAlignment; the last takes the remainder.
    const std::size_t step =
        (count / parts + kRangeAlignment - 1) / kRangeAlignment * kRangeAlignment;
    m_arena->run(count, parts, step, function, context);
}

}  // namespace core::simd
