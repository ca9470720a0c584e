// skinspect-cli end to end: info, check (exit codes, --json), skin, convert, errors.

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <array>

#include "cli_runner.h"
#include "test_config.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

// Largest distance between corresponding "v" lines of two OBJ files (1e30 when the
// counts differ or a file is missing).
double maxVertexDistance(const QString& a, const QString& b) {
    auto vertices = [](const QString& path) {
        QFile f(path);
        QList<std::array<double, 3>> out;
        if (!f.open(QIODevice::ReadOnly)) return out;
        for (const QString& line : QString::fromUtf8(f.readAll()).split('\n')) {
            const QStringList t = line.split(' ');
            if (t.size() == 4 && t[0] == "v")
                out.append({t[1].toDouble(), t[2].toDouble(), t[3].toDouble()});
        }
        return out;
    };
    const QList<std::array<double, 3>> va = vertices(a), vb = vertices(b);
    if (va.isEmpty() || va.size() != vb.size()) return 1e30;
    double worst = 0.0;
    for (qsizetype i = 0; i < va.size(); ++i)
        worst = std::max(worst,
                         std::hypot(va[i][0] - vb[i][0], va[i][1] - vb[i][1], va[i][2] - vb[i][2]));
    return worst;
}

}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void infoShowsCountsTreeAndResidual();
    void infoOnAnimation();
    void checkExitCodes_data();
    void checkExitCodes();
    void checkJson();
    void skinWritesObjAtTime();
    void skinErrors_data();
    void skinErrors();
    void convertRoundTrips();
    void bindResidualWarningNamesTheFile();
    void outputThatIsAnInputIsRefused_data();
    void outputThatIsAnInputIsRefused();
    void failedWriteKeepsTheOldFile();
    void unknownCommand();
    void importedFiles();
};

