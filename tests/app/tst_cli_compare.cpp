// skinspect-cli's analysis commands on CPU backends, end to end: `compare` (one time and
// --scan, text and JSON) checked against the double-precision references of the two
// methods computed here from the shipped files; `info --joint` against the skeleton file's
// bone direction; `check --anim`'s collapse notes under linear blend and dual quaternions.
// The GPU side of compare is tests/render/tst_cli_compare_gl.cpp.

#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "cli_runner.h"
#include "core/animation.h"
#include "core/character.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning/dqs.h"
#include "core/skinning/seed_form.h"
#include "scaled_gltf.h"
#include "test_config.h"

namespace {

using cli_runner::Result;
using cli_runner::runCli;

QString shipped(const char* path) {
    return QString(SKIN_SHIPPED_DATA_DIR) + "/" + path;
}
const QString kMesh = shipped("mesh/body.basemesh");
const QString kTwist = shipped("anim/twist.animation");
const QString kWalk = shipped("anim/walk.animation");

// The number after `label` in `text` ("max 1.5 mm" -> 1.5); NaN when absent.
double numberAfter(const QString& text, const QString& label) {
    const QRegularExpression re(QRegularExpression::escape(label) + "\\s*(-?[0-9.e+-]+)");
    const QRegularExpressionMatch m = re.match(text);
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

// The count of "K of N vertices above" in a stats line; -1 when absent.
int aboveCount(const QString& line) {
    const QRegularExpressionMatch m =
        QRegularExpression("(\\d+) of \\d+ vertices above").match(line);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

// The "P % of model size" figure of a stats line; NaN when absent.
double percentOfSize(const QString& line) {
    const QRegularExpressionMatch m =
        QRegularExpression("([0-9.e+-]+) % of model size").match(line);
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

QStringList linesStartingWith(const QString& text, const QString& prefix) {
    QStringList out;
    for (const QString& line : text.split('\n'))
        if (line.startsWith(prefix)) out << line;
    return out;
}

Result compare(const QStringList& extra) {
    return runCli(QStringList{"compare", "--mesh", kMesh} + extra);
}

// The shipped character and a clip, read by the core (independent of the CLI's printing).
struct Shipped {
    core::Character character;
    core::Animation clip;
};

std::optional<Shipped> loadShipped(const QString& clipPath) {
    core::Report report;
    std::optional<core::Character> c = core::loadCharacter(kMesh.toStdString(), report);
    if (!c) return std::nullopt;
    std::optional<core::Animation> a = core::io::readAnimationFile(
        clipPath.toStdString(), c->skeleton.jointCount(), report, c->skeleton.parents());
    if (!a) return std::nullopt;
    return Shipped{std::move(*c), std::move(*a)};
}

// Per-vertex |LBS - DQS| in double (the methods' references) at `time`.
std::vector<double> referenceDistances(const Shipped& s, double time) {
    core::Pose pose;
    core::sample(s.clip, time, {}, pose);
    std::vector<glm::dvec3> lbs, dqs;
    core::kLbsSeedMethod.reference(s.character, pose, lbs, nullptr);
    core::kDqsMethod.reference(s.character, pose, dqs, nullptr);
    std::vector<double> d(lbs.size());
    for (size_t i = 0; i < d.size(); ++i) d[i] = glm::length(lbs[i] - dqs[i]);
    return d;
}

// Float backends against double references: the conformance test allows 1e-5 x model
// size; on this character the two agree far closer. Millimetres.
constexpr double kFloatToleranceMm = 0.01;

// True when `vertex` has a non-zero weight on a forearm joint or its twist joint.
bool onForearm(const core::Character& c, int vertex) {
    for (const core::Influence& inf : c.mesh.influences(vertex)) {
        const std::string& name = c.skeleton.name(static_cast<int>(inf.joint));
        if (inf.weight > 0.0f && name.rfind("forearm", 0) == 0) return true;
    }
    return false;
}

}  // namespace

class TestCliCompare : public QObject {
    Q_OBJECT
private slots:
    void usageErrors_data();
    void usageErrors();
    void seedBackendRefusesScaledClip();
    void sameBackendTwiceIsZero();
    void lbsVsDqsMatchesReferences();
    void jsonMatchesText();
    void spacesAgreeAtKeysOnly();
    void thresholdCounts();
    void scanVisitsEveryScanTime();
    void infoJointShowsTheTwist();
    void infoJointUnknownNameSuggests();
    void checkListsForearmsUnderLinearBlend();
    void checkUnderDqsListsNone();
    void checkFallsBackToPaletteForScaledClips();
};

void TestCliCompare::usageErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList ab{"--a", "cpu-lbs-seed", "--b", "cpu-dqs"};
    QTest::newRow("no-b") << QStringList{"--anim", kTwist, "--a", "cpu-dqs"} << "are required";
    QTest::newRow("unknown-backend")
        << QStringList{"--a", "cpu-nope", "--b", "cpu-dqs"} << "unknown backend 'cpu-nope'";
    QTest::newRow("time-and-scan")
        << QStringList{"--anim", kTwist, "--time", "1", "--scan"} + ab << "exclude each other";
    QTest::newRow("scan-without-clip") << QStringList{"--scan"} + ab << "--scan needs a clip";
    QTest::newRow("bad-space") << QStringList{"--a-space", "global"} + ab << "--a-space";
    QTest::newRow("bad-interp") << QStringList{"--interp", "slerp"} + ab << "--interp";
    QTest::newRow("bad-threshold") << QStringList{"--threshold", "-1"} + ab << "--threshold";
    QTest::newRow("unknown-clip") << QStringList{"--anim", kTwist, "--clip", "run"} + ab
                                  << "no clip 'run'";
    QTest::newRow("missing-anim") << QStringList{"--anim", "nope.animation"} + ab << "nope";
}

void TestCliCompare::usageErrors() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = compare(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.out.isEmpty());
}

void TestCliCompare::seedBackendRefusesScaledClip() {
#if SKIN_HAVE_IMPORT
    QTemporaryDir dir;
    const QString gltf = dir.filePath("grow.gltf");
    QVERIFY(scaled_gltf::writeFile(gltf, scaled_gltf::scaledTriangleGltf()));
    const QStringList common{"compare", "--mesh", gltf, "--time", "1", "--once"};
    const Result refused = runCli(common + QStringList{"--a", "cpu-lbs-seed", "--b", "cpu-dqs"});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("scale"), qPrintable(refused.err));
    // The palette and DQS both handle the scale: the bone doubles, the triangle with it.
    const Result ok = runCli(common + QStringList{"--a", "cpu-lbs-palette", "--b", "cpu-dqs"});
    QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
    QVERIFY2(numberAfter(ok.out, "max") < 1e-3, qPrintable(ok.out));
#else
    QSKIP("built without import/ (no file with a scaled joint in the seed formats)");
#endif
}

