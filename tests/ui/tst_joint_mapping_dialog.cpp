// The joint mapping dialog: shown by a load (ui::Session::openAnimations) when an animation
// file matches fewer than half of the character's animated joints. Apply adds the clips,
// Cancel adds nothing and changes nothing; a well-matched file is applied without asking.
// The files are BVH figures written by the test (tests/bvh_figure.h), opened through the
// real import worker.

#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "bvh_figure.h"
#include "test_config.h"
#include "ui/internal/joint_mapping_dialog.h"
#include "ui/session.h"

namespace {

using ui::internal::JointMappingDialog;

// The mapping dialog once a load has opened it (processing events meanwhile), else null.
JointMappingDialog* waitForDialog(int timeoutMs = 30000) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* d = qobject_cast<JointMappingDialog*>(w); d && d->isVisible()) return d;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    return nullptr;
}

QStringList clipNames(const ui::Session& session) {
    QStringList names;
    for (const ui::Clip& c : session.document()->clips())
        names << QString::fromStdString(c.animation->name());
    return names;
}

}  // namespace

class TestJointMappingDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void dialogShowsTheMapping();
    void applyAddsTheClips();
    void cancelKeepsEverything();
    void wellMatchedFileIsNotAsked();

private:
    QTemporaryDir m_dir;
    QString m_figure, m_partial, m_mixamo, m_armature;
    std::unique_ptr<ui::Session> m_session;
};

void TestJointMappingDialog::initTestCase() {
#if SKIN_HAVE_IMPORT
    qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);  // not beside the test executable
#else
    QSKIP("built without import/ (Assimp not found): no BVH to apply");
#endif
    m_figure = m_dir.filePath("figure.bvh");
    m_partial = m_dir.filePath("partial.bvh");
    m_mixamo = m_dir.filePath("mixamo.bvh");
    m_armature = m_dir.filePath("armature.bvh");
    QVERIFY(bvh_figure::write(m_figure, bvh_figure::kNames));
    // Only "HIPS" (by the suggestion rule) of the figure's five named joints.
    QVERIFY(bvh_figure::write(m_partial, {"HIPS", "Tail", "Tail2", "Wing", "Wing2"}));
    QVERIFY(bvh_figure::write(m_mixamo, bvh_figure::prefixed("mixamorig:")));
    QVERIFY(bvh_figure::write(m_armature, bvh_figure::prefixed("Armature|")));
}

// Each test starts from the figure opened as the character, with its own clip.
void TestJointMappingDialog::init() {
    m_session = std::make_unique<ui::Session>();
    QSignalSpy ok(m_session->document(), &ui::Document::loadSucceeded);
    m_session->document()->openCharacter(m_figure);
    QVERIFY(m_session->document()->waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(int(m_session->document()->clips().size()), 1);
}

// The table lists every character joint with the file joint it follows and how; the filter
// leaves the unmatched ones; the file's unused joints are listed below.
void TestJointMappingDialog::dialogShowsTheMapping() {
    m_session->document()->openAnimations({m_partial});
    JointMappingDialog* dialog = waitForDialog();
    QVERIFY(dialog);
    QVERIFY(dialog->windowTitle().contains("partial.bvh"));
    QTableWidget* table = dialog->table();
    const int joints = m_session->document()->character()->skeleton.jointCount();
    QCOMPARE(table->rowCount(), joints);
    int hipsRow = -1, matchedRows = 0;
    for (int row = 0; row < table->rowCount(); ++row) {
        if (table->item(row, JointMappingDialog::CharacterColumn)->text() == "Hips") hipsRow = row;
        matchedRows +=
            table->item(row, JointMappingDialog::SourceColumn)->text() != QStringLiteral("—");
    }
    QVERIFY(hipsRow >= 0);
    QCOMPARE(table->item(hipsRow, JointMappingDialog::SourceColumn)->text(),
             QStringLiteral("HIPS"));
    QVERIFY(table->item(hipsRow, JointMappingDialog::MatchColumn)->text().startsWith("suggested"));
    QVERIFY(matchedRows >= 1 && matchedRows * 2 < joints);
    dialog->unmatchedOnlyCheck()->setChecked(true);
    QVERIFY(table->isRowHidden(hipsRow));
    int visible = 0;
    for (int row = 0; row < table->rowCount(); ++row) visible += !table->isRowHidden(row);
    QCOMPARE(visible, joints - matchedRows);
    QStringList unused;
    for (int i = 0; i < dialog->unusedSourceList()->count(); ++i)
        unused << dialog->unusedSourceList()->item(i)->text();
    QVERIFY2(unused.contains("Tail") && unused.contains("Wing2") && !unused.contains("HIPS"),
             qPrintable(unused.join(',')));
    QVERIFY(
        dialog->findChild<QLabel*>("mappingSummary")->text().contains("mixamorig:Hips -&gt; Hips"));
    QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
    QVERIFY(m_session->document()->waitForIdle());
}

void TestJointMappingDialog::applyAddsTheClips() {
    QSignalSpy ok(m_session->document(), &ui::Document::loadSucceeded);
    m_session->document()->openAnimations({m_partial});
    JointMappingDialog* dialog = waitForDialog();
    QVERIFY(dialog);
    QTest::mouseClick(dialog->applyButton(), Qt::LeftButton);
    QVERIFY(m_session->document()->waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(int(m_session->document()->clips().size()), 2);
    const ui::Clip& added = m_session->document()->clips().back();
    QCOMPARE(added.path, QFileInfo(m_partial).absoluteFilePath());
    QCOMPARE(added.animation->jointCount(),
             m_session->document()->character()->skeleton.jointCount());
}

void TestJointMappingDialog::cancelKeepsEverything() {
    const auto character = m_session->document()->character();
    const auto clip = m_session->document()->clips().front().animation;
    QSignalSpy failed(m_session->document(), &ui::Document::loadFailed);
    QSignalSpy clipsChanged(m_session.get(), &ui::Session::clipsChanged);
    m_session->document()->openAnimations({m_partial});
    JointMappingDialog* dialog = waitForDialog();
    QVERIFY(dialog);
    QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
    QVERIFY(m_session->document()->waitForIdle());
    QCOMPARE(failed.count(), 1);
    const QString message = failed.front().at(1).toString();
    QVERIFY2(message.contains("not applied: the joint mapping was not confirmed"),
             qPrintable(message));
    QCOMPARE(clipsChanged.count(), 0);
    QCOMPARE(m_session->document()->character(), character);
    QCOMPARE(int(m_session->document()->clips().size()), 1);
    QCOMPARE(m_session->document()->clips().front().animation, clip);
}

// Prefixed names match by suggestion (all of them): no question; two files of one request
// holding a clip "Motion" each, beside the "Motion" already loaded, are listed as
// "Motion (2)" and "Motion (3)".
void TestJointMappingDialog::wellMatchedFileIsNotAsked() {
    QSignalSpy ok(m_session->document(), &ui::Document::loadSucceeded);
    m_session->document()->openAnimations({m_mixamo, m_armature});
    QVERIFY(m_session->document()->waitForIdle());
    QCOMPARE(ok.count(), 1);
    QVERIFY(!waitForDialog(200));
    const QStringList names = clipNames(*m_session);
    QCOMPARE(names.size(), 3);
    QCOMPARE(names.front(), QStringLiteral("Motion"));
    QCOMPARE(names.mid(1), (QStringList{"Motion (2)", "Motion (3)"}));
}

QTEST_MAIN(TestJointMappingDialog)
#include "tst_joint_mapping_dialog.moc"
