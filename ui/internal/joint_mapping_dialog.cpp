#include "ui/internal/joint_mapping_dialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QPushButton>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "ui/internal/format.h"
#include "ui/internal/import_loading.h"

namespace ui::internal {

namespace {

QString matchText(const core::JointPair& p) {
    switch (p.match) {
        case core::JointMatch::Exact:
            return JointMappingDialog::tr("exact name");
        case core::JointMatch::Suggested:
            return JointMappingDialog::tr("suggested (case, prefixes)");
        case core::JointMatch::None:
            break;
    }
    return JointMappingDialog::tr("none: keeps its bind offset");
}

QTableWidgetItem* readOnlyItem(const QString& text) {
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

}  // namespace

JointMappingDialog::JointMappingDialog(const MappingQuestion& question, QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("jointMappingDialog"));
    setWindowTitle(tr("Apply %1 to %2?").arg(question.file, question.character));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(createSummary(question));

    m_unmatchedOnly = new QCheckBox(tr("Show only joints without a match"), this);
    m_unmatchedOnly->setObjectName(QStringLiteral("unmatchedOnlyCheck"));
    connect(m_unmatchedOnly, &QCheckBox::toggled, this, &JointMappingDialog::showUnmatchedOnly);
    layout->addWidget(m_unmatchedOnly);

    m_table = new QTableWidget(this);
    m_table->setObjectName(QStringLiteral("mappingTable"));
    fillTable(question.mapping);
    layout->addWidget(m_table, 3);

    const int unused = int(question.mapping.unmatchedSource.size());
    layout->addWidget(
        new QLabel(tr("Joints of %1 that drive nothing (%2):")
                       .arg(question.file, countOf(unused, tr("joint"), tr("joints"))),
                   this));
    m_unused = new QListWidget(this);
    m_unused->setObjectName(QStringLiteral("unusedSourceList"));
    fillUnused(question);
    layout->addWidget(m_unused, 1);