void TestCliCompare::sameBackendTwiceIsZero() {
    const Result r =
        compare({"--anim", kTwist, "--time", "2", "--a", "cpu-lbs-seed", "--b", "cpu-lbs-seed"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QCOMPARE(linesStartingWith(r.out, "time ").size(), qsizetype(1));
    QCOMPARE(numberAfter(r.out, "max"), 0.0);
    QCOMPARE(numberAfter(r.out, "RMS"), 0.0);
    QVERIFY2(r.out.contains(" 0 of 24327 vertices above 1 mm"), qPrintable(r.out));
}

// At the full twist (t = 2 s) linear blend collapses the forearms and DQS does not: the
// CLI's figures are those of the two methods' double references, to float precision.
void TestCliCompare::lbsVsDqsMatchesReferences() {
    const std::optional<Shipped> s = loadShipped(kTwist);
    QVERIFY(s);
    const std::vector<double> d = referenceDistances(*s, 2.0);
    const double refMax = *std::max_element(d.begin(), d.end());
    double squares = 0.0;
    for (double x : d) squares += x * x;
    const double refRms = std::sqrt(squares / double(d.size()));

    const Result r =
        compare({"--anim", kTwist, "--time", "2", "--a", "cpu-lbs-seed", "--b", "cpu-dqs"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const double maxMm = numberAfter(r.out, "max"), rmsMm = numberAfter(r.out, "RMS");
    QVERIFY2(maxMm > 10.0, qPrintable(r.out));  // centimetres: a visible collapse
    QVERIFY2(std::abs(maxMm - refMax * 1000.0) < kFloatToleranceMm, qPrintable(r.out));
    QVERIFY2(std::abs(rmsMm - refRms * 1000.0) < kFloatToleranceMm, qPrintable(r.out));
    const int worst = int(numberAfter(r.out, "worst vertex"));
    QVERIFY(worst >= 0 && worst < int(d.size()));
    QVERIFY2(std::abs(d[size_t(worst)] * 1000.0 - maxMm) < kFloatToleranceMm, qPrintable(r.out));
    QVERIFY2(onForearm(s->character, worst), qPrintable(r.out));
    const double percent = 100.0 * refMax / double(s->character.mesh.size());
    QVERIFY2(std::abs(percentOfSize(r.out) - percent) < 1e-3, qPrintable(r.out));
}

void TestCliCompare::jsonMatchesText() {
    const QStringList args{"--anim", kTwist,         "--time", "1.5",
                           "--a",    "cpu-lbs-seed", "--b",    "cpu-dqs"};
    const Result text = compare(args);
    const Result json = compare(args + QStringList{"--json"});
    QVERIFY2(text.exitCode == 0 && json.exitCode == 0, qPrintable(text.err + json.err));
    QJsonParseError error;
    const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(json.out));
    QCOMPARE(o["clip"].toString(), QString("twist"));
    QCOMPARE(o["a"].toObject()["backend"].toString(), QString("cpu-lbs-seed"));
    QCOMPARE(o["b"].toObject()["method"].toString(), QString("dqs"));
    QCOMPARE(o["vertices"].toInt(), 24327);
    QCOMPARE(o["time"].toDouble(), 1.5);
    QVERIFY(o["maxMm"].toDouble() > 1.0);
    QVERIFY(std::abs(o["maxMm"].toDouble() - numberAfter(text.out, "max")) < 1e-6);
    QVERIFY(std::abs(o["rmsMm"].toDouble() - numberAfter(text.out, "RMS")) < 1e-6);
    QCOMPARE(o["worstVertex"].toInt(), int(numberAfter(text.out, "worst vertex")));
    QCOMPARE(o["aboveThreshold"].toInt(), aboveCount(text.out));
    QVERIFY(std::abs(o["percentOfSize"].toDouble() - percentOfSize(text.out)) < 1e-3);
}

// Local and world-space interpolation agree at every key and differ between keys
// (sampling.h); each side samples with its own space.
void TestCliCompare::spacesAgreeAtKeysOnly() {
    const QStringList common{"--anim", kWalk,          "--a",       "cpu-lbs-seed",
                             "--b",    "cpu-lbs-seed", "--b-space", "world"};
    const Result atKey = compare(common + QStringList{"--time", "0.4"});
    const Result between = compare(common + QStringList{"--time", "0.42"});
    QVERIFY2(atKey.exitCode == 0 && between.exitCode == 0, qPrintable(atKey.err + between.err));
    QCOMPARE(numberAfter(atKey.out, "max"), 0.0);
    QVERIFY2(numberAfter(between.out, "max") > 0.01, qPrintable(between.out));
}

// The count above the threshold against the references' distances (vertices within the
// float tolerance of the threshold may fall either side).
void TestCliCompare::thresholdCounts() {
    const std::optional<Shipped> s = loadShipped(kTwist);
    QVERIFY(s);
    const std::vector<double> d = referenceDistances(*s, 2.0);
    for (double mm : {0.5, 5.0, 40.0, 1000.0}) {
        int surely = 0, maybe = 0;
        for (double x : d) {
            surely += x * 1000.0 > mm + kFloatToleranceMm;
            maybe += std::abs(x * 1000.0 - mm) <= kFloatToleranceMm;
        }
        const Result r = compare({"--anim", kTwist, "--time", "2", "--a", "cpu-lbs-seed", "--b",
                                  "cpu-dqs", "--threshold", QString::number(mm)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const int above = aboveCount(r.out);
        QVERIFY2(above >= surely && above <= surely + maybe, qPrintable(r.out));
        QVERIFY2(r.out.contains(QString("vertices above %1 mm").arg(mm)), qPrintable(r.out));
    }
}

// twist: 100 keys at 25 per second, looping: 100 keys + 99 mid-keys + the mid-point of the
// last -> first blend = 200 times, ascending; the summary is the lines' own maximum and RMS.
void TestCliCompare::scanVisitsEveryScanTime() {
    const QStringList args{"--anim", kTwist, "--scan", "--a", "cpu-lbs-seed", "--b", "cpu-dqs"};
    const Result r = compare(args);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QStringList lines = linesStartingWith(r.out, "time ");
    QCOMPARE(lines.size(), qsizetype(200));
    double previous = -1.0, worst = 0.0, worstTime = -1.0, squares = 0.0;
    for (const QString& line : lines) {
        const double t = numberAfter(line, "time"), m = numberAfter(line, "max");
        QVERIFY2(t > previous, qPrintable(line));
        previous = t;
        if (m > worst) {
            worst = m;
            worstTime = t;
        }
        squares += std::pow(numberAfter(line, "RMS"), 2);
    }
    QCOMPARE(numberAfter(lines.first(), "time"), 0.0);
    QCOMPARE(numberAfter(lines.last(), "time"), 3.98);
    const QString overall = linesStartingWith(r.out, "overall:").value(0);
    QCOMPARE(numberAfter(overall, "max"), worst);
    QCOMPARE(numberAfter(overall, "at"), worstTime);
    QVERIFY2(std::abs(numberAfter(overall, "RMS") - std::sqrt(squares / 200.0)) < 2e-6,
             qPrintable(overall));
    QVERIFY2(std::abs(worstTime - 2.0) < 0.1, qPrintable(overall));  // the full twist
    const qsizetype a = r.out.indexOf("collapse under A"), b = r.out.indexOf("collapse under B");
    QVERIFY2(a >= 0 && b > a, qPrintable(r.out));
    const QString underA = r.out.mid(a, b - a), underB = r.out.mid(b);
    QVERIFY2(underA.contains("forearm_l: twist 180.0 deg") &&
                 underA.contains("forearm_r: twist 180.0 deg"),
             qPrintable(underA));
    QVERIFY2(underB.contains("): none"), qPrintable(underB));

    const Result json = compare(args + QStringList{"--json"});
    QVERIFY2(json.exitCode == 0, qPrintable(json.err));
    const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
    QCOMPARE(o["times"].toArray().size(), qsizetype(200));
    QVERIFY(std::abs(o["summary"].toObject()["maxMm"].toDouble() - worst) < 1e-6);
    QCOMPARE(o["collapseB"].toArray().size(), qsizetype(0));
    QStringList joints;
    for (const QJsonValue& f : o["collapseA"].toArray())
        if (f.toObject()["kind"].toString() == "twist") joints << f.toObject()["joint"].toString();
    QCOMPARE(joints, (QStringList{"forearm_l", "forearm_r"}));
}

// At 2 s the twist clip has turned forearm_l half a turn about its own bone axis: the local
// rotation is (w 0, axis along the bone) and the twist +-180. The bone axis comes from the
// skeleton file (forearm_l towards its children) in forearm_l's bind frame.
void TestCliCompare::infoJointShowsTheTwist() {
    const std::optional<Shipped> s = loadShipped(kTwist);
    QVERIFY(s);
    const core::Character& c = s->character;
    const int joint = c.skeleton.findJoint("forearm_l");
    QVERIFY(joint >= 0 && !c.skeleton.children(joint).empty());
    glm::dvec3 worldDir(0.0);  // twist.h: the mean direction to the children, each weighted one
    for (int child : c.skeleton.children(joint))
        worldDir += glm::normalize(glm::dvec3(c.bindPose.positions[size_t(child)]) -
                                   glm::dvec3(c.bindPose.positions[size_t(joint)]));
    worldDir = glm::normalize(worldDir);
    const glm::dvec3 axis =
        glm::conjugate(glm::dquat(c.bindPose.orientations[size_t(joint)])) * worldDir;

    const Result r = runCli({"info", kMesh, kTwist, "--joint", "forearm_l", "--time", "2"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QStringList rotation =
        linesStartingWith(r.out, "  rotation").value(0).split(' ', Qt::SkipEmptyParts);
    QVERIFY2(rotation.size() >= 5, qPrintable(r.out));  // "rotation w x y z (w x y z)"
    const double w = rotation[1].toDouble();
    const glm::dvec3 xyz(rotation[2].toDouble(), rotation[3].toDouble(), rotation[4].toDouble());
    QVERIFY2(std::abs(w) < 1e-4, qPrintable(r.out));  // half a turn
    QVERIFY2(std::abs(std::abs(glm::dot(xyz, axis)) - 1.0) < 1e-4, qPrintable(r.out));
    const double twist = numberAfter(r.out, "relative to the bind pose):");
    QVERIFY2(std::abs(std::abs(twist) - 180.0) < 0.1, qPrintable(r.out));
    QVERIFY(!r.out.contains("dual quaternion"));  // only with --dqs

    // The same joint by index, through --anim, at the start: no twist; --dqs adds the block.
    const Result start = runCli({"info", kMesh, "--anim", kTwist, "--joint", QString::number(joint),
                                 "--time", "0", "--dqs"});
    QVERIFY2(start.exitCode == 0, qPrintable(start.err));
    QVERIFY2(std::abs(numberAfter(start.out, "relative to the bind pose):")) < 0.01,
             qPrintable(start.out));
    QVERIFY2(start.out.contains("dual quaternion"), qPrintable(start.out));
}

void TestCliCompare::infoJointUnknownNameSuggests() {
    const Result r = runCli({"info", kMesh, "--joint", "forearm"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("no joint 'forearm'") && r.err.contains("forearm_l") &&
                 r.err.contains("forearm_twist_r") && !r.err.contains("upperarm_l"),
             qPrintable(r.err));
    const Result none = runCli({"info", kMesh, "--joint", "tentacle"});
    QCOMPARE(none.exitCode, 2);
    QVERIFY2(none.err.contains("no joint name contains 'tentacle'"), qPrintable(none.err));
    const Result noJoint = runCli({"info", kMesh, "--time", "1"});
    QCOMPARE(noJoint.exitCode, 2);
    QVERIFY2(noJoint.err.contains("need --joint"), qPrintable(noJoint.err));
}

// The notes leave the exit code as check gives it without --anim (the files are clean: 0).
void TestCliCompare::checkListsForearmsUnderLinearBlend() {
    const Result plain = runCli({"check", kMesh, kTwist});
    const Result r = runCli({"check", "--anim", kTwist, kMesh});
    QCOMPARE(plain.exitCode, 0);
    QCOMPARE(r.exitCode, plain.exitCode);
    QVERIFY2(r.out.contains("collapse under cpu-lbs-seed (linear blend"), qPrintable(r.out));
    QVERIFY2(r.out.contains("forearm_l: twist 180.0 deg at 2.000 s") &&
                 r.out.contains("forearm_r: twist 180.0 deg at 2.000 s"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("at 200 scan times"), qPrintable(r.out));
    QVERIFY2(r.out.contains("0 errors, 0 warnings"), qPrintable(r.out));

    const Result json = runCli({"check", "--json", "--anim", kTwist, kMesh});
    QCOMPARE(json.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
    const QJsonObject notes = o["clipNotes"].toArray().at(0).toObject();
    QCOMPARE(notes["backend"].toString(), QString("cpu-lbs-seed"));
    QVERIFY(notes["collapse"].toArray().size() >= 2);
    QCOMPARE(o["warnings"].toInt(), 0);
}

void TestCliCompare::checkUnderDqsListsNone() {
    const Result r = runCli({"check", "--anim", kTwist, kMesh, "--backend", "cpu-dqs"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("collapse under cpu-dqs (dual quaternion skinning) at 200 scan times: "
                            "none"),
             qPrintable(r.out));
    QVERIFY2(!r.out.contains("forearm_l:"), qPrintable(r.out));
    const Result unknown = runCli({"check", "--anim", kTwist, kMesh, "--backend", "cpu-nope"});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY2(unknown.err.contains("unknown backend 'cpu-nope'"), qPrintable(unknown.err));
    const Result noAnim = runCli({"check", kMesh, "--backend", "cpu-dqs"});
    QCOMPARE(noAnim.exitCode, 2);
    QVERIFY2(noAnim.err.contains("need --anim"), qPrintable(noAnim.err));
}

// A clip that scales a joint is refused by the seed formula: the notes take the palette.
void TestCliCompare::checkFallsBackToPaletteForScaledClips() {
#if SKIN_HAVE_IMPORT
    QTemporaryDir dir;
    const QString gltf = dir.filePath("grow.gltf");
    QVERIFY(scaled_gltf::writeFile(gltf, scaled_gltf::scaledTriangleGltf()));
    const Result r = runCli({"check", gltf, "--anim", gltf});
    QVERIFY2(r.out.contains("collapse under cpu-lbs-palette"), qPrintable(r.out));
    QCOMPARE(r.exitCode, runCli({"check", gltf, gltf}).exitCode);
    const Result seed = runCli({"check", gltf, "--anim", gltf, "--backend", "cpu-lbs-seed"});
    QCOMPARE(seed.exitCode, 2);
    QVERIFY2(seed.err.contains("scale"), qPrintable(seed.err));
#else
    QSKIP("built without import/ (no file with a scaled joint in the seed formats)");
#endif
}

QTEST_GUILESS_MAIN(TestCliCompare)
#include "tst_cli_compare.moc"
