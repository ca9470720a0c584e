// core::Report bounds what it keeps (core/report.h): a message made of file data or of a
// library's log is cut at kMaxMessageBytes (at a UTF-8 boundary) and kMaxMessageLines, and
// says how much was left out; short messages are kept as they are.

#include <QtTest>

#include "core/report.h"

using namespace core;

class TestReport : public QObject {
    Q_OBJECT
private slots:
    void shortMessagesAreKept();
    void hugeTokenIsCut();
    void manyLinesAreCut();
    void cutKeepsUtf8Whole();
    void fileNameIsBoundedToo();
};

void TestReport::shortMessagesAreKept() {
    Report r;
    r.error("a.basemesh", 3, "vertex 2: weight -1 is negative");
    r.warning("", 0, std::string(kMaxMessageBytes, 'x'));
    QCOMPARE(QString::fromStdString(r.firstError()),
             QString("a.basemesh:3: vertex 2: weight -1 is negative"));
    QCOMPARE(r.items()[1].message.size(), kMaxMessageBytes);
}

void TestReport::hugeTokenIsCut() {
    Report r;
    r.error("b.skeleton", 1, "joint '" + std::string(10'000'000, 'n') + "' appears twice");
    const std::string& m = r.items()[0].message;
    QVERIFY(m.size() < kMaxMessageBytes + 40);
    const std::size_t dropped = 10'000'000 + 7 + 15 - kMaxMessageBytes;
    QVERIFY2(QString::fromStdString(m).endsWith(
                 QString::fromUtf8("\u2026 (%1 more bytes)").arg(dropped)),
             m.c_str());
}

void TestReport::manyLinesAreCut() {
    std::string log;
    for (int i = 0; i < 50; ++i) log += "Assimp line " + std::to_string(i) + "\n";
    Report r;
    r.error("c.fbx", 0, log);
    const QString m = QString::fromStdString(r.items()[0].message);
    QCOMPARE(m.count('\n'), kMaxMessageLines);
    QVERIFY(m.contains("Assimp line 19") && !m.contains("Assimp line 20"));
    QVERIFY2(m.endsWith(QString::fromUtf8("\u2026 (30 more lines)")), qPrintable(m));
}

void TestReport::cutKeepsUtf8Whole() {
    // 'é' is two bytes: a cut in the middle of one would leave invalid UTF-8.
    std::string name;
    while (name.size() < 2 * kMaxMessageBytes) name += "\xc3\xa9";
    Report r;
    r.warning("", 0, "x" + name);  // odd offset: the byte limit falls inside a character
    const std::string& m = r.items()[0].message;
    const QString decoded = QString::fromUtf8(m.data(), qsizetype(m.size()));
    QCOMPARE(QByteArray(m.data(), qsizetype(m.size())),
             decoded.toUtf8());  // round trip: valid UTF-8
    QVERIFY(!decoded.contains(QChar::ReplacementCharacter));
}

void TestReport::fileNameIsBoundedToo() {
    Report r;
    r.error(std::string(5000, 'p'), 1, "bad");
    QVERIFY(r.items()[0].file.size() < kMaxMessageBytes + 40);
}

QTEST_APPLESS_MAIN(TestReport)
#include "tst_report.moc"