    auto* buttons = new QDialogButtonBox(this);
    m_apply = buttons->addButton(tr("Apply"), QDialogButtonBox::AcceptRole);
    m_apply->setObjectName(QStringLiteral("applyButton"));
    m_cancel = buttons->addButton(QDialogButtonBox::Cancel);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    // Enter must not apply a doubtful mapping by accident.
    m_apply->setAutoDefault(false);
    m_cancel->setDefault(true);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(560, 520);
}

QWidget* JointMappingDialog::createSummary(const MappingQuestion& q) {
    const core::JointMapping& m = q.mapping;
    const bool animated = m.animatedCount > 0;
    const int matched = animated ? m.matchedAnimatedCount : m.matchedCount;
    const int total = animated ? m.animatedCount : int(m.pairs.size());
    auto* label = new QLabel(this);
    label->setObjectName(QStringLiteral("mappingSummary"));
    label->setWordWrap(true);
    label->setTextFormat(Qt::RichText);
    label->setText(
        tr("<p>Only <b>%1 of the %2 %3joints</b> of %4 (%5%) have a joint of %6 to follow. "
           "%7 matched by exact name, %8 by the suggestion rule.</p>"
           "<p>Joints without a match keep their bind pose offset to their parent, so the motion "
           "may "
           "look wrong. Apply anyway?</p><p><small>Suggestion rule: %9.</small></p>")
            .arg(matched)
            .arg(total)
            .arg(animated ? tr("animated ") : QString())
            .arg(q.character.toHtmlEscaped())
            .arg(int(m.matchedFraction * 100.0 + 0.5))
            .arg(q.file.toHtmlEscaped())
            .arg(m.exactCount)
            .arg(m.matchedCount - m.exactCount)
            .arg(QString::fromLatin1(core::suggestionRuleText()).toHtmlEscaped()));
    return label;
}

void JointMappingDialog::fillTable(const core::JointMapping& mapping) {
    m_table->setColumnCount(ColumnCount);
    m_table->setHorizontalHeaderLabels(
        {tr("Character joint"), tr("Follows (file joint)"), tr("Match")});
    m_table->setRowCount(int(mapping.pairs.size()));
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    const QColor dim = palette().color(QPalette::Disabled, QPalette::Text);
    for (int row = 0; row < int(mapping.pairs.size()); ++row) {
        const core::JointPair& p = mapping.pairs[size_t(row)];
        QTableWidgetItem* items[ColumnCount] = {
            readOnlyItem(QString::fromStdString(p.characterName)),
            readOnlyItem(p.sourceJoint >= 0 ? QString::fromStdString(p.sourceName)
                                            : QStringLiteral("—")),
            readOnlyItem(matchText(p))};
        for (int c = 0; c < ColumnCount; ++c) {
            // Joints no vertex weighs do not count towards the fraction: shown dimmed.
            if (!p.animated) {
                items[c]->setForeground(dim);
                items[c]->setToolTip(
                    tr("No vertex weighs this joint (not counted in the fraction)."));
            }
            m_table->setItem(row, c, items[c]);
        }
    }
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
}

void JointMappingDialog::fillUnused(const MappingQuestion& q) {
    const auto& unused = q.mapping.unmatchedSource;
    m_unused->setToolTip(tr("Joints of %1 that no joint of %2 follows").arg(q.file, q.character));
    if (unused.empty()) m_unused->addItem(tr("(every joint of %1 drives a joint)").arg(q.file));
    for (const std::string& name : unused) m_unused->addItem(QString::fromStdString(name));
}

void JointMappingDialog::showUnmatchedOnly(bool only) {
    for (int row = 0; row < m_table->rowCount(); ++row)
        m_table->setRowHidden(
            row, only && m_table->item(row, SourceColumn)->text() != QStringLiteral("—"));
}

// --- Asking from a load worker -------------------------------------------------------------

namespace {

// The answer, shared by the waiting worker and the GUI thread. `dialog` is touched on the
// GUI thread only.
struct PendingAnswer {
    std::mutex mutex;
    std::condition_variable answered;
    bool done = false;
    bool apply = false;
    QPointer<JointMappingDialog> dialog;

    void give(bool yes) {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            if (done) return;  // the first answer counts (finished, then destroyed)
            done = true;
            apply = yes;
        }
        answered.notify_all();
    }
};

// On the GUI thread: opens the dialog, not blocking; the answer comes with finished().
void openDialog(const std::shared_ptr<PendingAnswer>& pending, const MappingQuestion& question) {
    auto* dialog = new JointMappingDialog(question, QApplication::activeWindow());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    pending->dialog = dialog;
    QObject::connect(dialog, &QDialog::finished,
                     [pending](int result) { pending->give(result == QDialog::Accepted); });
    QObject::connect(dialog, &QObject::destroyed, [pending] { pending->give(false); });
    dialog->open();
}

}  // namespace

bool confirmMapping(const MappingQuestion& question, LoadControl* control) {
    QCoreApplication* app = QCoreApplication::instance();
    if (!qobject_cast<QApplication*>(app)) return false;
    if (QThread::currentThread() == app->thread()) {
        JointMappingDialog dialog(question, QApplication::activeWindow());
        return dialog.exec() == QDialog::Accepted;
    }
    auto pending = std::make_shared<PendingAnswer>();
    QMetaObject::invokeMethod(
        app, [pending, question] { openDialog(pending, question); }, Qt::QueuedConnection);
    std::unique_lock<std::mutex> lock(pending->mutex);
    while (!pending->done) {
        // Polled: the Session's cancel (and its destructor) only set the flag.
        if (control && control->cancel.load()) {
            lock.unlock();
            QMetaObject::invokeMethod(
                app,
                [pending] {
                    if (pending->dialog) pending->dialog->reject();
                },
                Qt::QueuedConnection);
            return false;
        }
        pending->answered.wait_for(lock, std::chrono::milliseconds(50));
    }
    return pending->apply;
}

}  // namespace ui::internal
