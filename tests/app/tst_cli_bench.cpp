// skinspect-cli bench end to end, on tiny sizes and frame counts: JSON fields, CSV shape,
// the table on the shipped character, thread lists, argument errors (exit 2), unknown
// backends, and GPU backends skipped (or refused when asked for) without a display.

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "cli_runner.h"
#include "test_config.h"
#include "csv_fields.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

// The arm fixture with its clip, a few frames per case: fast whatever the backend. A given
// bandwidth saves measuring it (a few hundred MB copied) in every run.
QStringList tinyBench(const QStringList& extra, bool measureBandwidth = false) {
    QStringList args{"bench", "--mesh", data("arm.basemesh"), "--anim", data("arm_bend.animation"),
                     "--frames", "2", "--runs", "1", "--warmup", "1"};
    if (!measureBandwidth) args << "--bandwidth" << "10";
    return args + extra;
}


QJsonObject parseJson(const Result& r) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError) qWarning("not JSON: %s\n%s", qPrintable(error.errorString()), qPrintable(r.out));
    return doc.object();
}

// The results of backend `name`.
QList<QJsonObject> resultsOf(const QJsonObject& root, const QString& name) {
    QList<QJsonObject> out;
    for (const QJsonValue& v : root["results"].toArray())
        if (v.toObject()["backend"].toString() == name) out.append(v.toObject());
    return out;
}

#if SKIN_HAVE_RENDER
// The environment of a run with no display, where no OpenGL context can be made.
QProcessEnvironment withoutDisplay() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) env.remove(name);
    return env;
}
#endif

}  // namespace

class TestCliBench : public QObject {
    Q_OBJECT
private slots:
    void jsonHasMachineConfigAndResults();
    void csvHasHeaderAndRows();
    void tableOnTheShippedCharacter();
    void threadListRunsOncePerCount();
    void badArguments_data();
    void badArguments();
    void unknownBackendIsNamed();
#if SKIN_HAVE_RENDER
    void gpuSkippedWithoutDisplay();
    void gpuRequestedWithoutDisplayFails();
    void gpuRunsWithDisplay();
#endif
};

void TestCliBench::jsonHasMachineConfigAndResults() {
    const Result r = runCli(tinyBench({"--vertices", "500,1k", "--backends", "cpu-lbs-seed", "--positions-only", "--json"}, true));
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    const QJsonObject machine = root["machine"].toObject();
    QVERIFY(!machine["cpuModel"].toString().isEmpty());
    QVERIFY(machine["hardwareThreads"].toInt() >= 1);
    QVERIFY(machine["copyBytesPerSecond"].toDouble() > 0);
    const QJsonObject character = root["character"].toObject();
    QCOMPARE(character["name"].toString(), QString("arm"));
    QCOMPARE(character["vertices"].toInt(), 106);
    QCOMPARE(character["clip"].toString(), QString("arm_bend"));
    QCOMPARE(root["config"].toObject()["frames"].toInt(), 2);
    QCOMPARE(root["baseline"].toString(), QString("cpu-lbs-glm-scalar"));

    const QList<QJsonObject> seed = resultsOf(root, "cpu-lbs-seed");
    QCOMPARE(seed.size(), 2);
    QCOMPARE(seed[0]["vertices"].toInt(), 500);
    QCOMPARE(seed[1]["vertices"].toInt(), 1000);
    for (const QJsonObject& result : seed) {
        QCOMPARE(result["error"].toString(), QString());
        QCOMPARE(result["device"].toString(), QString("cpu"));
        QCOMPARE(result["normals"].toBool(), false);
        QCOMPARE(result["runs"].toInt(), 1);
        QCOMPARE(result["threads"].toInt(), 1);
        QVERIFY(!result["simdTarget"].toString().isEmpty());
        QVERIFY(result["msPerFrame"].toDouble() > 0);
        QVERIFY(result["msPerFrameMin"].toDouble() <= result["msPerFrame"].toDouble());
        QVERIFY(result["msPerFrameMax"].toDouble() >= result["msPerFrame"].toDouble());
        QVERIFY(result["verticesPerSecond"].toDouble() > 0);
        QVERIFY(result["boundVerticesPerSecond"].toDouble() > 0);
        QVERIFY(result["ratioToBound"].toDouble() > 0);
        QVERIFY(result.contains("ratioToBaseline"));
    }
    // One progress line per case on stderr.
    const int cases = root["results"].toArray().size();
    QCOMPARE(r.err.count(QRegularExpression("^bench \\[\\d+/\\d+\\] ", QRegularExpression::MultilineOption)), cases);
}

void TestCliBench::csvHasHeaderAndRows() {
    const Result r = runCli(tinyBench({"--vertices", "300", "--backends", "cpu-rigid,cpu-lbs-seed", "--csv"}));
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.trimmed().split('\n');
    QVERIFY2(lines.size() >= 3, qPrintable(r.out));
    QVERIFY2(lines[0].startsWith("backend,device,simd_target,vertices,threads,normals,runs,frames,"
                                 "ms_per_frame_median,ms_per_frame_min,ms_per_frame_max,vertices_per_second,"
                                 "ratio_to_baseline"),
             qPrintable(lines[0]));
    const QStringList header = csvFields(lines[0]);
    QStringList backends;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QStringList row = csvFields(lines[i]);
        QCOMPARE(row.size(), header.size());
        backends.append(row[0]);
        QCOMPARE(row[header.indexOf("vertices")], QString("300"));
        QCOMPARE(row[header.indexOf("copy_bytes_per_second")].toDouble(), 1e10);  // --bandwidth 10
        QCOMPARE(row[header.indexOf("error")], QString());
    }
    QVERIFY(backends.contains("cpu-rigid"));
    QVERIFY(backends.contains("cpu-lbs-seed"));
}

