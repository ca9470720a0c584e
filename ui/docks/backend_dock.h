#pragma once
// The skinning backends: every registered one (CPU rigid, CPU LBS, the GPU ones, …) in a
// chooser, the live frame rate and per-frame times (skinning, upload, draw, whole frame)
// the viewport measures on the OpenGL renderer named in the group title, vsync and the
// viewport's antialiasing (MSAA samples; automatic: none on llvmpipe, else 4x).
// Switching backends keeps the pose.

#include <QDockWidget>
#include <QPointer>
#include <QTimer>

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;

namespace ui {

class Session;

class BackendDock : public QDockWidget {
    Q_OBJECT
public:
    explicit BackendDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    QComboBox* backendCombo() const { return m_backends; }
    // Re-reads the registry (call after registering backends).
    void refreshBackends();

private:
    QGroupBox* createStats();
    void onBackendChanged();
    void onRefusalsChanged();
    void onRendererChanged();
    void refreshStats();
    void onAntialiasingChanged(int samples);
    QLabel* statLabel(const QString& name);
    void onNoticeChanged();
    void elideNotice();
    void resizeEvent(QResizeEvent* event) override;

    QPointer<Session> m_session;
    QComboBox* m_backends;
    QLabel* m_notice = nullptr;  // why the backend was switched (Session::backendNotice)
    QGroupBox* m_stats = nullptr;
    QLabel* m_fps = nullptr;
    QLabel* m_frame = nullptr;
    QLabel* m_skinning = nullptr;
    QLabel* m_upload = nullptr;
    QLabel* m_draw = nullptr;
    QCheckBox* m_vsync;
    QComboBox* m_antialiasing;
    QTimer m_statsTimer;
};

}  // namespace ui
