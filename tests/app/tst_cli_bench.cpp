// skinspect-cli bench end to end, on tiny sizes and frame counts: JSON fields, CSV shape,
// the table on the shipped character, thread lists, argument errors (exit 2), unknown
// backends, and GPU backends skipped (or refused when asked for) without a display.

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <map>

#include "cli_runner.h"
#include "csv_fields.h"
#include "test_config.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

// The arm fixture with its clip, a few frames per case: fast whatever the backend. A given
// bandwidth saves measuring it (a few hundred MB copied) in every run.
QStringList tinyBench(const QStringList& extra, bool measureBandwidth = false) {
    QStringList args{"bench",
                     "--mesh",
                     data("arm.basemesh"),
                     "--anim",
                     data("arm_bend.animation"),
                     "--frames",
                     "2",
                     "--runs",
                     "1",
                     "--warmup",
                     "1"};
    if (!measureBandwidth)
        args << "--bandwidth"
             << "10";
    return args + extra;
}

QJsonObject parseJson(const Result& r) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s\n%s", qPrintable(error.errorString()), qPrintable(r.out));
    return doc.object();
}

// The SIMD targets this CPU supports, best first, as the refusal of a bad --simd lists them.
QStringList supportedTargets() {
    const Result r = runCli({"bench", "--simd", "no-such-target"});
    const QRegularExpressionMatch m =
        QRegularExpression("available: ([A-Z0-9_, ]+)\\)").match(r.err);
    if (r.exitCode != 2 || !m.hasMatch()) qFatal("no target list in: %s", qPrintable(r.err));
    return m.captured(1).split(", ");
}

QProcessEnvironment withSimd(const QString& name) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SKINSPECT_SIMD", name);
    return env;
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
    void jsonWritesCountsAsIntegers();
    void csvHasHeaderAndRows();
    void tableOnTheShippedCharacter();
    void threadListRunsOncePerCount();
    void badArguments_data();
    void badArguments();
    void unknownBackendIsNamed();
    void simdTargetForcedByName();
    void simdFromTheEnvironment();
    void badSimdNames();
    void influencesGiveEveryVertexK();
    void unitNormalsAreNamed();
    void bandwidthPerThreadCountAndLoad();
#if SKIN_HAVE_RENDER
    void gpuSkippedWithoutDisplay();
    void gpuRequestedWithoutDisplayFails();
    void gpuRunsWithDisplay();
#endif
};

void TestCliBench::jsonHasMachineConfigAndResults() {
    const Result r = runCli(tinyBench(
        {"--vertices", "500,1k", "--backends", "cpu-lbs-seed", "--positions-only", "--json"},
        true));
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
    QCOMPARE(r.err.count(QRegularExpression("^bench \\[\\d+/\\d+\\] ",
                                            QRegularExpression::MultilineOption)),
             cases);
}

// 100000 vertices must read "100000", not the shortest double form "1e+05" (a defect seen
// in the JSON of a 100k run).
void TestCliBench::jsonWritesCountsAsIntegers() {
    const Result r = runCli(tinyBench(
        {"--vertices", "100k", "--backends", "cpu-lbs-seed", "--positions-only", "--json"}, true));
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(!r.out.contains("e+05"), qPrintable(r.out.left(400)));
    QVERIFY(r.out.contains(QRegularExpression("\"vertices\":\\s*100000[,}\\s]")));
    QCOMPARE(resultsOf(parseJson(r), "cpu-lbs-seed").at(0)["vertices"].toInt(), 100000);
}