void TestCli::infoShowsCountsTreeAndResidual() {
    const Result r = runCli({"info", data("arm.basemesh")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("vertices 106, polygons 112, triangles 208"), qPrintable(r.out));
    QVERIFY(r.out.contains("joints 3 (arm.skeleton)"));
    QVERIFY(r.out.contains("bind residual"));
    QVERIFY(r.out.contains("0 shoulder"));
    QVERIFY(r.out.contains("    2 wrist"));  // nested two levels under shoulder
}

void TestCli::infoOnAnimation() {
    const Result r = runCli({"info", data("arm_bend.animation")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("frames 10, joints 3, key rate 25 per second"), qPrintable(r.out));
    QVERIFY(r.out.contains("duration 0.4 s looping, 0.36 s played once"));
}

void TestCli::checkExitCodes_data() {
    QTest::addColumn<QStringList>("files");
    QTest::addColumn<int>("exitCode");
    QTest::newRow("clean") << QStringList{data("arm.basemesh"), data("arm_bend.animation")} << 0;
    QTest::newRow("missing-file") << QStringList{data("does_not_exist.basemesh")} << 2;
    QTest::newRow("unknown-extension") << QStringList{data("make_fixtures.py")} << 2;
}

void TestCli::checkExitCodes() {
    QFETCH(QStringList, files);
    QFETCH(int, exitCode);
    const Result r = runCli(QStringList{"check"} + files);
    QCOMPARE(r.exitCode, exitCode);
}

void TestCli::checkJson() {
    const Result r = runCli({"check", "--json", data("arm.basemesh"), data("nope.animation")});
    QCOMPARE(r.exitCode, 2);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out.toUtf8(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(r.out));
    const QJsonObject root = doc.object();
    QCOMPARE(root["exitCode"].toInt(), 2);
    const QJsonArray files = root["files"].toArray();
    QCOMPARE(files.size(), 2);
    QCOMPARE(files[0].toObject()["loaded"].toBool(), true);
    QVERIFY(files[0].toObject()["bindResidual"].toDouble() < 1e-6);
    QCOMPARE(files[1].toObject()["loaded"].toBool(), false);
    QVERIFY(files[1].toObject()["diagnostics"].toArray().size() >= 1);
}

void TestCli::skinWritesObjAtTime() {
    QTemporaryDir dir;
    const QString out = dir.filePath("bent.obj");
    const Result r = runCli({"skin", "--mesh", data("arm.basemesh"), "--anim",
                             data("arm_bend.animation"), "--time", "0.2", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n');
    QCOMPARE(lines.filter(QRegularExpression("^v ")).size(), 106);
    QCOMPARE(lines.filter(QRegularExpression("^vn ")).size(), 106);
    QCOMPARE(lines.filter(QRegularExpression("^f ")).size(), 112);
    // At t = 0.2 s (key 5) the shoulder is turned 15 deg about Y and the elbow bent 50 deg
    // about Z, so the wrist-end cap centre (last vertex, bind (3,0,0)) leaves the X axis.
    const QStringList cap = lines.filter(QRegularExpression("^v "))[105].split(' ');
    const double x = cap[1].toDouble(), y = cap[2].toDouble(), z = cap[3].toDouble();
    // Hand-computed: elbow at R_y(15)(1,0,0); forearm direction R_y(15) R_z(50) (1,0,0).
    const double a = qDegreesToRadians(15.0), b = qDegreesToRadians(50.0);
    const double ex = std::cos(a), ez = -std::sin(a);
    const double dx = std::cos(a) * std::cos(b), dy = std::sin(b), dz = -std::sin(a) * std::cos(b);
    QVERIFY2(std::abs(x - (ex + 2 * dx)) < 1e-4 && std::abs(y - 2 * dy) < 1e-4 &&
                 std::abs(z - (ez + 2 * dz)) < 1e-4,
             qPrintable(cap.join(' ')));
}

void TestCli::skinErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    QTest::newRow("no-out") << QStringList{"--mesh", data("arm.basemesh")}
                            << "--mesh and --out are required";
    QTest::newRow("bad-time") << QStringList{"--mesh", data("arm.basemesh"),
                                             "--time", "abc",
                                             "--out",  "x.obj"}
                              << "--time: expected a number, got 'abc'";
    QTest::newRow("bad-backend") << QStringList{"--mesh",    data("arm.basemesh"),
                                                "--backend", "warp",
                                                "--out",     "x.obj"}
                                 << "unknown backend 'warp'";
    QTest::newRow("missing-mesh") << QStringList{"--mesh", data("none.basemesh"), "--out", "x.obj"}
                                  << "none.basemesh";
    QTest::newRow("time-twice") << QStringList{"--mesh", data("arm.basemesh"),
                                               "--time", "1",
                                               "--time", "2",
                                               "--out",  "x.obj"}
                                << "option --time given twice";
    QTest::newRow("extra-argument")
        << QStringList{"--mesh", data("arm.basemesh"), "--out", "x.obj", "extra"}
        << "unexpected argument 'extra'";
}

void TestCli::skinErrors() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(QStringList{"skin"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
}

// The residual warning reads like the readers' messages: the file's name (not the path it
// was given as) and a %g number.
void TestCli::bindResidualWarningNamesTheFile() {
    QTemporaryDir dir;
    QVERIFY(QFile::copy(data("arm.basemesh"), dir.filePath("arm.basemesh")));
    QFile in(data("arm.skeleton")), out(dir.filePath("arm.skeleton"));
    QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
    // The elbow's bind position moves by 0.5 m along x: the locals no longer agree with it.
    out.write(in.readAll().replace("elbow 0 1.0 0 0", "elbow 0 1.5 0 0"));
    out.close();
    const Result r = runCli({"check", dir.filePath("arm.basemesh")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.out.contains(QRegularExpression(
                 "\\barm\\.basemesh: warning: bind residual 0\\.5\\d* m: the local")),
             qPrintable(r.out));
    QVERIFY2(!r.out.contains(dir.path() + "/arm.basemesh: warning"), qPrintable(r.out));
}

// Writing over one of the command's own inputs (the same file, another name for it, or the
// .skeleton read beside the mesh) is refused and writes nothing.
void TestCli::outputThatIsAnInputIsRefused_data() {
    QTest::addColumn<QString>("command");
    QTest::addColumn<QString>("target");  // in the temporary copy of the fixtures
    QTest::newRow("skin-over-mesh") << "skin"
                                    << "arm.basemesh";
    QTest::newRow("skin-over-skeleton") << "skin"
                                        << "arm.skeleton";
    QTest::newRow("skin-over-link-to-mesh") << "skin"
                                            << "link.obj";
    QTest::newRow("skin-over-anim") << "skin"
                                    << "arm_bend.animation";
    QTest::newRow("convert-over-input") << "convert"
                                        << "arm.basemesh";
}

void TestCli::outputThatIsAnInputIsRefused() {
    QFETCH(QString, command);
    QFETCH(QString, target);
    QTemporaryDir dir;
    for (const char* f : {"arm.basemesh", "arm.skeleton", "arm_bend.animation"})
        QVERIFY(QFile::copy(data(f), dir.filePath(f)));
    QVERIFY(QFile::link(dir.filePath("arm.basemesh"), dir.filePath("link.obj")));
    auto bytes = [](const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray before = bytes(dir.filePath(target));
    const QStringList args =
        command == "skin"
            ? QStringList{"skin",
                          "--mesh",
                          dir.filePath("arm.basemesh"),
                          "--anim",
                          dir.filePath("arm_bend.animation"),
                          "--out",
                          dir.filePath(target)}
            : QStringList{"convert", dir.filePath("arm.basemesh"), dir.filePath(target)};
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("is one of the input files: refusing to overwrite it"),
             qPrintable(r.err));
    QCOMPARE(bytes(dir.filePath(target)), before);
}

// Past the file size limit (`ulimit -f`) the write fails, the error names the reason, and
// the file that was there stays as it was: the CLI writes a temporary, then renames.
void TestCli::failedWriteKeepsTheOldFile() {
    QTemporaryDir dir;
    const QString out = dir.filePath("good.obj");
    QCOMPARE(runCli({"skin", "--mesh", data("arm.basemesh"), "--out", out}).exitCode, 0);
    QFile before(out);
    QVERIFY(before.open(QIODevice::ReadOnly));
    const QByteArray good = before.readAll();
    before.close();
    QVERIFY(good.size() > 4096);
    QProcess p;
    // 4 blocks of 512 bytes: the arm's OBJ (~11 KB) does not fit.
    p.start("/bin/sh", {"-c", "ulimit -f 4 && exec \"$0\" \"$@\"", SKIN_CLI_PATH, "skin", "--mesh",
                        data("arm.basemesh"), "--time", "0.1", "--anim", data("arm_bend.animation"),
                        "--out", out});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitStatus(), QProcess::NormalExit);  // not killed by SIGXFSZ
    QCOMPARE(p.exitCode(), 2);
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(err.contains("good.obj: cannot write the file: EFBIG: file too large"),
             qPrintable(err));
    QFile after(out);
    QVERIFY(after.open(QIODevice::ReadOnly));
    QCOMPARE(after.readAll(), good);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(),
             1);  // no temporary left
}

void TestCli::convertRoundTrips() {
    QTemporaryDir dir;
    const QString mesh = dir.filePath("copy.basemesh");
    QCOMPARE(runCli({"convert", data("arm.basemesh"), mesh}).exitCode, 0);
    QVERIFY(QFile::exists(dir.filePath("copy.skeleton")));
    const QString anim = dir.filePath("copy.animation");
    QCOMPARE(runCli({"convert", data("arm_bend.animation"), anim}).exitCode, 0);
    // Converting the converted file again gives the same bytes (writers are canonical).
    const QString again = dir.filePath("again.basemesh");
    QCOMPARE(runCli({"convert", mesh, again}).exitCode, 0);
    QFile a(mesh), b(again);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QCOMPARE(a.readAll(), b.readAll());
    const Result wrong = runCli({"convert", data("arm.basemesh"), dir.filePath("x.animation")});
    QCOMPARE(wrong.exitCode, 2);
    QVERIFY(wrong.err.contains("same seed format"));
}

void TestCli::unknownCommand() {
    const Result r = runCli({"frobnicate"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("unknown command 'frobnicate'"));
}

void TestCli::importedFiles() {
#if SKIN_HAVE_IMPORT
    // Real files from Debian's assimp-testmodels: the clips live in the mesh file.
    const QString wuson = QString(SKIN_ASSIMP_MODELS_DIR) + "/X/Testwuson.X";
    const Result info = runCli({"info", wuson});
    QCOMPARE(info.exitCode, 0);
    QVERIFY2(info.out.contains("vertices 3205, polygons 3732"), qPrintable(info.out));
    QVERIFY(info.out.contains("joints 37 (from the file)"));
    QVERIFY(info.out.contains("animation 'Wuson_Walk'"));
    QVERIFY(info.out.contains("ticks 0..17280 at 4800/s"));

    QTemporaryDir dir;
    const QString out = dir.filePath("wuson.obj");
    const Result skin =
        runCli({"skin", "--mesh", wuson, "--clip", "Wuson_Walk", "--time", "1", "--out", out});
    QCOMPARE(skin.exitCode, 0);
    QVERIFY(skin.out.contains("'Wuson_Walk' at 1.000000 s"));
    const Result badClip = runCli({"skin", "--mesh", wuson, "--clip", "Fly", "--out", out});
    QCOMPARE(badClip.exitCode, 2);
    QVERIFY2(badClip.err.contains("no clip 'Fly' (clips: Wuson_Run Wuson_Walk Wuson_Bind)"),
             qPrintable(badClip.err));

    // Exported to the seed formats, the character deforms exactly as imported.
    const QString seedMesh = dir.filePath("seed/wuson.basemesh");
    QVERIFY(QDir().mkpath(dir.filePath("seed")));
    const Result convert = runCli({"convert", wuson, seedMesh});
    QCOMPARE(convert.exitCode, 0);
    QVERIFY(convert.out.contains("Wuson_Walk.animation"));
    const QString seedOut = dir.filePath("seed.obj");
    QCOMPARE(runCli({"skin", "--mesh", seedMesh, "--anim",
                     dir.filePath("seed/Wuson_Walk.animation"), "--time", "1", "--out", seedOut})
                 .exitCode,
             0);
    QVERIFY(maxVertexDistance(out, seedOut) < 1e-5);

    const Result check =
        runCli({"check", QString(SKIN_ASSIMP_MODELS_DIR) + "/FBX/animation_with_skeleton.fbx"});
    QCOMPARE(check.exitCode, 1);  // warnings only
    QVERIFY(check.out.contains("1515 vertices had more than 4 influences (up to 6)"));
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
