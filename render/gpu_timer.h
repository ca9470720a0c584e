#pragma once
// render::GpuTimer: GPU time of a frame through GL_TIME_ELAPSED queries (core since 3.3,
// ARB_timer_query before), move-only RAII. A small ring of queries keeps the viewport from
// stalling: collect(false) picks up results the GPU has finished (a frame or two late);
// collect(true) waits, for offscreen renders that need this frame's number.

#include <QtGui/qopengl.h>
#include <array>

namespace render {

class GpuTimer {
public:
    GpuTimer() = default;
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;
    GpuTimer(GpuTimer&& other) noexcept;
    GpuTimer& operator=(GpuTimer&& other) noexcept;

    // Creates the queries; false (timer unavailable) without a context or timer queries.
    bool create();
    void release();
    bool isAvailable() const { return m_ids[0] != 0; }

    void begin();  // no-op when unavailable or a query is already running
    void end();
    // Reads finished queries (all pending ones, waiting, when `wait`). Returns the latest
    // result in milliseconds, or -1 when none is known yet.
    double collect(bool wait);
    double lastMs() const { return m_lastMs; }

private:
    static constexpr int kRing = 3;
    std::array<GLuint, kRing> m_ids{};
    std::array<bool, kRing> m_pending{};
    int m_next = 0;
    bool m_running = false;
    double m_lastMs = -1.0;
};

}  // namespace render
