#pragma once
// How the picked vertex's deformed position comes about under the active backend's
// skinning method (core::deriveVertex with its BackendInfo::module), at the current time:
// per influence the joint, weight, local position and contribution; their sum; then the
// position the CPU reference computes and the one a GPU backend of the same method computed,
// read back from the GPU (Session::deformationProbe(): the active backend when it is a GPU
// one, else the first registered GPU backend of the method; which one is said, and when
// there is none), with their difference in millimetres. For dual quaternion skinning: the
// blended dual quaternion before and after normalisation and which influences antipodality
// flipped. "Copy" puts the whole derivation on the clipboard as text.
//
// Its own dock rather than the Weights dock's "Picked vertex" group: that group is a quick
// look that fits beside the display options (seed-formula terms, bind and deformed
// position); this view is per method, carries dual quaternions and a GPU read-back, and
// needs the room of a dock of its own.
//
// The GPU read-back deforms the whole mesh: it runs only while the dock is visible and a
// vertex is picked, once per event-loop turn however many changes came in it.

#include <QDockWidget>
#include <QPointer>
#include <QString>

#include "core/analysis/vertex_derivation.h"

class QFormLayout;
class QLabel;
class QPushButton;
class QTableView;

namespace ui {

class Session;
class VertexDerivationModel;

class VertexDock : public QDockWidget {
    Q_OBJECT
public:
    explicit VertexDock(QWidget* parent = nullptr);

    void setSession(Session* session);

    // The derivation shown (vertex -1: none).
    const core::VertexDerivation& derivation() const;
    VertexDerivationModel* model() const { return m_model; }
    QTableView* table() const { return m_table; }
    QPushButton* copyButton() const { return m_copy; }
    // The GPU backend whose read-back is shown; empty when none is (none of the method, or
    // no vertex).
    QString gpuBackend() const { return m_gpuBackend; }
    // |GPU - CPU reference| in millimetres; negative when there is no GPU result.
    double gpuDifferenceMm() const { return m_gpuDifferenceMm; }
    // The GPU read-back position (valid when gpuDifferenceMm() >= 0).
    glm::dvec3 gpuPosition() const { return m_gpuPosition; }
    // The shown text of a field by object name: "vertexTitle", "sum", "cpuPosition",
    // "gpuPosition", "difference", "blendReal", "normalizedReal", "flipped", ….
    QString fieldText(const QString& name) const;
    // What Copy puts on the clipboard.
    QString derivationText() const;

protected:
    void showEvent(QShowEvent* event) override;

private:
    QWidget* createContent();
    QTableView* createTable();
    void addRow(QFormLayout* form, const QString& label, const QString& name);
    void onCharacterChanged();
    void scheduleGpu();
    void refresh();
    void showCpu();
    void showDualQuaternion();
    void showGpu();
    QString chooseGpuBackend(QString* why) const;
    QLabel* field(const char* name) const;
    void showUsedColumns();
    void clear(const QString& why);

    QPointer<Session> m_session;
    VertexDerivationModel* m_model = nullptr;
    QLabel* m_title = nullptr;
    QTableView* m_table = nullptr;
    QFormLayout* m_form = nullptr;
    QPushButton* m_copy = nullptr;
    QString m_gpuBackend;
    double m_gpuDifferenceMm = -1.0;
    glm::dvec3 m_gpuPosition{0.0};
    bool m_gpuPending = false;
};

}  // namespace ui
