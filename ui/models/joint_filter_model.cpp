#include "ui/models/joint_filter_model.h"

#include "ui/models/joint_tree_model.h"

namespace ui {

JointFilterModel::JointFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
    setRecursiveFilteringEnabled(true);
}

void JointFilterModel::setFilterText(const QString& text) {
    const QString trimmed = text.trimmed();
    if (trimmed == m_text) return;
    m_text = trimmed;
    QString number = trimmed.startsWith('#') ? trimmed.mid(1) : trimmed;
    bool ok = false;
    const int index = number.toInt(&ok);
    m_index = ok && index >= 0 ? index : -1;
    invalidateFilter();
}

bool JointFilterModel::jointMatches(int joint, const QString& name) const {
    if (m_text.isEmpty()) return true;
    return joint == m_index || name.contains(m_text, Qt::CaseInsensitive);
}

bool JointFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const QModelIndex index =
        sourceModel()->index(sourceRow, JointTreeModel::NameColumn, sourceParent);
    return jointMatches(JointTreeModel::jointOf(index), index.data(Qt::DisplayRole).toString());
}

}  // namespace ui