void TestCliBench::tableOnTheShippedCharacter() {
    const Result r = runCli({"bench", "--vertices", "mesh", "--backends", "cpu-rigid", "--frames", "1", "--runs",
                             "1", "--warmup", "0", "--bandwidth", "10"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("character  body: "), qPrintable(r.out));
    QVERIFY(r.out.contains("'walk'"));
    QVERIFY(r.out.contains("hardware thread"));
    QVERIFY(r.out.contains("memory copy"));
    QVERIFY(r.out.contains("ms/frame median [min-max]"));
    QVERIFY(r.out.contains(QRegularExpression("\\ncpu-rigid +scalar +\\d+ +1 +[0-9.]+ \\[[0-9.]+-[0-9.]+\\]")));
}

void TestCliBench::threadListRunsOncePerCount() {
    // The later passes rerun only backends that use threads (and the baseline).
    const Result r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-seed,cpu-lbs-palette",
                                       "--threads", "1,2", "--json"}));
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    QCOMPARE(root["config"].toObject()["threads"].toArray(), (QJsonArray{1, 2}));
    QCOMPARE(resultsOf(root, "cpu-lbs-seed").size(), 1);
    const QList<QJsonObject> palette = resultsOf(root, "cpu-lbs-palette");
    QCOMPARE(palette.size(), 2);
    QCOMPARE(palette[0]["threads"].toInt(), 1);
    QCOMPARE(palette[1]["threads"].toInt(), 2);
    QCOMPARE(resultsOf(root, "cpu-lbs-glm-scalar").size(), 2);
}

void TestCliBench::badArguments_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("zero frames") << QStringList{"--frames", "0"} << "--frames";
    QTest::newRow("runs not a number") << QStringList{"--runs", "many"} << "--runs";
    QTest::newRow("vertex count junk") << QStringList{"--vertices", "10q"} << "--vertices";
    QTest::newRow("vertex count zero") << QStringList{"--vertices", "0"} << "--vertices";
    QTest::newRow("empty in list") << QStringList{"--vertices", "10k,,1M"} << "--vertices";
    QTest::newRow("negative threads") << QStringList{"--threads", "-1"} << "--threads";
    QTest::newRow("zero bandwidth") << QStringList{"--bandwidth", "0"} << "--bandwidth";
    QTest::newRow("unknown option") << QStringList{"--bogus"} << "unknown option --bogus";
    QTest::newRow("json and csv") << QStringList{"--json", "--csv"} << "exclude";
    QTest::newRow("positional") << QStringList{"extra"} << "unexpected argument 'extra'";
    QTest::newRow("missing mesh") << QStringList{"--mesh", "/nonexistent/x.basemesh"} << "x.basemesh";
    QTest::newRow("unknown clip") << QStringList{"--mesh", data("arm.basemesh"), "--anim", data("arm_bend.animation"),
                                                 "--clip", "nope"}
                                  << "no clip 'nope'";
}

void TestCliBench::badArguments() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(QStringList{"bench"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
}

void TestCliBench::unknownBackendIsNamed() {
    const Result r = runCli(tinyBench({"--backends", "cpu-lbs-seed,no-such-backend"}));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("unknown backend 'no-such-backend'"), qPrintable(r.err));
    QVERIFY(r.err.contains("cpu-lbs-seed"));  // the available ones are listed
    QVERIFY(r.out.isEmpty());
}

#if SKIN_HAVE_RENDER
void TestCliBench::gpuSkippedWithoutDisplay() {
    const Result r = runCli(tinyBench({"--vertices", "200", "--json"}), withoutDisplay());
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    const QJsonArray skipped = root["skipped"].toArray();
    QVERIFY2(!skipped.isEmpty(), qPrintable(r.out));
    for (const QJsonValue& s : skipped) {
        QVERIFY(s.toObject()["backend"].toString().startsWith("gpu-"));
        QVERIFY2(s.toObject()["reason"].toString().contains("no display"), qPrintable(r.out));
    }
    QVERIFY(!resultsOf(root, "cpu-lbs-seed").isEmpty());
    for (const QJsonValue& v : root["results"].toArray()) QCOMPARE(v.toObject()["device"].toString(), QString("cpu"));
}

void TestCliBench::gpuRequestedWithoutDisplayFails() {
    const Result r = runCli(tinyBench({"--backends", "gpu-lbs-seed"}), withoutDisplay());
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("cannot create an OpenGL"), qPrintable(r.err));
}

void TestCliBench::gpuRunsWithDisplay() {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        QSKIP("no display: run under xvfb-run -a");
    const Result r = runCli(tinyBench({"--vertices", "200", "--backends", "gpu-lbs-seed", "--json"}));
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    QVERIFY(root["openGl"].toString().startsWith("OpenGL"));
    const QList<QJsonObject> gpu = resultsOf(root, "gpu-lbs-seed");
    QCOMPARE(gpu.size(), 1);
    QCOMPARE(gpu[0]["error"].toString(), QString());
    QCOMPARE(gpu[0]["device"].toString(), QString("gpu"));
    QCOMPARE(gpu[0]["vertices"].toInt(), 200);
    QVERIFY(gpu[0]["msPerFrame"].toDouble() > 0);
}
#endif

QTEST_GUILESS_MAIN(TestCliBench)
#include "tst_cli_bench.moc"
