#pragma once
// The question a load asks before it applies an animation file (BVH, a lone .md5anim) whose
// joint names match fewer than half of the character's animated joints
// (core::JointMapping::needsConfirmation): a dialog showing which character joint follows
// which joint of the file and how the two were matched (exact name, or the suggestion rule:
// case and prefixes ignored), the joints left without a match and the file's joints that
// drive nothing, with Apply and Cancel. Cancel adds nothing.
//
// Object names for tests and style sheets: "jointMappingDialog", "mappingSummary",
// "mappingTable", "unmatchedOnlyCheck", "unusedSourceList", "applyButton", "cancelButton".

#include <QDialog>
#include <QString>

#include "core/joint_mapping.h"

class QCheckBox;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace ui::internal {

struct LoadControl;

// What the user is asked about.
struct MappingQuestion {
    QString file;       // the animation file's name
    QString character;  // the character's name
    core::JointMapping mapping;
};

class JointMappingDialog : public QDialog {
    Q_OBJECT
public:
    enum Column { CharacterColumn, SourceColumn, MatchColumn, ColumnCount };

    explicit JointMappingDialog(const MappingQuestion& question, QWidget* parent = nullptr);

    QTableWidget* table() const { return m_table; }
    QListWidget* unusedSourceList() const { return m_unused; }
    QCheckBox* unmatchedOnlyCheck() const { return m_unmatchedOnly; }
    QPushButton* applyButton() const { return m_apply; }
    QPushButton* cancelButton() const { return m_cancel; }

private:
    QWidget* createSummary(const MappingQuestion& question);
    void fillTable(const core::JointMapping& mapping);
    void fillUnused(const MappingQuestion& question);
    void showUnmatchedOnly(bool only);

    QTableWidget* m_table = nullptr;
    QListWidget* m_unused = nullptr;
    QCheckBox* m_unmatchedOnly = nullptr;
    QPushButton* m_apply = nullptr;
    QPushButton* m_cancel = nullptr;
};

// Asks `question` and returns true when the user chose Apply. Meant for load workers: from
// another thread it opens the dialog window-modal over the active window on the GUI thread
// and waits for the answer, or until control->cancel is set (control may be null), which
// closes the dialog and returns false. On the GUI thread itself the dialog runs modally
// (exec). Without a QApplication (command-line tools, GUI-less tests) nobody can answer:
// false at once.
bool confirmMapping(const MappingQuestion& question, LoadControl* control);

}  // namespace ui::internal
