// .skeleton reader and writer: bad inputs give an error with file and line and no
// skeleton; names, parents (also later ones) and bind transforms are read as written;
// write -> read is bit-exact.

#include <QtTest>

#include <fstream>
#include <sstream>

#include "core/io/skeleton_io.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

using fixtures::dataFile;

std::optional<io::SkeletonFile> readData(const QString& relative, Report& report) {
    return io::readSkeleton(dataFile(relative), relative.section('/', -1).toStdString(), report);
}

}  // namespace

class TestSkeletonIo : public QObject {
    Q_OBJECT
private slots:
    void rejectsBadInput_data();
    void rejectsBadInput();
    void rejectsNameStartingWithBom_data();
    void rejectsNameStartingWithBom();
    void normalisesBindQuaternion();
    void readsBindPose();
    void readsLaterParentsWithoutBind();
    void roundTripIsBitExact();
    void fileFunctions();
};

void TestSkeletonIo::rejectsBadInput_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");
    auto row = [](const char* name, const char* file, const char* expected) {
        QTest::newRow(name) << QString("bad/") + file << QString(expected);
    };
    row("empty", "empty.skeleton", "empty.skeleton:1: no joints");
    row("cycle", "cycle.skeleton",
        "cycle.skeleton:1: joint 'a' (0) is in a parent cycle: a -> b -> c -> a");
    row("self-parent", "self_parent.skeleton",
        "self_parent.skeleton:2: joint 'loop' (1) is in a parent cycle");
    row("parent-out-of-range", "parent_out_of_range.skeleton",
        "parent_out_of_range.skeleton:2: joint 1 'x': parent 5 outside -1..1");
    row("parent-not-integer", "parent_not_integer.skeleton",
        "parent_not_integer.skeleton:2: joint 1 'x', parent: expected an integer, got '0.0'");
    row("duplicate-name", "duplicate_name.skeleton",
        "duplicate_name.skeleton:3: joint 2 'root': duplicate name (joint 0, line 1)");
    row("mixed-bind-columns", "mixed_bind.skeleton",
        "mixed_bind.skeleton:3: joint 1 'spine': has no bind transform, unlike the first joint "
        "(line 2)");
    row("name-only", "name_only.skeleton",
        "name_only.skeleton:2: joint 1 'spine': expected 'name parent'");
    row("wrong-bind-count", "wrong_bind_count.skeleton",
        "wrong_bind_count.skeleton:4: joint 2 'head': expected 'name parent' or 'name parent px py "
        "pz "
        "qx qy qz qw', got 10 tokens");
    row("bind-nan", "bind_nan.skeleton",
        "bind_nan.skeleton:4: joint 2 'head', qx: not a finite number: 'nan'");
    row("zero-bind-quaternion", "zero_quaternion.skeleton",
        "zero_quaternion.skeleton:4: joint 2 'head': zero bind quaternion");
    row("utf16", "utf16.skeleton", "utf16.skeleton:1: UTF-16/binary text is not supported");
    // Found by fuzz/fuzz_skeleton (see rejectsNameStartingWithBom).
    row("fuzz-second-bom", "fuzz_second_bom.skeleton",
        "fuzz_second_bom.skeleton:1: joint 0 '\uFEFFhand': the name starts with U+FEFF");
    row("fuzz-bom-after-blank-lines", "fuzz_bom_after_blank_lines.skeleton",
        "fuzz_bom_after_blank_lines.skeleton:3: joint 0 '\uFEFFhand': the name starts with U+FEFF");
}

void TestSkeletonIo::rejectsBadInput() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    Report report;
    QVERIFY(!readData(file, report));
    QVERIFY(report.hasErrors());
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

// Found by fuzz/fuzz_skeleton: a U+FEFF at the start of a name (a second BOM, or one after
// blank lines) was kept in the name, and writing then reading the skeleton lost it.
void TestSkeletonIo::rejectsNameStartingWithBom_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");
    const QString message = "joint 0 '\uFEFFhand': the name starts with U+FEFF";
    QTest::newRow("second-bom") << QByteArray("\xEF\xBB\xBF\xEF\xBB\xBFhand -1\n")
                                << "bom.skeleton:1: " + message;
    QTest::newRow("bom-after-blank-lines")
        << QByteArray("\r\r\xEF\xBB\xBFhand -1\n") << "bom.skeleton:3: " + message;
}

void TestSkeletonIo::rejectsNameStartingWithBom() {
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    Report report;
    QVERIFY(!io::readSkeleton(text.toStdString(), "bom.skeleton", report));
    QVERIFY2(QString::fromStdString(report.text()).contains(expected), report.text().c_str());
    // One BOM at the start of the file is still fine.
    Report one;
    const auto s = io::readSkeleton("\xEF\xBB\xBFhand -1\n", "bom.skeleton", one);
    QVERIFY2(s, one.text().c_str());
    QCOMPARE(s->skeleton.name(0), std::string("hand"));
}

