#include "ui/docks/skeleton_dock.h"

#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QScopedValueRollback>
#include <QTreeView>
#include <QVBoxLayout>

#include "core/pose_edit.h"
#include "ui/internal/format.h"
#include "ui/internal/sized_widget.h"
#include "ui/models/joint_filter_model.h"
#include "ui/models/joint_tree_model.h"
#include "ui/session.h"

namespace ui {

namespace {

// Left / Right collapse and expand in the tree, as everywhere else, instead of stepping
// key frames (the window-wide shortcuts): the focused tree claims them first.
class JointTreeView : public QTreeView {
public:
    bool event(QEvent* event) override {
        if (event->type() == QEvent::ShortcutOverride) {
            const auto* key = static_cast<QKeyEvent*>(event);
            if ((key->key() == Qt::Key_Left || key->key() == Qt::Key_Right) &&
                key->modifiers() == Qt::NoModifier) {
                event->accept();
                return true;
            }
        }
        return QTreeView::event(event);
    }
};

}  // namespace

SkeletonDock::SkeletonDock(QWidget* parent)
    : QDockWidget(tr("Skeleton"), parent),
      m_model(new JointTreeModel(this)),
      m_proxy(new JointFilterModel(this)),
      m_filter(new QLineEdit),
      m_tree(new JointTreeView),
      m_summary(new QLabel) {
    setObjectName(QStringLiteral("skeletonDock"));
    m_proxy->setSourceModel(m_model);

    m_filter->setPlaceholderText(tr("Filter by name or index"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setObjectName(QStringLiteral("jointFilter"));
    m_tree->setObjectName(QStringLiteral("jointTree"));
    m_tree->setModel(m_proxy);
    m_tree->setUniformRowHeights(true);
    m_tree->setIndentation(12);  // 62 joints nest up to ten deep: keep the names readable
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setAlternatingRowColors(true);
    m_tree->header()->setStretchLastSection(false);
    m_tree->header()->setSectionResizeMode(JointTreeModel::NameColumn, QHeaderView::Stretch);
    m_tree->header()->setSectionResizeMode(JointTreeModel::IndexColumn,
                                           QHeaderView::ResizeToContents);
    m_summary->setObjectName(QStringLiteral("skeletonSummary"));

    auto* content = new SizedWidget({310, 250});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_filter);
    layout->addWidget(m_tree, 1);
    layout->addWidget(m_summary);
    setWidget(content);

    connect(m_filter, &QLineEdit::textChanged, this, &SkeletonDock::onFilterChanged);
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) { onCurrentRowChanged(current); });
    updateSummary();
}

void SkeletonDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::characterChanged, this, &SkeletonDock::onCharacterChanged);
        connect(m_session, &Session::selectedJointChanged, this,
                &SkeletonDock::onSelectedJointChanged);
        connect(m_session, &Session::poseEditsChanged, this, &SkeletonDock::onPoseEditsChanged);
    }
    onCharacterChanged();
}

void SkeletonDock::onPoseEditsChanged() {
    std::vector<bool> edited;
    if (m_session && m_session->document()->character()) {
        edited.resize(
            static_cast<size_t>(m_session->document()->character()->skeleton.jointCount()));
        for (size_t j = 0; j < edited.size(); ++j)
            edited[j] = !core::isNoEdit(m_session->jointEdit(static_cast<int>(j)));
    }
    m_model->setEditedJoints(edited);
}

void SkeletonDock::onCharacterChanged() {
    m_model->setCharacter(m_session ? m_session->document()->character() : nullptr);
    m_tree->expandAll();
    onPoseEditsChanged();
    updateSummary();
    onSelectedJointChanged(m_session ? m_session->selectedJoint() : -1);
}

void SkeletonDock::onSelectedJointChanged(int joint) {
    const QModelIndex index = m_proxy->mapFromSource(m_model->indexOfJoint(joint));
    QItemSelectionModel* selection = m_tree->selectionModel();
    if (!index.isValid()) {
        if (joint < 0) selection->clear();
        return;
    }
    if (selection->currentIndex().siblingAtColumn(0) == index && selection->isSelected(index))
        return;
    selection->setCurrentIndex(index,
                               QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_tree->scrollTo(index);
}

void SkeletonDock::onCurrentRowChanged(const QModelIndex& current) {
    if (m_filtering) return;  // rows hidden by the filter move the current row, not the user
    const int joint = JointTreeModel::jointOf(m_proxy->mapToSource(current));
    if (m_session && joint >= 0) m_session->setSelectedJoint(joint);
}

void SkeletonDock::onFilterChanged(const QString& text) {
    {
        const QScopedValueRollback filtering(m_filtering, true);
        m_proxy->setFilterText(text);
        // The selected joint may be filtered out: the tree shows no current row then, and
        // the selection itself (the Session's) stays.
        if (m_session &&
            !m_proxy->mapFromSource(m_model->indexOfJoint(m_session->selectedJoint())).isValid())
            m_tree->selectionModel()->clear();
    }
    m_tree->expandAll();
    onPoseEditsChanged();
    updateSummary();
    if (m_session) onSelectedJointChanged(m_session->selectedJoint());
}

void SkeletonDock::updateSummary() {
    const core::Skeleton* skeleton = m_model->skeleton();
    if (!skeleton) {
        m_summary->setText(tr("No character loaded"));
        return;
    }
    QString text = countOf(skeleton->jointCount(), tr("joint"), tr("joints"));
    if (skeleton->isFlat()) text += tr(" · no .skeleton file: flat list");
    if (!m_proxy->filterText().isEmpty()) {
        int matches = 0;
        for (int j = 0; j < skeleton->jointCount(); ++j)
            matches += m_proxy->jointMatches(j, QString::fromStdString(skeleton->name(j))) ? 1 : 0;
        text += QStringLiteral(" · ") + countOf(matches, tr("match"), tr("matches"));
    }
    m_summary->setText(text);
}

}  // namespace ui
