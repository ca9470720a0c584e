// skinspect-cli and clips, end to end: skin/render --interp and --blend / --blend-weight,
// convert --rate, the seed-formula backends' refusal of clips that scale joints,
// --allow-partial for animation files whose joint mapping needs confirmation, and clip names
// made unique on load.

#include <QtTest>

#include <QTemporaryDir>
#include <array>

#include "bvh_figure.h"
#include "cli_runner.h"
#include "scaled_gltf.h"
#include "test_config.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The "v" lines of an OBJ file, as written (an exact comparison of two outputs).
QStringList vertexLines(const QString& path) {
    return QString::fromUtf8(readAll(path)).split('\n').filter(QRegularExpression("^v "));
}

// Largest distance between corresponding "v" lines of two OBJ files (1e30 when the
// counts differ or a file is missing).
double maxVertexDistance(const QString& a, const QString& b) {
    const QStringList va = vertexLines(a), vb = vertexLines(b);
    if (va.isEmpty() || va.size() != vb.size()) return 1e30;
    double worst = 0.0;
    for (qsizetype i = 0; i < va.size(); ++i) {
        const QStringList x = va[i].split(' '), y = vb[i].split(' ');
        worst = std::max(
            worst, std::hypot(x[1].toDouble() - y[1].toDouble(), x[2].toDouble() - y[2].toDouble(),
                              x[3].toDouble() - y[3].toDouble()));
    }
    return worst;
}

// skin the arm with `extra` arguments into dir/name; the OBJ path (empty on failure).
QString skinArm(const QTemporaryDir& dir, const QString& name, const QStringList& extra) {
    const QString out = dir.filePath(name);
    const Result r =
        runCli(QStringList{"skin", "--mesh", data("arm.basemesh"), "--out", out} + extra);
    if (r.exitCode != 0) qWarning("%s", qPrintable(r.err));
    return r.exitCode == 0 ? out : QString();
}

}  // namespace

class TestCliClips : public QObject {
    Q_OBJECT
private slots:
    void interpWorldAndLocalAgreeAtKeysOnly();
    void blendWeightEndsAreEachClip();
    void blendOfImportedClipsByName();
    void badPoseOptions_data();
    void badPoseOptions();
    void convertRateResamples();
    void convertRateOfImportedClips();
    void convertRateOfAnEndlessClipIsRefused();
    void seedBackendsRefuseScaledClips();
    void partialMappingNeedsAllowPartial();
    void clipNamesAreMadeUnique();
};

// At a key both spaces give the key itself; between keys world-space interpolation lerps
// the joints' world positions (the forearm shortens) and differs from local slerps.
void TestCliClips::interpWorldAndLocalAgreeAtKeysOnly() {
    QTemporaryDir dir;
    const QStringList anim{"--anim", data("arm_bend.animation")};
    const QString localKey = skinArm(dir, "lk.obj", anim + QStringList{"--time", "0.2"});
    const QString worldKey =
        skinArm(dir, "wk.obj", anim + QStringList{"--time", "0.2", "--interp", "world"});
    const QString localMid =
        skinArm(dir, "lm.obj", anim + QStringList{"--time", "0.22", "--interp", "local"});
    const QString worldMid =
        skinArm(dir, "wm.obj", anim + QStringList{"--time", "0.22", "--interp", "world"});
    QVERIFY(!localKey.isEmpty() && !worldKey.isEmpty() && !localMid.isEmpty() &&
            !worldMid.isEmpty());
    QCOMPARE(vertexLines(worldKey), vertexLines(localKey));
    QVERIFY2(maxVertexDistance(localMid, worldMid) > 1e-4,
             "world and local interpolation agree between keys");
    // Both lie between their neighbouring keys' shapes, not somewhere else entirely.
    QVERIFY(maxVertexDistance(localMid, localKey) < 0.5);
}

