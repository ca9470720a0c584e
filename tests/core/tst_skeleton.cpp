// buildSkeleton / flatSkeleton: validity rules first, then the derived tables
// (children, roots, parents-first order, depth), then edge cases (deep chains, limits).

#include <QtTest>

#include "core/skeleton.h"

using namespace core;

Q_DECLARE_METATYPE(core::RawSkeleton)

class TestSkeleton : public QObject {
    Q_OBJECT
private slots:
    void rejectsInvalid_data();
    void rejectsInvalid();
    void buildsTables();
    void flatSkeletonIsRoots();
    void toRawRoundTrips();
    void deepChainNeedsNoRecursion();
    void tooManyJoints();
};

void TestSkeleton::rejectsInvalid_data() {
    QTest::addColumn<RawSkeleton>("raw");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no-joint") << RawSkeleton{} << "sk:no-joint: skeleton has no joint";
    QTest::newRow("size-mismatch") << RawSkeleton{{"a", "b"}, {-1}} << "2 names but 1 parents";
    QTest::newRow("empty-name") << RawSkeleton{{"a", ""}, {-1, 0}}
                                << "joint 1 '': a name must be non-empty";
    QTest::newRow("name-with-space")
        << RawSkeleton{{"a", "left arm"}, {-1, 0}} << "joint 1 'left arm': a name";
    QTest::newRow("name-with-hash") << RawSkeleton{{"a#1"}, {-1}} << "joint 0 'a#1': a name";
    QTest::newRow("duplicate-name")
        << RawSkeleton{{"a", "b", "a"}, {-1, 0, 0}} << "joint 2 'a': duplicate name (also joint 0)";
    QTest::newRow("parent-too-large")
        << RawSkeleton{{"a", "b"}, {-1, 2}} << "joint 1 'b': parent 2 outside -1..1";
    QTest::newRow("parent-below-minus-one")
        << RawSkeleton{{"a"}, {-2}} << "joint 0 'a': parent -2 outside";
    QTest::newRow("self-parent") << RawSkeleton{{"a", "b"}, {-1, 1}}
                                 << "joint 'b' (1) is in a parent cycle: b -> b";
    QTest::newRow("cycle") << RawSkeleton{{"r", "a", "b"}, {-1, 2, 1}}
                           << "joint 'a' (1) is in a parent cycle: a -> b -> a";
}

void TestSkeleton::rejectsInvalid() {
    QFETCH(RawSkeleton, raw);
    QFETCH(QString, expected);
    Report report;
    QVERIFY(!buildSkeleton(raw, report, "sk:" + std::string(QTest::currentDataTag())));
    QVERIFY(report.hasErrors());
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

void TestSkeleton::buildsTables() {
    //      0 hips
    //     / \            joint 4 (spine2) is listed before its parent 1 (spine):
    //  1 spine  2 legL   the order must still put parents first.
    //   |
    //  4 spine2 -- 3 head
    RawSkeleton raw{{"hips", "spine", "legL", "head", "spine2", "prop"}, {-1, 0, 0, 4, 1, -1}};
    Report report;
    const std::optional<Skeleton> s = buildSkeleton(raw, report);
    QVERIFY2(s, report.text().c_str());
    QVERIFY(report.items().empty());
    QCOMPARE(s->jointCount(), 6);
    QVERIFY(!s->isFlat());
    QCOMPARE(std::vector<int>(s->roots().begin(), s->roots().end()), (std::vector<int>{0, 5}));
    QCOMPARE(std::vector<int>(s->children(0).begin(), s->children(0).end()),
             (std::vector<int>{1, 2}));
    QCOMPARE(s->children(3).size(), size_t(0));
    const std::vector<int> order(s->topologicalOrder().begin(), s->topologicalOrder().end());
    QCOMPARE(order, (std::vector<int>{0, 1, 4, 3, 2, 5}));
    QCOMPARE(s->depth(3), 3);
    QCOMPARE(s->depth(5), 0);
    QCOMPARE(s->findJoint("head"), 3);
    QCOMPARE(s->findJoint("tail"), -1);
    QCOMPARE(s->name(4), std::string("spine2"));
    QCOMPARE(s->parent(4), 1);
}

void TestSkeleton::flatSkeletonIsRoots() {
    const Skeleton s = flatSkeleton(3);
    QVERIFY(s.isFlat());
    QCOMPARE(s.jointCount(), 3);
    QCOMPARE(s.name(2), std::string("joint_2"));
    QCOMPARE(s.roots().size(), size_t(3));
    QCOMPARE(s.topologicalOrder().size(), size_t(3));
    QCOMPARE(s.children(1).size(), size_t(0));
    QCOMPARE(s.parent(0), -1);
    // A flat skeleton's raw form builds into an equal (non-flat) skeleton.
    Report report;
    QVERIFY(buildSkeleton(s.toRaw(), report));
}

void TestSkeleton::toRawRoundTrips() {
    const RawSkeleton raw{{"a", "b", "c"}, {2, -1, 1}};
    Report report;
    const std::optional<Skeleton> s = buildSkeleton(raw, report);
    QVERIFY(s);
    const RawSkeleton back = s->toRaw();
    QCOMPARE(back.names, raw.names);
    QCOMPARE(back.parents, raw.parents);
}

void TestSkeleton::deepChainNeedsNoRecursion() {
    RawSkeleton raw;
    for (int i = 0; i < kMaxJoints; ++i) {
        raw.names.push_back("j" + std::to_string(i));
        raw.parents.push_back(i - 1);
    }
    Report report;
    const std::optional<Skeleton> s = buildSkeleton(raw, report);
    QVERIFY(s);
    QCOMPARE(s->topologicalOrder().back(), kMaxJoints - 1);
    raw.parents[0] = kMaxJoints - 1;  // one long cycle, no root
    QVERIFY(!buildSkeleton(raw, report));
    QVERIFY(QString::fromStdString(report.text()).contains("parent cycle"));
}

void TestSkeleton::tooManyJoints() {
    RawSkeleton raw;
    for (int i = 0; i <= kMaxJoints; ++i) {
        raw.names.push_back("j" + std::to_string(i));
        raw.parents.push_back(-1);
    }
    Report report;
    QVERIFY(!buildSkeleton(raw, report));
    QVERIFY(QString::fromStdString(report.text()).contains("more than 65535"));
}

QTEST_APPLESS_MAIN(TestSkeleton)
#include "tst_skeleton.moc"
