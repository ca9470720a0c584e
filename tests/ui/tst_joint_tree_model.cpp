// ui::JointTreeModel and its filter over the arm fixture (shoulder > elbow > wrist) and a
// flat skeleton (no .skeleton file: all roots).

#include <QAbstractItemModelTester>
#include <QtTest>

#include "core/character.h"
#include "test_config.h"
#include "ui/models/joint_filter_model.h"
#include "ui/models/joint_tree_model.h"

namespace {

std::shared_ptr<const core::Character> load(const char* file) {
    core::Report report;
    auto c = core::loadCharacter(std::string(SKIN_TEST_DATA_DIR "/") + file, report);
    if (!c) qFatal("cannot load %s: %s", file, report.text().c_str());
    return std::make_shared<const core::Character>(std::move(*c));
}

QStringList visibleNames(const QAbstractItemModel& model, const QModelIndex& parent = {}) {
    QStringList names;
    for (int row = 0; row < model.rowCount(parent); ++row) {
        const QModelIndex index = model.index(row, 0, parent);
        names << index.data().toString();
        names << visibleNames(model, index);
    }
    return names;
}

}  // namespace

class TestJointTreeModel : public QObject {
    Q_OBJECT
private slots:
    void empty();
    void hierarchy();
    void modelTester();
    void flatSkeleton();
    void filter_data();
    void filter();
    void editedJointsShowBold();
};

void TestJointTreeModel::empty() {
    ui::JointTreeModel model;
    QCOMPARE(model.rowCount(), 0);
    QVERIFY(!model.indexOfJoint(0).isValid());
    QCOMPARE(ui::JointTreeModel::jointOf({}), -1);
}

void TestJointTreeModel::hierarchy() {
    ui::JointTreeModel model;
    model.setCharacter(load("arm.basemesh"));
    QCOMPARE(model.rowCount(), 1);
    const QModelIndex shoulder = model.index(0, 0);
    QCOMPARE(shoulder.data().toString(), QStringLiteral("shoulder"));
    QCOMPARE(model.index(0, ui::JointTreeModel::IndexColumn).data().toInt(), 0);
    const QModelIndex elbow = model.index(0, 0, shoulder);
    QCOMPARE(elbow.data().toString(), QStringLiteral("elbow"));
    const QModelIndex wrist = model.index(0, 0, elbow);
    QCOMPARE(ui::JointTreeModel::jointOf(wrist), 2);
    QCOMPARE(model.parent(wrist), elbow);
    QCOMPARE(model.indexOfJoint(2), wrist);
    QVERIFY(model.flags(wrist) & Qt::ItemNeverHasChildren);
    QVERIFY(wrist.data(Qt::ToolTipRole).toString().contains(QStringLiteral("child of elbow")));
}

void TestJointTreeModel::modelTester() {
    ui::JointTreeModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setCharacter(load("arm.basemesh"));
    model.setCharacter(load("arm_flat.basemesh"));
    model.setCharacter(nullptr);
}

void TestJointTreeModel::flatSkeleton() {
    ui::JointTreeModel model;
    model.setCharacter(load("arm_flat.basemesh"));
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.rowCount(model.index(1, 0)), 0);
    QCOMPARE(model.indexOfJoint(2).row(), 2);
}

void TestJointTreeModel::filter_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QStringList>("visible");
    QTest::newRow("empty") << "" << QStringList{"shoulder", "elbow", "wrist"};
    QTest::newRow("name-keeps-ancestors") << "WRI" << QStringList{"shoulder", "elbow", "wrist"};
    QTest::newRow("middle") << "elb" << QStringList{"shoulder", "elbow"};
    QTest::newRow("index") << "#1" << QStringList{"shoulder", "elbow"};
    QTest::newRow("bare-index") << "0" << QStringList{"shoulder"};
    QTest::newRow("no-match") << "knee" << QStringList{};
}

void TestJointTreeModel::filter() {
    QFETCH(QString, text);
    QFETCH(QStringList, visible);
    ui::JointTreeModel model;
    model.setCharacter(load("arm.basemesh"));
    ui::JointFilterModel proxy;
    proxy.setSourceModel(&model);
    proxy.setFilterText(text);
    QCOMPARE(visibleNames(proxy), visible);
}

// Pose mode's marks: bold italic names and a tooltip note, one dataChanged per changed
// row; a new character clears them.
void TestJointTreeModel::editedJointsShowBold() {
    ui::JointTreeModel model;
    model.setCharacter(load("arm.basemesh"));
    const QModelIndex elbow = model.indexOfJoint(1);
    QVERIFY(!elbow.data(Qt::FontRole).isValid());
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    model.setEditedJoints({false, true});
    QCOMPARE(changed.count(), 1);
    QCOMPARE(ui::JointTreeModel::jointOf(changed.at(0).at(0).toModelIndex()), 1);
    const QFont font = elbow.data(Qt::FontRole).value<QFont>();
    QVERIFY(font.bold() && font.italic());
    QVERIFY(elbow.data(Qt::ToolTipRole).toString().contains(QLatin1String("rotated by hand")));
    QVERIFY(!model.indexOfJoint(0).data(Qt::FontRole).isValid());
    model.setEditedJoints({false, true, false});  // no change
    QCOMPARE(changed.count(), 1);
    model.setCharacter(load("arm.basemesh"));
    QVERIFY(!model.isEdited(1));
}

QTEST_GUILESS_MAIN(TestJointTreeModel)
#include "tst_joint_tree_model.moc"