void TestCliBench::csvHasHeaderAndRows() {
    const Result r =
        runCli(tinyBench({"--vertices", "300", "--backends", "cpu-rigid,cpu-lbs-seed", "--csv"}));
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.trimmed().split('\n');
    QVERIFY2(lines.size() >= 3, qPrintable(r.out));
    QVERIFY2(lines[0].startsWith(
                 "backend,device,simd_target,vertices,threads,normals,runs,frames,"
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
    const Result r = runCli({"bench", "--vertices", "mesh", "--backends", "cpu-rigid", "--frames",
                             "1", "--runs", "1", "--warmup", "0", "--bandwidth", "10"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("character  body: "), qPrintable(r.out));
    QVERIFY(r.out.contains("'walk'"));
    QVERIFY(r.out.contains("hardware thread"));
    QVERIFY(r.out.contains("memory copy"));
    QVERIFY(r.out.contains("ms/frame median [min-max]"));
    QVERIFY(r.out.contains(
        QRegularExpression("\\ncpu-rigid +scalar +\\d+ +1 +[0-9.]+ \\[[0-9.]+-[0-9.]+\\]")));
}

void TestCliBench::threadListRunsOncePerCount() {
    // The later passes rerun only backends that use threads (and the baseline).
    const Result r =
        runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-seed-scalar,cpu-lbs-palette",
                          "--threads", "1,2", "--json"}));
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    QCOMPARE(root["config"].toObject()["threads"].toArray(), (QJsonArray{1, 2}));
    QCOMPARE(resultsOf(root, "cpu-lbs-seed-scalar").size(), 1);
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
    QTest::newRow("missing mesh") << QStringList{"--mesh", "/nonexistent/x.basemesh"}
                                  << "x.basemesh";
    QTest::newRow("unknown clip") << QStringList{"--mesh", data("arm.basemesh"),
                                                 "--anim", data("arm_bend.animation"),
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

void TestCliBench::simdTargetForcedByName() {
    const QStringList targets = supportedTargets();
    QVERIFY2(targets.size() >= 1, qPrintable(targets.join(",")));
    for (const QString& target : {targets.front(), targets.back()}) {
        // Any case; the report and the kernels use Highway's spelling.
        const Result r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette",
                                           "--json", "--simd", target.toLower()}));
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = parseJson(r);
        QCOMPARE(root["machine"].toObject()["simdTarget"].toString(), target);
        QCOMPARE(root["machine"].toObject()["simdForced"].toBool(), true);
        QCOMPARE(resultsOf(root, "cpu-lbs-palette")[0]["simdTarget"].toString(), target);
    }
    const Result best =
        runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette", "--json"}), [] {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.remove("SKINSPECT_SIMD");
            return env;
        }());
    QCOMPARE(best.exitCode, 0);
    QCOMPARE(parseJson(best)["machine"].toObject()["simdTarget"].toString(), targets.front());
    QCOMPARE(parseJson(best)["machine"].toObject()["simdForced"].toBool(), false);
}

void TestCliBench::simdFromTheEnvironment() {
    const QStringList targets = supportedTargets();
    const QString last = targets.back();
    Result r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette"}),
                      withSimd(last.toLower()));
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("SIMD " + last + " (forced)"), qPrintable(r.out));
    QVERIFY(r.out.contains(QRegularExpression("\\ncpu-lbs-palette +" + last + " ")));
    // --simd wins over the variable.
    r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette", "--json", "--simd",
                          targets.front()}),
               withSimd(last));
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(parseJson(r)["machine"].toObject()["simdTarget"].toString(), targets.front());
    // Other commands honour it too, and only warn on a bad name.
    r = runCli({"backends"}, withSimd("bogus"));
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains("SKINSPECT_SIMD") && r.err.contains("running the best target"),
             qPrintable(r.err));
}

