#pragma once
// Splits a per-vertex kernel over worker threads: one contiguous vertex range per thread
// (static partition, boundaries on multiples of kRangeAlignment vertices). The calling thread
// runs the first range itself; the others are claimed by threadCount() - 1 persistent
// workers, started by the first run() that splits (setThreadCount() itself starts nothing),
// or by the calling thread when no worker is free to take them. After a job the
// workers poll for the next one for a short while before they sleep, so back-to-back frames skip
// the wake-up (measured on a 2-vCPU VM: 2 threads went from 1.74-1.78x to 1.87-1.91x one thread at
// 100k vertices, and from 1.1x to 1.6-1.7x at 10k, against a TBB task arena); with more threads
// than hardware threads they sleep at once. One thread runs the kernel inline without any worker.
// Nothing is allocated per run. run() is not reentrant: one job at a time per VertexParallel.

#include <cstddef>
#include <memory>

namespace core::simd {

// Range boundaries are multiples of this many vertices (a whole number of cache lines of
// 12-byte outputs and 32-byte palette vertices).
inline constexpr std::size_t kRangeAlignment = 64;
// Below this many vertices per extra thread, fewer threads are used (the handoff would
// cost more than it saves).
inline constexpr std::size_t kMinVerticesPerThread = 4096;
// The most threads one VertexParallel runs (larger counts are reduced to it).
inline constexpr int kMaxThreads = 1024;

class VertexParallel {
public:
    using RangeFunction = void (*)(const void* context, std::size_t begin, std::size_t end);

    VertexParallel();
    ~VertexParallel();
    VertexParallel(const VertexParallel&) = delete;
    VertexParallel& operator=(const VertexParallel&) = delete;

    // 1 = the calling thread only, 0 = every hardware thread, n = n threads (the calling
    // thread included; at most kMaxThreads). Negative counts are treated as 1.
    void setThreadCount(int threads);
    // The resolved count (0 already replaced by the hardware thread count).
    int threadCount() const { return m_threads; }

    // Calls function(context, begin, end) on disjoint, non-empty ranges covering
    // [0, count) (none for count 0), at most threadCount() of them and in parallel when
    // more than one thread is set; returns when all are done.
    void run(std::size_t count, RangeFunction function, const void* context);

private:
    struct Arena;
    int m_threads = 1;
    std::unique_ptr<Arena> m_arena;  // started by the first run() that splits
};

}  // namespace core::simd
