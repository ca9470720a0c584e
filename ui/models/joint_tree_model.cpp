#include "ui/models/joint_tree_model.h"

#include <QFont>

#include "ui/internal/format.h"

namespace ui {

JointTreeModel::JointTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void JointTreeModel::setCharacter(std::shared_ptr<const core::Character> character) {
    beginResetModel();
    m_character = std::move(character);
    m_row.clear();
    m_edited.clear();
    if (const core::Skeleton* s = skeleton()) {
        m_row.assign(static_cast<size_t>(s->jointCount()), 0);
        for (int joint = -1; joint < s->jointCount(); ++joint) {
            const std::span<const int> children = childrenOf(joint);
            for (size_t row = 0; row < children.size(); ++row)
                m_row[static_cast<size_t>(children[row])] = static_cast<int>(row);
        }
    }
    endResetModel();
}

void JointTreeModel::setEditedJoints(const std::vector<bool>& edited) {
    const size_t count = m_row.size();
    std::vector<bool> next(count, false);
    for (size_t j = 0; j < std::min(count, edited.size()); ++j) next[j] = edited[j];
    if (m_edited.size() != count) m_edited.assign(count, false);
    for (size_t j = 0; j < count; ++j) {
        if (next[j] == m_edited[j]) continue;
        m_edited[j] = next[j];
        const int joint = static_cast<int>(j);
        emit dataChanged(indexOfJoint(joint, NameColumn), indexOfJoint(joint, IndexColumn),
                         {Qt::FontRole, Qt::ToolTipRole});
    }
}

bool JointTreeModel::isEdited(int joint) const {
    return joint >= 0 && joint < static_cast<int>(m_edited.size()) &&
           m_edited[static_cast<size_t>(joint)];
}

const core::Skeleton* JointTreeModel::skeleton() const {
    return m_character ? &m_character->skeleton : nullptr;
}

std::span<const int> JointTreeModel::childrenOf(int joint) const {
    const core::Skeleton* s = skeleton();
    if (!s) return {};
    return joint < 0 ? s->roots() : s->children(joint);
}

int JointTreeModel::jointOf(const QModelIndex& index) {
    return index.isValid() ? static_cast<int>(index.internalId()) : -1;
}

QModelIndex JointTreeModel::indexOfJoint(int joint, int column) const {
    if (joint < 0 || joint >= static_cast<int>(m_row.size())) return {};
    return createIndex(m_row[static_cast<size_t>(joint)], column, static_cast<quintptr>(joint));
}

QModelIndex JointTreeModel::index(int row, int column, const QModelIndex& parent) const {
    const std::span<const int> children = childrenOf(jointOf(parent));
    if (row < 0 || row >= static_cast<int>(children.size()) || column < 0 || column >= ColumnCount)
        return {};
    return createIndex(row, column, static_cast<quintptr>(children[static_cast<size_t>(row)]));
}

QModelIndex JointTreeModel::parent(const QModelIndex& child) const {
    const int joint = jointOf(child);
    if (joint < 0 || !skeleton()) return {};
    return indexOfJoint(skeleton()->parent(joint));
}

int JointTreeModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() && parent.column() != NameColumn) return 0;
    return static_cast<int>(childrenOf(jointOf(parent)).size());
}

int JointTreeModel::columnCount(const QModelIndex&) const {
    return ColumnCount;
}

QVariant JointTreeModel::data(const QModelIndex& index, int role) const {
    const int joint = jointOf(index);
    const core::Skeleton* s = skeleton();
    if (joint < 0 || !s) return {};
    switch (role) {
        case Qt::DisplayRole:
            if (index.column() == NameColumn) return QString::fromStdString(s->name(joint));
            return joint;
        case Qt::ToolTipRole: {
            const int parentJoint = s->parent(joint);
            const QString parentText =
                parentJoint < 0
                    ? tr("root")
                    : tr("child of %1").arg(QString::fromStdString(s->name(parentJoint)));
            const int children = static_cast<int>(s->children(joint).size());
            return tr("Joint %1 \"%2\", %3, %4%5")
                .arg(joint)
                .arg(QString::fromStdString(s->name(joint)), parentText,
                     countOf(children, tr("child joint"), tr("child joints")),
                     isEdited(joint) ? tr(", rotated by hand") : QString());
        }
        case Qt::FontRole: {
            if (!isEdited(joint)) return {};
            QFont font;
            font.setBold(true);
            font.setItalic(true);
            return font;
        }
        case Qt::TextAlignmentRole:
            if (index.column() == IndexColumn) return int(Qt::AlignRight | Qt::AlignVCenter);
            return {};
        case JointRole:
            return joint;
        default:
            return {};
    }
}

QVariant JointTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    return section == NameColumn ? tr("Joint") : tr("Index");
}

Qt::ItemFlags JointTreeModel::flags(const QModelIndex& index) const {
    const int joint = jointOf(index);
    if (joint < 0 || !skeleton()) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (skeleton()->children(joint).empty()) f |= Qt::ItemNeverHasChildren;
    return f;
}

}  // namespace ui
