#pragma once
// ui::ViewportState: how the viewport makes its frames (vsync pacing, antialiasing) and what
// it reports of them (frame statistics, the OpenGL renderer). Part of the editor state,
// owned by the Session (Session::viewportState()); the viewport writes the reports, the
// Backend dock shows them and sets the options, the main window keeps the options in
// QSettings. Each setter emits its …Changed signal only when the value actually changes.

#include <QObject>
#include <QString>

#include "render/render_options.h"

namespace ui {

class ViewportState : public QObject {
    Q_OBJECT
public:
    explicit ViewportState(QObject* parent = nullptr) : QObject(parent) {}

    // True (default): continuous redraws paced to the display refresh; false: flat out.
    bool vsync() const { return m_vsync; }
    // MSAA samples (0 off, 2, 4, 8), or kAutoAntialiasing for the renderer's default (none on
    // software rasterisers such as llvmpipe, else 4).
    static constexpr int kAutoAntialiasing = -1;
    int antialiasing() const { return m_antialiasing; }
    // The viewport's frame timings, averaged (render::FrameStats: one type from the renderer
    // to the Backend dock).
    const render::FrameStats& frameStats() const { return m_frameStats; }
    // "<GL_RENDERER> (OpenGL <major>.<minor>)" of the viewport's context; empty until it
    // exists.
    QString rendererInfo() const { return m_rendererInfo; }

public slots:
    void setVsync(bool on);
    void setAntialiasing(int samples);  // < 0: automatic; 1 counts as off
    void setFrameStats(const render::FrameStats& stats);
    void setRendererInfo(const QString& info);

signals:
    void vsyncChanged(bool on);
    void antialiasingChanged(int samples);
    void frameStatsChanged();
    void rendererInfoChanged(const QString& info);

private:
    bool m_vsync = true;
    int m_antialiasing = kAutoAntialiasing;
    render::FrameStats m_frameStats;
    QString m_rendererInfo;
};

}  // namespace ui
