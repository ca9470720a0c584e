#include "core/simd/vertex_parallel.h"

#include <algorithm>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace core::simd {

struct VertexParallel::Arena {
    explicit Arena(int threads) : arena(threads) {}
    tbb::task_arena arena;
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
    m_arena = resolved > 1 ? std::make_unique<Arena>(resolved) : nullptr;
}

void VertexParallel::run(std::size_t count, RangeFunction function, const void* context) {
    if (count == 0) return;
    const std::size_t useful = std::max<std::size_t>(1, count / kMinVerticesPerThread);
    const std::size_t parts = std::min<std::size_t>(static_cast<std::size_t>(m_threads), useful);
    if (parts <= 1 || !m_arena) {
        function(context, 0, count);
        return;
    }
    // Equal ranges rounded to kRangeAlignment; the last takes the remainder.
    const std::size_t step =
        (count / parts + kRangeAlignment - 1) / kRangeAlignment * kRangeAlignment;
    m_arena->arena.execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, parts, 1),
            [&](const tbb::blocked_range<std::size_t>& r) {
                for (std::size_t part = r.begin(); part != r.end(); ++part) {
                    const std::size_t begin = std::min(count, part * step);
                    const std::size_t end =
                        part + 1 == parts ? count : std::min(count, begin + step);
                    if (begin < end) function(context, begin, end);
                }
            },
            tbb::static_partitioner());
    });
}

}  // namespace core::simd