// --blend-weight 0 is the first clip and 1 the second, to the last digit of the OBJ; 0.5 is
// neither.
void TestCliClips::blendWeightEndsAreEachClip() {
    QTemporaryDir dir;
    const QStringList time{"--time", "0.22"};
    const QString bend =
        skinArm(dir, "bend.obj", QStringList{"--anim", data("arm_bend.animation")} + time);
    const QString bind =
        skinArm(dir, "bind.obj", QStringList{"--anim", data("arm_bind.animation")} + time);
    const QStringList blend{"--anim", data("arm_bend.animation"), "--blend",
                            data("arm_bind.animation")};
    const QString w0 = skinArm(dir, "w0.obj", blend + time + QStringList{"--blend-weight", "0"});
    const QString w1 = skinArm(dir, "w1.obj", blend + time + QStringList{"--blend-weight", "1"});
    const QString half = skinArm(dir, "half.obj", blend + time);  // default weight 0.5
    QVERIFY(!bend.isEmpty() && !bind.isEmpty() && !w0.isEmpty() && !w1.isEmpty() &&
            !half.isEmpty());
    QCOMPARE(vertexLines(w0), vertexLines(bend));
    QCOMPARE(vertexLines(w1), vertexLines(bind));
    QVERIFY(maxVertexDistance(bend, bind) > 0.1);
    QVERIFY(maxVertexDistance(half, bend) > 1e-3 && maxVertexDistance(half, bind) > 1e-3);
}

// --blend names a second clip of the same file.
void TestCliClips::blendOfImportedClipsByName() {
#if SKIN_HAVE_IMPORT
    const QString wuson = QString(SKIN_ASSIMP_MODELS_DIR) + "/X/Testwuson.X";
    if (!QFileInfo::exists(wuson)) QSKIP("assimp-testmodels is not installed");
    QTemporaryDir dir;
    auto skin = [&](const QString& name, const QStringList& extra) {
        const QString out = dir.filePath(name);
        const Result r =
            runCli(QStringList{"skin", "--mesh", wuson, "--time", "0.7", "--out", out} + extra);
        return r.exitCode == 0 ? out : QString(r.err);
    };
    const QString walk = skin("walk.obj", {"--clip", "Wuson_Walk"});
    const QString run = skin("run.obj", {"--clip", "Wuson_Run"});
    const QString w1 =
        skin("w1.obj", {"--clip", "Wuson_Walk", "--blend", "Wuson_Run", "--blend-weight", "1"});
    const QString w0 =
        skin("w0.obj", {"--clip", "Wuson_Walk", "--blend", "0", "--blend-weight", "0"});
    QCOMPARE(vertexLines(w1), vertexLines(run));
    QCOMPARE(vertexLines(w0), vertexLines(walk));
    QVERIFY(!vertexLines(walk).isEmpty() && vertexLines(walk) != vertexLines(run));
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

void TestCliClips::badPoseOptions_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList arm{
        "--mesh", data("arm.basemesh"), "--anim", data("arm_bend.animation"), "--out", "x.obj"};
    QTest::newRow("interp") << arm + QStringList{"--interp", "cubic"}
                            << "--interp: expected local or world, got 'cubic'";
    QTest::newRow("weight-range") << arm + QStringList{"--blend", "0", "--blend-weight", "1.5"}
                                  << "--blend-weight: expected a number from 0 to 1, got 1.5";
    QTest::newRow("weight-alone") << arm + QStringList{"--blend-weight", "0.3"}
                                  << "--blend-weight needs --blend CLIP2";
    QTest::newRow("weight-twice") << arm + QStringList{"--blend",        "0", "--blend-weight", "0",
                                                       "--blend-weight", "1"}
                                  << "option --blend-weight given twice";
    QTest::newRow("blend-unknown")
        << arm + QStringList{"--blend", "nope"} << "--blend: no clip or file 'nope'";
    QTest::newRow("blend-no-clip") << QStringList{"--mesh",  data("arm.basemesh"),
                                                  "--blend", data("arm_bind.animation"),
                                                  "--out",   "x.obj"}
                                   << "--blend: the character has no clip to blend with";
}

void TestCliClips::badPoseOptions() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(QStringList{"skin"} + args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
}

