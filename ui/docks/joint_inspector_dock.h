#pragma once
// The selected joint at the current time: parent, world position, orientation (quaternion
// and Euler angles), transform relative to its parent, rotation away from the bind pose,
// how many vertices it influences and its largest weight; then its twist about the bone
// axis and its matrix chain (internal::JointChainView), following the time, the clip, the
// interpolation and the backend (the dual quaternion appears for dual quaternion skinning).
// Its Pose section (internal::PoseEditor) rotates the joint by hand (pose mode).

#include <QDockWidget>
#include <QPointer>
#include <vector>

#include <glm/vec3.hpp>

#include "core/mesh_stats.h"

class QFormLayout;
class QLabel;

namespace ui {

class Session;
namespace internal {
class JointChainView;
class PoseEditor;
}  // namespace internal

class JointInspectorDock : public QDockWidget {
    Q_OBJECT
public:
    explicit JointInspectorDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    // The shown value of a field by its object name ("worldPosition", "parent", …), for tests.
    QString fieldText(const QString& field) const;
    internal::JointChainView* chainView() const { return m_chain; }
    internal::PoseEditor* poseEditor() const { return m_poseEditor; }

private:
    void onCharacterChanged();
    void refresh();
    void showJoint(int joint);
    void showChain(int joint);
    void clearFields(const QString& why);
    QLabel* addField(QFormLayout* form, const QString& label, const QString& name);

    QPointer<Session> m_session;
    std::vector<core::JointWeightStats> m_stats;
    std::vector<glm::dvec3> m_boneAxes;  // core::boneAxes(), once per character
    QLabel* m_title;
    QLabel* m_parent;
    QLabel* m_children;
    QLabel* m_worldPosition;
    QLabel* m_worldQuat;
    QLabel* m_worldEuler;
    QLabel* m_localPosition;
    QLabel* m_localQuat;
    QLabel* m_localEuler;
    QLabel* m_fromBind;
    QLabel* m_vertexCount;
    QLabel* m_maxWeight;
    internal::JointChainView* m_chain;
    internal::PoseEditor* m_poseEditor;
};

}  // namespace ui
