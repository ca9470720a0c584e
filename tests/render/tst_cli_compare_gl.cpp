// skinspect-cli compare and check --backend with GPU backends, end to end: the GPU side is
// what the GPU computed and read back (transform feedback, compute buffer), so CPU vs GPU
// of one method differs only by float rounding (< 0.1 mm on the 2.5 m character) while
// the collapse findings agree; without a display the GPU side is a clear error (exit 2).

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QtTest>

#include "cli_runner.h"
#include "test_config.h"

namespace {

using cli_runner::Result;
using cli_runner::runCli;

QString shipped(const char* path) {
    return QString(SKIN_SHIPPED_DATA_DIR) + "/" + path;
}

bool displayPromised() {
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY");
}

Result scanJson(const char* clip, const char* a, const char* b) {
    return runCli({"compare", "--mesh", shipped("mesh/body.basemesh"), "--anim", shipped(clip),
                   "--a", a, "--b", b, "--scan", "--json"});
}

QStringList findingTexts(const QJsonArray& findings) {
    QStringList out;
    for (const QJsonValue& f : findings) out << f.toObject()["text"].toString();
    return out;
}

}  // namespace

class TstCliCompareGl : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        if (!displayPromised()) QSKIP("no display (DISPLAY unset): run under xvfb-run -a");
    }

    // Same method, two devices: within float rounding at every scan time, and the same
    // collapse findings from what each device deformed.
    void cpuVsGpuScan_data() {
        QTest::addColumn<QString>("clip");
        QTest::addColumn<QString>("cpu");
        QTest::addColumn<QString>("gpu");
        QTest::addColumn<int>("times");
        QTest::newRow("walk-seed") << "anim/walk.animation"
                                   << "cpu-lbs-seed"
                                   << "gpu-lbs-seed" << 100;
        QTest::newRow("twist-seed") << "anim/twist.animation"
                                    << "cpu-lbs-seed"
                                    << "gpu-lbs-seed" << 200;
        QTest::newRow("twist-compute") << "anim/twist.animation"
                                       << "cpu-lbs-palette"
                                       << "gpu-lbs-compute" << 200;
        QTest::newRow("twist-dqs") << "anim/twist.animation"
                                   << "cpu-dqs"
                                   << "gpu-dqs" << 200;
    }

    void cpuVsGpuScan() {
        QFETCH(QString, clip);
        QFETCH(QString, cpu);
        QFETCH(QString, gpu);
        QFETCH(int, times);
        const Result r = scanJson(qPrintable(clip), qPrintable(cpu), qPrintable(gpu));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(r.out));
        QCOMPARE(o["b"].toObject()["device"].toString(), QString("gpu"));
        QCOMPARE(o["times"].toArray().size(), qsizetype(times));
        const double maxMm = o["summary"].toObject()["maxMm"].toDouble();
        QVERIFY2(maxMm < 0.1, qPrintable(QString::number(maxMm)));  // 1e-4 m
        QCOMPARE(findingTexts(o["collapseB"].toArray()), findingTexts(o["collapseA"].toArray()));
    }

    // The GPU's own linear blend collapses the twisted forearms, as the CPU's does.
    void gpuShowsTheCollapse() {
        const Result r = scanJson("anim/twist.animation", "gpu-lbs-seed", "gpu-dqs");
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QStringList lbs = findingTexts(o["collapseA"].toArray());
        QVERIFY2(lbs.filter("forearm_l: twist 180.0 deg").size() == 1 &&
                     lbs.filter("forearm_r: twist 180.0 deg").size() == 1,
                 qPrintable(lbs.join('\n')));
        QVERIFY2(o["collapseB"].toArray().isEmpty(), qPrintable(r.out));
        QVERIFY(o["summary"].toObject()["maxMm"].toDouble() > 10.0);
    }

    void checkUnderGpuBackend() {
        const Result r = runCli({"check", shipped("mesh/body.basemesh"), "--anim",
                                 shipped("anim/twist.animation"), "--backend", "gpu-lbs-seed"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("collapse under gpu-lbs-seed") &&
                     r.out.contains("forearm_l: twist 180.0 deg at 2.000 s") &&
                     r.out.contains("forearm_r: twist 180.0 deg at 2.000 s"),
                 qPrintable(r.out));
    }

    void noDisplayIsAClearError() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
        const Result r = runCli({"compare", "--mesh", shipped("mesh/body.basemesh"), "--a",
                                 "cpu-lbs-seed", "--b", "gpu-lbs-seed"},
                                env);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("cannot create an OpenGL 3.3 context"), qPrintable(r.err));
        // CPU pairs need no display.
        const Result cpu = runCli({"compare", "--mesh", shipped("mesh/body.basemesh"), "--a",
                                   "cpu-lbs-seed", "--b", "cpu-dqs"},
                                  env);
        QVERIFY2(cpu.exitCode == 0, qPrintable(cpu.err));
    }
};

QTEST_GUILESS_MAIN(TstCliCompareGl)
#include "tst_cli_compare_gl.moc"