// 10 keys at 25/s play once over 0.36 s: at 50/s that is 19 frames, and every second one is
// a key of the input, unchanged.
void TestCliClips::convertRateResamples() {
    QTemporaryDir dir;
    const QString out = dir.filePath("fine.animation");
    const Result r = runCli({"convert", "--rate", "50", data("arm_bend.animation"), out});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = QString::fromUtf8(readAll(out)).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.value(0), QStringLiteral("19 3 50"));
    QCOMPARE(lines.size(), 1 + 19 * 3);
    const QStringList input =
        QString::fromUtf8(readAll(data("arm_bend.animation"))).split('\n', Qt::SkipEmptyParts);
    for (int key = 0; key < 10; ++key)
        for (int joint = 0; joint < 3; ++joint) {
            const QStringList a = input[1 + key * 3 + joint].split(' '),
                              b = lines[1 + 2 * key * 3 + joint].split(' ');
            QCOMPARE(a.size(), 7);
            for (int c = 0; c < 7; ++c) QVERIFY(std::abs(a[c].toDouble() - b[c].toDouble()) < 1e-6);
        }
    // Without --rate the seed clip is written as it is; --rate on a file without clips is refused.
    QCOMPARE(
        runCli({"convert", data("arm_bend.animation"), dir.filePath("same.animation")}).exitCode,
        0);
    QCOMPARE(readAll(dir.filePath("same.animation")).left(5), QByteArray("10 3\n"));
    const Result noClip =
        runCli({"convert", "--rate", "30", data("arm.basemesh"), dir.filePath("x.basemesh")});
    QCOMPARE(noClip.exitCode, 2);
    QVERIFY2(noClip.err.contains("--rate: only clips written as .animation are resampled"),
             qPrintable(noClip.err));
    const Result zero =
        runCli({"convert", "--rate", "0", data("arm_bend.animation"), dir.filePath("z.animation")});
    QCOMPARE(zero.exitCode, 2);
    QVERIFY2(zero.err.contains("--rate: expected key frames per second"), qPrintable(zero.err));
}

