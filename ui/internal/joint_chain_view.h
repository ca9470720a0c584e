#pragma once
// The Joint Inspector's chain section: the joint's twist about its bone axis relative to
// the bind pose (core::twistDegrees), then its matrix chain (core::jointChain): the local
// TRS, the parent's world matrix, the world matrix, the inverse bind matrix, the skinning
// matrix world * inverse(bind), its determinant and the world scale, and for dual
// quaternion skinning the skinning transform's unit dual quaternion. A joint with scale
// other than 1, shear or a negative determinant gets its warnings in a coloured banner
// above the matrices. "Copy" puts core::formatJointChain()'s text on the clipboard.
//
// Matrices are shown as 4 rows of 4 numbers (4 decimals, monospace, to fit a narrow dock);
// the copied text has core's 6. Quaternions are shown x y z w like the rest of the dock.

#include <QString>
#include <QWidget>
#include <glm/vec3.hpp>

#include "core/analysis/joint_chain.h"
#include "core/character.h"

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace ui::internal {

class JointChainView : public QWidget {
    Q_OBJECT
public:
    explicit JointChainView(QWidget* parent = nullptr);

    // Shows `chain` of `character` with its twist angle (degrees, about `axis`, the bone
    // axis in the joint's bind frame), the dual quaternion when `withDualQuaternion`, and
    // `note` (empty: none) under the twist.
    void showChain(const core::Character& character, const core::JointChain& chain,
                   double twistDegrees, const glm::dvec3& axis, bool withDualQuaternion,
                   const QString& note);
    // Empties every part and disables Copy.
    void clear();

    // What Copy puts on the clipboard (core::formatJointChain()); empty when cleared.
    QString chainText() const { return m_text; }
    // The shown text of a part by object name: "twist", "chainNote", "chainWarnings",
    // "localTrs", "parentWorld", "world", "inverseBind", "skinning", "determinant",
    // "worldScale", "dualQuaternion". Empty for an unknown name.
    QString partText(const QString& name) const;
    // Whether the part is shown (the warnings banner and the dual quaternion come and go).
    bool isPartShown(const QString& name) const;
    QPushButton* copyButton() const { return m_copy; }

private:
    void createHeader(QVBoxLayout* layout);
    QLabel* addPart(const QString& title, const QString& name);

    QString m_text;
    QLabel* m_twist;
    QLabel* m_note;
    QLabel* m_warnings;
    QLabel* m_local = nullptr;
    QLabel* m_parentWorld = nullptr;
    QLabel* m_world = nullptr;
    QLabel* m_inverseBind = nullptr;
    QLabel* m_skinning = nullptr;
    QLabel* m_determinant = nullptr;
    QLabel* m_worldScale = nullptr;
    QLabel* m_dualQuaternion = nullptr;
    QPushButton* m_copy;
};

}  // namespace ui::internal
