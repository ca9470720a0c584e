#pragma once
// The joint hierarchy of a core::Skeleton as a Qt item model (Tiled's LayerModel pattern):
// one row per joint under its parent, columns Name and Index. An index's internalId() is the
// joint index, so views and proxies map to joints without lookups. The model keeps the
// character alive through its shared_ptr and never changes it. Joints rotated by hand (pose
// mode) show in bold italics, with "rotated by hand" in their tooltip.

#include <QAbstractItemModel>
#include <memory>
#include <vector>

#include "core/character.h"

namespace ui {

class JointTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { NameColumn, IndexColumn, ColumnCount };
    enum Role { JointRole = Qt::UserRole + 1 };  // int joint index

    explicit JointTreeModel(QObject* parent = nullptr);

    // Resets the model to `character`'s skeleton (nullptr: empty).
    void setCharacter(std::shared_ptr<const core::Character> character);
    const core::Skeleton* skeleton() const;

    // Marks the joints pose mode rotated by hand (one flag per joint; shorter: the rest are
    // not). Emits dataChanged for the rows whose mark changed only.
    void setEditedJoints(const std::vector<bool>& edited);
    bool isEdited(int joint) const;

    // The name-column index of `joint`, invalid when out of range.
    QModelIndex indexOfJoint(int joint, int column = NameColumn) const;
    // The joint of an index of this model, -1 for an invalid one.
    static int jointOf(const QModelIndex& index);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    std::span<const int> childrenOf(int joint) const;  // -1: the roots

    std::shared_ptr<const core::Character> m_character;
    std::vector<int> m_row;      // per joint, its row under its parent (or among the roots)
    std::vector<bool> m_edited;  // per joint: rotated by hand
};

}  // namespace ui