// Wuson_Walk runs over ticks 0..17280 at 4800/s (3.6 s): 37 frames at 10/s.
// A key rate of 1e-30 keys/s in the file makes 2 keys last 1e30 s: resampled at 25/s that
// is 2.5e31 keys, a count no integer holds. Refused before it becomes one, and nothing written.
void TestCliClips::convertRateOfAnEndlessClipIsRefused() {
    QTemporaryDir dir;
    const QString in = dir.filePath("endless.animation");
    QFile f(in);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("2 1 1e-30\n0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n");
    f.close();
    const QString out = dir.filePath("out.animation");
    const Result r = runCli({"convert", "--rate", "25", in, out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("endless.animation: clip 'endless' lasts 1e+30 s: at 25 keys/s that "
                            "is 2.5e+31 keys of 1 joints, more than 1e+08 joint poses; convert it "
                            "with a lower --rate"),
             qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
}

void TestCliClips::convertRateOfImportedClips() {
#if SKIN_HAVE_IMPORT
    const QString wuson = QString(SKIN_ASSIMP_MODELS_DIR) + "/X/Testwuson.X";
    if (!QFileInfo::exists(wuson)) QSKIP("assimp-testmodels is not installed");
    QTemporaryDir dir;
    const Result r = runCli({"convert", "--rate", "10", wuson, dir.filePath("wuson.basemesh")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QByteArray walk = readAll(dir.filePath("Wuson_Walk.animation"));
    QCOMPARE(walk.left(walk.indexOf('\n')), QByteArray("37 37 10"));
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

// A clip that scales its bone: the seed-formula backends (rigid, lbs-seed) cannot deform it
// exactly and refuse with core::acceptsClip()'s message; the matrix palette deforms it (the
// triangle doubles by 1 s).
void TestCliClips::seedBackendsRefuseScaledClips() {
#if SKIN_HAVE_IMPORT
    QTemporaryDir dir;
    const QString gltf = dir.filePath("grow.gltf");
    QVERIFY(scaled_gltf::writeFile(gltf, scaled_gltf::scaledTriangleGltf()));
    const QString out = dir.filePath("grow.obj");
    const Result palette = runCli({"skin", "--mesh", gltf, "--time", "1", "--once", "--backend",
                                   "cpu-lbs-palette", "--out", out});
    QVERIFY2(palette.exitCode == 0, qPrintable(palette.err));
    const QStringList first = vertexLines(out).value(0).split(' ');
    QVERIFY2(first.size() == 4 && std::abs(first[1].toDouble() - 2.0) < 1e-5,
             qPrintable(first.join(' ')));
    for (const char* backend : {"cpu-lbs-seed", "cpu-rigid"}) {
        const Result seed =
            runCli({"skin", "--mesh", gltf, "--time", "1", "--backend", backend, "--out", out});
        QCOMPARE(seed.exitCode, 2);
        QVERIFY2(seed.err.contains("assumes rigid joints, but clip 'Grow' scales joint 'bone'"),
                 qPrintable(seed.err));
    }
#if SKIN_HAVE_RENDER
    const Result render =
        runCli({"render", "--mesh", gltf, "--out", dir.filePath("grow.png")});  // gpu-lbs-seed
    QCOMPARE(render.exitCode, 2);
    QVERIFY2(render.err.contains("assumes rigid joints"), qPrintable(render.err));
#endif
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

// A BVH naming 1 of the figure's 7 joints (5 and Assimp's 2 end sites, all weighted) is refused
// with the counts and the rule, unless
// --allow-partial; a Mixamo-prefixed one matches by suggestion and needs nothing.
void TestCliClips::partialMappingNeedsAllowPartial() {
#if SKIN_HAVE_IMPORT
    QTemporaryDir dir;
    const QString figure = dir.filePath("figure.bvh"), partial = dir.filePath("partial.bvh"),
                  mixamo = dir.filePath("mixamo.bvh");
    QVERIFY(bvh_figure::write(figure, bvh_figure::kNames));
    QVERIFY(bvh_figure::write(partial, {"HIPS", "Tail", "Tail2", "Wing", "Wing2"}));
    QVERIFY(bvh_figure::write(mixamo, bvh_figure::prefixed("mixamorig:")));
    const QStringList args{
        "skin", "--mesh", figure, "--time", "0.15", "--out", dir.filePath("out.obj")};
    const Result refused = runCli(args + QStringList{"--anim", partial});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("partial.bvh: the joint mapping needs confirmation: 1 of 7 "
                                  "animated joints matched (14%)"),
             qPrintable(refused.err));
    QVERIFY(refused.err.contains("--allow-partial"));
    QVERIFY(refused.err.contains("mixamorig:Hips -> Hips"));  // the rule, with its example
    QVERIFY(refused.err.contains("character joints without a match"));
    const Result allowed = runCli(args + QStringList{"--anim", partial, "--allow-partial"});
    QVERIFY2(allowed.exitCode == 0, qPrintable(allowed.err));
    const Result suggested = runCli(args + QStringList{"--anim", mixamo});
    QVERIFY2(suggested.exitCode == 0, qPrintable(suggested.err));
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

// Two BVH files both hold a clip "Motion": the second is listed as "Motion (2)".
void TestCliClips::clipNamesAreMadeUnique() {
#if SKIN_HAVE_IMPORT
    QTemporaryDir dir;
    QVERIFY(bvh_figure::write(dir.filePath("a.bvh"), bvh_figure::kNames));
    QVERIFY(bvh_figure::write(dir.filePath("b.bvh"), bvh_figure::kNames));
    const Result r = runCli({"info", dir.filePath("a.bvh"), dir.filePath("b.bvh")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("a.bvh: animation 'Motion'\n"), qPrintable(r.out));
    QVERIFY2(r.out.contains("b.bvh: animation 'Motion (2)'\n"), qPrintable(r.out));
#else
    QSKIP("built without import/ (Assimp not found)");
#endif
}

QTEST_GUILESS_MAIN(TestCliClips)
#include "tst_cli_clips.moc"