void TestSkeletonIo::normalisesBindQuaternion() {
    Report report;
    const std::optional<io::SkeletonFile> s = readData("bad/non_unit_quaternion.skeleton", report);
    QVERIFY2(s && s->bindPose, report.text().c_str());
    QVERIFY(!report.hasErrors());
    QVERIFY2(QString::fromStdString(report.text())
                 .contains("non_unit_quaternion.skeleton:4: warning: 1 non-unit bind quaternions "
                           "were normalised"),
             report.text().c_str());
    QCOMPARE(s->bindPose->orientations[2], glm::quat(1, 0, 0, 0));
}

void TestSkeletonIo::readsBindPose() {
    Report report;
    const std::optional<io::SkeletonFile> s = readData("good/four.skeleton", report);
    QVERIFY2(s && s->bindPose, report.text().c_str());
    QVERIFY(report.items().empty());
    const Skeleton& k = s->skeleton;
    QCOMPARE(k.jointCount(), 4);
    QVERIFY(!k.isFlat());
    QCOMPARE(k.name(3), std::string("arm"));
    QCOMPARE(k.parent(3), 1);
    QCOMPARE(k.findJoint("head"), 2);
    QCOMPARE(s->bindPose->positions[3], glm::vec3(0.5f, 1.5f, 0));
    // File order x y z w: "0 0 0.70710677 0.70710677" is z = w = 0.70710677.
    const glm::quat q = s->bindPose->orientations[3];
    QCOMPARE(q.z, 0.70710677f);
    QCOMPARE(q.w, 0.70710677f);
    QCOMPARE(q.x, 0.0f);
}

void TestSkeletonIo::readsLaterParentsWithoutBind() {
    Report report;
    const std::optional<io::SkeletonFile> s = readData("good/later_parent.skeleton", report);
    QVERIFY2(s, report.text().c_str());
    QVERIFY(!s->bindPose);
    QCOMPARE(s->skeleton.parent(0), 2);
    QCOMPARE(s->skeleton.roots().size(), size_t(1));
    const std::vector<int> order(s->skeleton.topologicalOrder().begin(),
                                 s->skeleton.topologicalOrder().end());
    QCOMPARE(order, (std::vector<int>{2, 0, 1}));
}

void TestSkeletonIo::roundTripIsBitExact() {
    Report report;
    std::optional<io::SkeletonFile> s = readData("good/four.skeleton", report);
    QVERIFY(s);
    s->bindPose->positions[1] = glm::vec3(0.1f, -0.0f, 1e-40f);
    s->bindPose->positions[2] = glm::vec3(3.4e38f, 1e-8f, -7.25f);
    const std::string text = io::writeSkeleton(s->skeleton, &*s->bindPose);
    const std::optional<io::SkeletonFile> back = io::readSkeleton(text, "rt.skeleton", report);
    QVERIFY2(back && back->bindPose && report.items().empty(), report.text().c_str());
    QVERIFY(std::memcmp(back->bindPose->positions.data(), s->bindPose->positions.data(),
                        4 * sizeof(glm::vec3)) == 0);
    QVERIFY(std::memcmp(back->bindPose->orientations.data(), s->bindPose->orientations.data(),
                        4 * sizeof(glm::quat)) == 0);
    QCOMPARE(io::writeSkeleton(back->skeleton, &*back->bindPose), text);
    const std::string noBind = io::writeSkeleton(s->skeleton);
    QCOMPARE(noBind, std::string("root -1\nspine 0\nhead 1\narm 1\n"));
}

void TestSkeletonIo::fileFunctions() {
    Report report;
    QVERIFY(!io::readSkeletonFile("/nonexistent/x.skeleton", report));
    QVERIFY(QString::fromStdString(report.text()).contains("/nonexistent/x.skeleton"));
    Report ok;
    std::optional<io::SkeletonFile> s = readData("good/four.skeleton", ok);
    QTemporaryDir dir;
    const std::filesystem::path path = dir.filePath("four.skeleton").toStdString();
    QVERIFY(io::writeSkeletonFile(path, s->skeleton, &*s->bindPose, ok));
    const std::optional<io::SkeletonFile> back = io::readSkeletonFile(path, ok);
    QVERIFY2(back && back->bindPose && ok.items().empty(), ok.text().c_str());
    Pose wrong(2);
    Report bad;
    QVERIFY(!io::writeSkeletonFile(path, s->skeleton, &wrong, bad));
    QVERIFY(bad.hasErrors());
}

QTEST_APPLESS_MAIN(TestSkeletonIo)
#include "tst_skeleton_io.moc"
