#pragma once
// The influences of a core::VertexDerivation as a table, one row per influence with a
// non-zero weight: joint (name and index), weight, the vertex in the joint's bind frame
// (local xyz) and what the influence contributes under the derivation's method: a position
// term for rigid and linear blend skinning (ContributionColumn; DualColumn and SignColumn
// stay empty), for dual quaternion skinning the signed, weighted dual quaternion s w q, its
// real part in ContributionColumn and its dual part in DualColumn (x y z w, a component a
// line: narrow columns), with SignColumn saying where antipodality flipped it.

#include <QAbstractTableModel>
#include <memory>

#include "core/analysis/vertex_derivation.h"
#include "core/character.h"

namespace ui {

class VertexDerivationModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        JointColumn,
        WeightColumn,
        LocalColumn,
        ContributionColumn,
        DualColumn,
        SignColumn,
        ColumnCount
    };
    enum Role {
        JointRole = Qt::UserRole + 1,  // the influence's joint index (int)
        FlippedRole,                   // DualQuaternion: antipodality flipped it (bool)
    };

    explicit VertexDerivationModel(QObject* parent = nullptr);

    // Shows `derivation` of `character` (nullptr: empty).
    void setDerivation(std::shared_ptr<const core::Character> character,
                       const core::VertexDerivation& derivation);
    void clear();
    const core::VertexDerivation& derivation() const { return m_derivation; }
    // Whether `column` carries anything for the shown method (DualColumn and SignColumn only
    // for dual quaternion skinning).
    bool isColumnUsed(int column) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QVariant display(const core::InfluenceTerm& term, int column) const;

    std::shared_ptr<const core::Character> m_character;
    core::VertexDerivation m_derivation;
};

}  // namespace ui
