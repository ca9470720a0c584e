// ui::ViewportState: setters that emit only on a real change.
#include "ui/viewport_state.h"

namespace ui {

void ViewportState::setVsync(bool on) {
    if (on == m_vsync) return;
    m_vsync = on;
    emit vsyncChanged(on);
}

void ViewportState::setAntialiasing(int samples) {
    samples = samples < 0 ? kAutoAntialiasing : (samples < 2 ? 0 : samples);
    if (samples == m_antialiasing) return;
    m_antialiasing = samples;
    emit antialiasingChanged(samples);
}

void ViewportState::setFrameStats(const render::FrameStats& stats) {
    if (stats == m_frameStats) return;
    m_frameStats = stats;
    emit frameStatsChanged();
}

void ViewportState::setRendererInfo(const QString& info) {
    if (info == m_rendererInfo) return;
    m_rendererInfo = info;
    emit rendererInfoChanged(info);
}

}  // namespace ui
