// skinspect-cli's help, end to end: COMMAND --help / -h for every command, --version, "did
// you mean" for mistyped commands and options, the file formats in the top-level help,
// aligned tables, and the warning of `skin --time` when there is no clip to sample.

#include <QtTest>

#include <QTemporaryDir>

#include "cli_runner.h"
#include "test_config.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

// True when `help` lists `option` in its option list: a line that starts (after the
// indentation) with the option's name, followed by a space, a comma or the line's end.
bool listsOption(const QString& help, const QString& option) {
    const QRegularExpression line("\\n[ \\t]+" + QRegularExpression::escape(option) +
                                  "(?=[ ,\\n])");
    return help.contains(line);
}

// Where each whitespace-separated field of `line` starts and ends (end one past the last
// character).
struct Field {
    qsizetype start = 0, end = 0;
};

QList<Field> fieldsOf(const QString& line) {
    QList<Field> fields;
    for (const QRegularExpressionMatch& m : QRegularExpression("\\S+").globalMatch(line))
        fields.append({m.capturedStart(), m.capturedEnd()});
    return fields;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestCliHelp : public QObject {
    Q_OBJECT
private slots:
    void commandHelpListsItsOptions_data();
    void commandHelpListsItsOptions();
    void helpWinsOverOtherArguments();
    void helpCommandShowsACommandsHelp();
    void versionIsTheProjectVersion();
    void mistypedCommandSuggestsTheClosest_data();
    void mistypedCommandSuggestsTheClosest();
    void mistypedOptionSuggestsTheClosest_data();
    void mistypedOptionSuggestsTheClosest();
    void valuedOptionWithoutItsValue();
    void topLevelHelpListsCommandsAndFormats();
    void backendsTableIsAligned();
    void benchTableIsAligned();
    void skinTimeWithoutClipWarnsOfTheBindPose();
};

void TestCliHelp::commandHelpListsItsOptions_data() {
    QTest::addColumn<QString>("command");
    QTest::addColumn<QStringList>("options");  // a few it takes
    QTest::addColumn<QString>("foreign");      // one it does not take
    QTest::newRow("info") << "info"
                          << QStringList{"--joint", "--anim", "--time", "--dqs", "--interp"}
                          << "--blend";
    QTest::newRow("check") << "check"
                           << QStringList{"--json", "--anim", "--clip", "--backend",
                                          "--allow-partial"}
                           << "--out";
    QTest::newRow("skin") << "skin"
                          << QStringList{"--mesh",   "--out",     "--time", "--blend-weight",
                                         "--interp", "--nearest", "--once"}
                          << "--mode";
    QTest::newRow("convert") << "convert" << QStringList{"--rate"} << "--mesh";
    QTest::newRow("compare") << "compare"
                             << QStringList{"--mesh",    "--a",    "--b",         "--a-space",
                                            "--b-space", "--scan", "--threshold", "--json"}
                             << "--out";
    QTest::newRow("backends") << "backends" << QStringList{"-h,--help"} << "--mesh";
    QTest::newRow("bench") << "bench"
                           << QStringList{"--vertices",   "--backends", "--threads",  "--simd",
                                          "--influences", "--csv",      "--bandwidth"}
                           << "--out";
#if SKIN_HAVE_RENDER
    QTest::newRow("render") << "render"
                            << QStringList{"--mesh",    "--mode",    "--size",  "--select",
                                           "--texture", "--samples", "--frame", "--out"}
                            << "--scan";
#endif
}

// Every command prints its own usage and options for --help and -h, on stdout, exit 0.
void TestCliHelp::commandHelpListsItsOptions() {
    QFETCH(QString, command);
    QFETCH(QStringList, options);
    QFETCH(QString, foreign);
    for (const char* flag : {"--help", "-h"}) {
        const Result r = runCli({command, flag});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QVERIFY2(r.out.contains("usage: skinspect-cli " + command), qPrintable(r.out));
        for (const QString& option : options)
            QVERIFY2(listsOption(r.out, option), qPrintable(option + " not listed in:\n" + r.out));
        QVERIFY2(!listsOption(r.out, foreign), qPrintable(foreign + " listed in:\n" + r.out));
    }
}

// --help anywhere on the line shows the help, even beside arguments that would fail.
void TestCliHelp::helpWinsOverOtherArguments() {
    const Result r = runCli({"skin", "--mesh", "none.basemesh", "--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(listsOption(r.out, "--blend"), qPrintable(r.out));
}

void TestCliHelp::helpCommandShowsACommandsHelp() {
    const Result viaHelp = runCli({"help", "compare"});
    QCOMPARE(viaHelp.exitCode, 0);
    QCOMPARE(viaHelp.out, runCli({"compare", "--help"}).out);
    const Result unknown = runCli({"help", "comparre"});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("did you mean 'compare'?"), qPrintable(unknown.err));
}

void TestCliHelp::versionIsTheProjectVersion() {
    const Result r = runCli({"--version"});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out, QString("skinspect-cli " SKIN_EXPECTED_VERSION "\n"));
}

void TestCliHelp::mistypedCommandSuggestsTheClosest_data() {
    QTest::addColumn<QString>("typed");
    QTest::addColumn<QString>("message");
    QTest::newRow("one-letter-missing") << "chek"
                                        << "unknown command 'chek'; did you mean 'check'?";
    QTest::newRow("two-swapped") << "ifno"
                                 << "unknown command 'ifno'; did you mean 'info'?";
    QTest::newRow("prefix") << "comp"
                            << "unknown command 'comp'; did you mean 'compare'?";
    QTest::newRow("backend-singular") << "backend"
                                      << "unknown command 'backend'; did you mean 'backends'?";
}

void TestCliHelp::mistypedCommandSuggestsTheClosest() {
    QFETCH(QString, typed);
    QFETCH(QString, message);
    const Result r = runCli({typed, data("arm.basemesh")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
}

void TestCliHelp::mistypedOptionSuggestsTheClosest_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("info-jont") << QStringList{"info", "--jont", "x", data("arm.basemesh")}
                               << "unknown option --jont; did you mean '--joint'?";
    QTest::newRow("skin-transposed")
        << QStringList{"skin",  "--mesh", data("arm.basemesh"), "--blend-wieght", "1",
                       "--out", "x.obj"}
        << "unknown option --blend-wieght; did you mean '--blend-weight'?";
    QTest::newRow("compare-prefix") << QStringList{"compare", "--thresh", "1"}
                                    << "unknown option --thresh; did you mean '--threshold'?";
    QTest::newRow("top-level") << QStringList{"--verison"}
                               << "unknown option --verison; did you mean '--version'?";
}

void TestCliHelp::mistypedOptionSuggestsTheClosest() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    // Nothing close: no suggestion.
    const Result far = runCli({"check", "--frobnicate", data("arm.basemesh")});
    QCOMPARE(far.exitCode, 2);
    QVERIFY2(far.err.contains("unknown option --frobnicate") && !far.err.contains("did you mean"),
             qPrintable(far.err));
}

// A valued option last on the line, with nothing after it: named, with what it takes.
void TestCliHelp::valuedOptionWithoutItsValue() {
    const Result r = runCli({"skin", "--mesh", data("arm.basemesh"), "--out", "x.obj", "--time"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("option --time needs a value (T)"), qPrintable(r.err));
}

// Every command is listed, and the formats FILE may be: the seed ones, and Assimp's when
// built with import/ (glTF 2.0, FBX, COLLADA, BVH, DirectX .x, MD5 are among them).
void TestCliHelp::topLevelHelpListsCommandsAndFormats() {
    const Result r = runCli({"--help"});
    QCOMPARE(r.exitCode, 0);
    QStringList commands{"info", "check", "skin", "convert", "compare", "backends", "bench"};
#if SKIN_HAVE_RENDER
    commands << "render";
#endif
    for (const QString& command : commands)
        QVERIFY2(r.out.contains(QRegularExpression("\\n  " + command + "\\b")),
                 qPrintable(command + " not in:\n" + r.out));
    QVERIFY(r.out.contains("COMMAND --help"));
    for (const char* seed : {".basemesh", ".skeleton", ".animation"})
        QVERIFY2(r.out.contains(seed), qPrintable(r.out));
    const QStringList imported{".gltf", ".glb", ".fbx", ".dae", ".bvh", ".x", ".md5mesh"};
#if SKIN_HAVE_IMPORT
    for (const QString& ext : imported)
        QVERIFY2(r.out.contains(QRegularExpression(QRegularExpression::escape(ext) + "\\b")),
                 qPrintable(ext + " not in:\n" + r.out));
    QVERIFY(r.out.contains("glTF 2.0") && r.out.contains("COLLADA") && r.out.contains("FBX"));
#else
    QVERIFY2(!r.out.contains(".fbx"), qPrintable(r.out));
#endif
    // Without a command: the same text, on stderr, exit 2.
    const Result none = runCli({});
    QCOMPARE(none.exitCode, 2);
    QCOMPARE(none.err, r.out);
}

// Each column starts at the same place on every line, whatever the names' lengths
// (cpu-lbs-seed-scalar is longer than the others).
void TestCliHelp::backendsTableIsAligned() {
    const Result r = runCli({"backends"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    QVERIFY2(lines.size() >= 6, qPrintable(r.out));
    QVERIFY2(r.out.contains("\ncpu-lbs-seed-scalar "), qPrintable(r.out));
    const QList<Field> first = fieldsOf(lines.front());
    QVERIFY(first.size() >= 4);
    for (const QString& line : lines) {
        const QList<Field> fields = fieldsOf(line);
        QVERIFY2(fields.size() >= 4, qPrintable(line));
        for (int column = 1; column < 4; ++column)  // name, device, method, description
            QVERIFY2(fields[column].start == first[column].start, qPrintable(r.out));
    }
}

// The header's labels sit over their columns: left-aligned ones start together, numbers end
// together.
void TestCliHelp::benchTableIsAligned() {
    const Result r =
        runCli({"bench", "--mesh", data("arm.basemesh"), "--anim", data("arm_bend.animation"),
                "--frames", "1", "--runs", "1", "--warmup", "0", "--bandwidth", "10", "--vertices",
                "200,12k", "--backends", "cpu-rigid,cpu-lbs-seed-scalar"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.split('\n');
    const qsizetype at = lines.indexOf(QRegularExpression("^backend +SIMD .*"));
    QVERIFY2(at >= 0, qPrintable(r.out));
    // backend SIMD vertices threads ms/frame median [min-max] Mvert/s x baseline % bound
    const QList<Field> header = fieldsOf(lines[at]);
    QCOMPARE(header.size(), 12);
    int rows = 0;
    for (qsizetype i = at + 1; i < lines.size() && !lines[i].isEmpty(); ++i, ++rows) {
        // backend SIMD vertices threads ms [min-max] rate ratio bound
        const QList<Field> f = fieldsOf(lines[i]);
        QCOMPARE(f.size(), 9);
        QCOMPARE(f[1].start, header[1].start);  // SIMD
        QCOMPARE(f[2].end, header[2].end);      // vertices
        QCOMPARE(f[3].end, header[3].end);      // threads
        QCOMPARE(f[4].start, header[4].start);  // ms/frame median [min-max]
        QCOMPARE(f[6].end, header[7].end);      // Mvert/s
        QCOMPARE(f[7].end, header[9].end);      // x baseline
        QCOMPARE(f[8].end, header[11].end);     // % bound
    }
    QCOMPARE(rows, 6);  // 2 backends and the baseline, at 2 sizes
}

// Without a clip (no --anim, and the arm has none of its own) --time has nothing to sample:
// skin says so and writes the bind pose, exit 0 as before.
void TestCliHelp::skinTimeWithoutClipWarnsOfTheBindPose() {
    QTemporaryDir dir;
    const QString atTime = dir.filePath("t.obj"), bind = dir.filePath("bind.obj");
    const Result r =
        runCli({"skin", "--mesh", data("arm.basemesh"), "--time", "1", "--out", atTime});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("warning: --time 1") && r.err.contains("bind pose"), qPrintable(r.err));
    QCOMPARE(runCli({"skin", "--mesh", data("arm.basemesh"), "--out", bind}).exitCode, 0);
    QCOMPARE(readAll(atTime), readAll(bind));
    // With a clip the time is used: no warning.
    const Result animated = runCli({"skin", "--mesh", data("arm.basemesh"), "--anim",
                                    data("arm_bend.animation"), "--time", "0.2", "--out", atTime});
    QCOMPARE(animated.exitCode, 0);
    QVERIFY2(animated.err.isEmpty(), qPrintable(animated.err));
}

QTEST_GUILESS_MAIN(TestCliHelp)
#include "tst_cli_help.moc"