void TestCliBench::badSimdNames() {
    const QStringList targets = supportedTargets();
    Result r = runCli(tinyBench({"--simd", "AVX9"}));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--simd") && r.err.contains("'AVX9'"), qPrintable(r.err));
    for (const QString& t : targets) QVERIFY2(r.err.contains(t), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
    r = runCli(tinyBench({}), withSimd("AVX9"));  // bench's figures depend on it: an error
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("SKINSPECT_SIMD") && r.err.contains(targets.front()),
             qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
}

void TestCliBench::influencesGiveEveryVertexK() {
    // The arm has 3 joints and 1 to 2 influences per vertex; K = 3 pads every vertex.
    Result r = runCli(tinyBench(
        {"--vertices", "300", "--backends", "cpu-lbs-palette", "--json", "--influences", "3"}));
    QCOMPARE(r.exitCode, 0);
    QJsonObject root = parseJson(r);
    QCOMPARE(root["config"].toObject()["influences"].toInt(), 3);
    QCOMPARE(root["character"].toObject()["meanInfluences"].toDouble(), 3.0);
    QCOMPARE(resultsOf(root, "cpu-lbs-palette")[0]["error"].toString(),
             QString());  // the palette form accepts it
    r = runCli(tinyBench({"--vertices", "300", "--backends", "cpu-lbs-palette", "--json"}));
    root = parseJson(r);
    QCOMPARE(root["config"].toObject()["influences"].toInt(), 0);
    QVERIFY(root["character"].toObject()["meanInfluences"].toDouble() < 3.0);
    r = runCli(tinyBench({"--backends", "cpu-lbs-palette", "--influences", "4"}));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("only 3 joints"), qPrintable(r.err));
    for (const char* bad : {"0", "9", "two"}) {
        r = runCli(tinyBench({"--influences", bad}));
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--influences"), qPrintable(r.err));
    }
    // The shipped character (62 joints) in the table header.
    r = runCli({"bench", "--vertices", "mesh", "--backends", "cpu-lbs-palette", "--frames", "1",
                "--runs", "1", "--warmup", "0", "--bandwidth", "10", "--influences", "8"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("exactly 8 influences per vertex"), qPrintable(r.out));
}

void TestCliBench::unitNormalsAreNamed() {
    Result r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette", "--json"}));
    QJsonObject root = parseJson(r);
    QCOMPARE(root["config"].toObject()["normalLength"].toString(), QString("unnormalised"));
    QCOMPARE(resultsOf(root, "cpu-lbs-palette")[0]["normalLength"].toString(),
             QString("unnormalised"));
    r = runCli(tinyBench(
        {"--vertices", "200", "--backends", "cpu-lbs-palette", "--json", "--unit-normals"}));
    QCOMPARE(r.exitCode, 0);
    root = parseJson(r);
    QCOMPARE(root["config"].toObject()["normalLength"].toString(), QString("unit"));
    QCOMPARE(resultsOf(root, "cpu-lbs-palette")[0]["normalLength"].toString(), QString("unit"));
    r = runCli(tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette", "--unit-normals"}));
    QVERIFY2(r.out.contains("positions and unit normals"), qPrintable(r.out));
    r = runCli(tinyBench(
        {"--vertices", "200", "--backends", "cpu-lbs-palette", "--csv", "--unit-normals"}));
    const QStringList lines = r.out.trimmed().split('\n');
    const QStringList header = csvFields(lines[0]);
    QCOMPARE(csvFields(lines[1])[header.indexOf("normal_length")], QString("unit"));
}

void TestCliBench::bandwidthPerThreadCountAndLoad() {
    const Result r = runCli(tinyBench(
        {"--vertices", "2k", "--backends", "cpu-lbs-palette", "--threads", "1,2", "--json"}, true));
    QCOMPARE(r.exitCode, 0);
    const QJsonObject root = parseJson(r);
    const QJsonObject machine = root["machine"].toObject();
    const QRegularExpression load("^\\d+\\.\\d+ \\d+\\.\\d+ \\d+\\.\\d+$");
    QVERIFY2(load.match(machine["loadAverageStart"].toString()).hasMatch(), qPrintable(r.out));
    QVERIFY2(load.match(machine["loadAverageEnd"].toString()).hasMatch(), qPrintable(r.out));
    std::map<int, double> bandwidth;
    for (const QJsonValue& v : machine["copyBandwidths"].toArray())
        bandwidth[v.toObject()["threads"].toInt()] = v.toObject()["bytesPerSecond"].toDouble();
    QCOMPARE(bandwidth.size(), size_t(2));
    QVERIFY(bandwidth[1] > 0 && bandwidth[2] > 0);
    QCOMPARE(machine["copyBytesPerSecond"].toDouble(), bandwidth[1]);
    // Each result's bound uses the bandwidth of its own thread count.
    for (const QJsonValue& v : root["results"].toArray()) {
        const QJsonObject result = v.toObject();
        QCOMPARE(result["copyBytesPerSecond"].toDouble(), bandwidth[result["threads"].toInt()]);
    }
    QCOMPARE(resultsOf(root, "cpu-lbs-palette").size(), 2);
    // The table says both, and the load.
    const Result table = runCli(
        tinyBench({"--vertices", "200", "--backends", "cpu-lbs-palette", "--threads", "1,2"}));
    QVERIFY2(table.out.contains(QRegularExpression(
                 "memory copy [0-9.]+ GB/s on 1 thread, [0-9.]+ GB/s on 2 threads")),
             qPrintable(table.out));
    QVERIFY2(table.out.contains(QRegularExpression(
                 "load +/proc/loadavg [0-9. ]+ at the start, [0-9. ]+ at the end")),
             qPrintable(table.out));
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
    for (const QJsonValue& v : root["results"].toArray())
        QCOMPARE(v.toObject()["device"].toString(), QString("cpu"));
}

void TestCliBench::gpuRequestedWithoutDisplayFails() {
    const Result r = runCli(tinyBench({"--backends", "gpu-lbs-seed"}), withoutDisplay());
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("cannot create an OpenGL"), qPrintable(r.err));
}

void TestCliBench::gpuRunsWithDisplay() {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        QSKIP("no display: run under xvfb-run -a");
    const Result r =
        runCli(tinyBench({"--vertices", "200", "--backends", "gpu-lbs-seed", "--json"}));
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
