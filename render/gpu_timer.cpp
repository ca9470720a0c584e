#include "render/gpu_timer.h"

#include <utility>

#include "render/internal/gl.h"

namespace render {

GpuTimer::~GpuTimer() {
    release();
}

GpuTimer::GpuTimer(GpuTimer&& other) noexcept
    : m_ids(std::exchange(other.m_ids, {})),
      m_pending(std::exchange(other.m_pending, {})),
      m_next(other.m_next),
      m_running(std::exchange(other.m_running, false)),
      m_lastMs(other.m_lastMs) {}

GpuTimer& GpuTimer::operator=(GpuTimer&& other) noexcept {
    if (this != &other) {
        release();
        m_ids = std::exchange(other.m_ids, {});
        m_pending = std::exchange(other.m_pending, {});
        m_next = other.m_next;
        m_running = std::exchange(other.m_running, false);
        m_lastMs = other.m_lastMs;
    }
    return *this;
}

bool GpuTimer::create() {
    auto* f = internal::gl();
    if (!f) return false;
    release();
    f->glGenQueries(kRing, m_ids.data());
    return isAvailable();
}

void GpuTimer::release() {
    if (m_ids[0])
        if (auto* f = internal::gl()) f->glDeleteQueries(kRing, m_ids.data());
    m_ids = {};
    m_pending = {};
    m_running = false;
}

void GpuTimer::begin() {
    if (!isAvailable() || m_running) return;
    // A query still in flight in this slot is dropped (its frame's time is lost, harmless).
    m_pending[static_cast<size_t>(m_next)] = false;
    internal::gl()->glBeginQuery(GL_TIME_ELAPSED, m_ids[static_cast<size_t>(m_next)]);
    m_running = true;
}

void GpuTimer::end() {
    if (!m_running) return;
    internal::gl()->glEndQuery(GL_TIME_ELAPSED);
    m_pending[static_cast<size_t>(m_next)] = true;
    m_next = (m_next + 1) % kRing;
    m_running = false;
}

double GpuTimer::collect(bool wait) {
    auto* f = internal::gl();
    if (!f || !isAvailable()) return m_lastMs;
    // Oldest first, so the last one read is the most recent frame.
    for (int i = 0; i < kRing; ++i) {
        const size_t slot = static_cast<size_t>((m_next + i) % kRing);
        if (!m_pending[slot]) continue;
        GLint ready = 0;
        if (!wait) f->glGetQueryObjectiv(m_ids[slot], GL_QUERY_RESULT_AVAILABLE, &ready);
        if (!wait && !ready) continue;
        GLuint64 ns = 0;
        f->glGetQueryObjectui64v(m_ids[slot], GL_QUERY_RESULT, &ns);
        m_lastMs = static_cast<double>(ns) * 1e-6;
        m_pending[slot] = false;
    }
    return m_lastMs;
}

}  // namespace render
