#pragma once
// The joint tree: the skeleton's hierarchy with names and indices, a filter box, and the
// selection synced both ways with the Session (and through it with the viewport).

#include <QDockWidget>
#include <QPointer>

class QLabel;
class QLineEdit;
class QTreeView;

namespace ui {

class JointFilterModel;
class JointTreeModel;
class Session;

class SkeletonDock : public QDockWidget {
    Q_OBJECT
public:
    explicit SkeletonDock(QWidget* parent = nullptr);

    void setSession(Session* session);
    QTreeView* treeView() const { return m_tree; }
    QLineEdit* filterEdit() const { return m_filter; }

private:
    void onCharacterChanged();
    void onPoseEditsChanged();
    void onSelectedJointChanged(int joint);
    void onCurrentRowChanged(const QModelIndex& current);
    void onFilterChanged(const QString& text);
    void updateSummary();

    QPointer<Session> m_session;
    JointTreeModel* m_model;
    JointFilterModel* m_proxy;
    QLineEdit* m_filter;
    QTreeView* m_tree;
    QLabel* m_summary;
    bool m_filtering = false;  // the filter is changing the rows
};

}  // namespace ui
