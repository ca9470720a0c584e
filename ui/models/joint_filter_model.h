#pragma once
// Filters a JointTreeModel by a text typed in the skeleton dock: a joint matches when its
// name contains the text (case-insensitive) or the text is its index ("12" or "#12").
// Ancestors of a match stay visible so the hierarchy reads correctly.

#include <QSortFilterProxyModel>

namespace ui {

class JointFilterModel : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit JointFilterModel(QObject* parent = nullptr);

    void setFilterText(const QString& text);
    QString filterText() const { return m_text; }
    // Whether `joint` itself matches the current text (true for an empty text).
    bool jointMatches(int joint, const QString& name) const;

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    QString m_text;
    int m_index = -1;  // the text read as a joint index, or -1
};

}  // namespace ui
