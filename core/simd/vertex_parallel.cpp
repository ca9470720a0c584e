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

// Persistent workers that claim parts of the current job. The job's parts are handed out
// by one atomic ticket, [generation : 32 | parts : 16 | next part : 16]: run() writes the
// job's fields, then publishes the ticket with part 0 already taken (release) and runs it;
// every thread, the caller included, then claims the next part with a compare-exchange
// until none is left, and the caller waits only for the parts that workers claimed. A worker
// that is not running when the job comes (descheduled on a loaded machine) simply finds no
// part left: the caller does not wait for it, which a fixed part per worker did (measured in
// the app, whose render thread competes for the cores: 2 threads ran at a third of 1).
// A worker reads the job's fields only after its claim succeeded, while the job is still
// running, so run() never rewrites them under it. Nothing is allocated per job.
struct VertexParallel::Arena {
    explicit Arena(int threads)
        : poll(static_cast<unsigned>(threads) <=
               std::max(1u, std::thread::hardware_concurrency())) {
        workers.reserve(static_cast<std::size_t>(threads - 1));
        for (int i = 0; i + 1 < threads; ++i) workers.emplace_back([this] { workerLoop(); });
    }
    ~Arena() {
        stop.store(true, std::memory_order_relaxed);
        ticket.fetch_add(std::uint64_t(1) << 32, std::memory_order_release);  // wakes them
        ticket.notify_all();
        for (std::thread& w : workers) w.join();
    }

    static std::uint64_t partsOf(std::uint64_t t) { return (t >> 16) & 0xFFFF; }
    static std::uint64_t nextOf(std::uint64_t t) { return t & 0xFFFF; }

    // Part `part` of a job of partCount parts (the count travels in the ticket).
    void runPart(std::size_t part, std::size_t partCount) const {
        const std::size_t begin = std::min(count, part * step);
        const std::size_t end = part + 1 == partCount ? count : std::min(count, begin + step);
        if (begin < end) function(context, begin, end);
    }

    // Claims and runs parts of the current job until none is left; returns the last ticket
    // seen.
    std::uint64_t claimParts() {
        std::uint64_t t = ticket.load(std::memory_order_acquire);
        while (nextOf(t) < partsOf(t)) {
            if (!ticket.compare_exchange_weak(t, t + 1, std::memory_order_acq_rel,
                                              std::memory_order_acquire))
                continue;  // t reloaded: another thread claimed, or a new job came
            runPart(static_cast<std::size_t>(nextOf(t)), static_cast<std::size_t>(partsOf(t)));
            if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == partsOf(t)) done.notify_one();
            t = ticket.load(std::memory_order_acquire);
        }
        return t;
    }

    void workerLoop() {
        // The ticket's value when the arena was built, not when this thread got to run: a
        // job or the stop published before that must still wake it.
        std::uint64_t seen = 0;
        for (;;) {
            seen = awaitChange(ticket, seen, poll);
            if (stop.load(std::memory_order_relaxed)) return;
            seen = claimParts();
        }
    }

    void run(std::size_t n, std::size_t partCount, std::size_t partStep, RangeFunction f,
             const void* c) {
        count = n;
        step = partStep;
        function = f;
        context = c;
        done.store(1, std::memory_order_relaxed);  // part 0, run below
        const std::uint64_t generation = (ticket.load(std::memory_order_relaxed) >> 32) + 1;
        ticket.store(generation << 32 | std::uint64_t(partCount) << 16 | 1,
                     std::memory_order_release);
        ticket.notify_all();
        runPart(0, partCount);
        claimParts();
        for (std::uint64_t finished = done.load(std::memory_order_acquire); finished != partCount;)
            finished = awaitChange(done, finished, true);
    }

    const bool poll;
    std::vector<std::thread> workers;
    std::atomic<std::uint64_t> ticket{0};
    std::atomic<std::uint64_t> done{0};  // parts of the current job finished
    std::atomic<bool> stop{false};
    // The job, written by run() while no part of any job is claimable.
    std::size_t count = 0, step = 0;
    RangeFunction function = nullptr;
    const void* context = nullptr;
};

VertexParallel::VertexParallel() = default;
VertexParallel::~VertexParallel() = default;

void VertexParallel::setThreadCount(int threads) {
    int resolved = threads;
    if (threads == 0)
        resolved = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    resolved = std::clamp(resolved, 1, kMaxThreads);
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
