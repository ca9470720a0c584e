// skinspect-cli with OpenGL, end to end: `render` writes the image for every mode, `skin
// --backend gpu-lbs-seed` matches the CPU's OBJ, `backends` lists the GPU backend, and
// bad arguments or a missing display give a sentence and exit code 2 (never a crash).

#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"
#include "test_config.h"

namespace {

using cli_runner::data;
using cli_runner::Result;
using cli_runner::runCli;

bool displayPromised() {
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY");
}

}  // namespace

class TstCliRender : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        if (!displayPromised()) QSKIP("no display (DISPLAY unset): run under xvfb-run -a");
        QVERIFY(m_dir.isValid());
    }

    void backendsListsGpu() {
        const Result r = runCli({"backends"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("gpu-lbs-seed") && r.out.contains("cpu-lbs-seed"),
                 qPrintable(r.out));
    }

    void renderModes_data() {
        QTest::addColumn<QStringList>("extra");
        QTest::newRow("shaded") << QStringList{};
        QTest::newRow("wireframe-cpu")
            << QStringList{"--mode", "wireframe", "--backend", "cpu-lbs-seed"};
        QTest::newRow("weights-by-name") << QStringList{"--mode", "weights:elbow"};
        QTest::newRow("weights-by-index") << QStringList{"--mode", "weights:2"};
        QTest::newRow("dominant-skeleton")
            << QStringList{"--mode", "dominant", "--skeleton", "--select", "wrist"};
        QTest::newRow("orientation-aids")
            << QStringList{"--skeleton", "--grid", "--axis-gizmo", "--joint-axes", "--joint-names"};
        QTest::newRow("influences") << QStringList{"--mode", "influences"};
        QTest::newRow("weight-error") << QStringList{"--mode", "weight-error", "--timings"};
    }

    void renderModes() {
        QFETCH(QStringList, extra);
        const QString out = m_dir.filePath(QString(QTest::currentDataTag()) + ".png");
        const Result r = runCli(QStringList{"render", "--mesh", data("arm.basemesh"), "--anim",
                                            data("arm_bend.animation"), "--time", "0.3", "--size",
                                            "200x150", "--out", out} +
                                extra);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("wrote"), qPrintable(r.out));
        if (extra.contains("--timings")) QVERIFY2(r.out.contains("timings ("), qPrintable(r.out));
        const QImage image(out);
        QCOMPARE(image.size(), QSize(200, 150));
        int covered = 0;  // pixels that are not the background (the corner's colour)
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                covered += image.pixel(x, y) != image.pixel(0, 0);
        QVERIFY2(covered > image.width() * image.height() / 50,
                 qPrintable(QString::number(covered)));
    }

    void renderErrors_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString mesh = data("arm.basemesh");
        QTest::newRow("mode") << QStringList{"--mesh", mesh, "--mode", "xray", "--out", "x.png"}
                              << "unknown mode 'xray'";
        // The scalar mode draws a field the command line cannot give: refused, not grey.
        QTest::newRow("scalar-mode")
            << QStringList{"--mesh", mesh, "--mode", "scalar", "--out", "x.png"}
            << "unknown mode 'scalar'";
        QTest::newRow("joint") << QStringList{"--mesh",       mesh,    "--mode",
                                              "weights:knee", "--out", "x.png"}
                               << "no joint 'knee'";
        QTest::newRow("no-joint") << QStringList{"--mesh",  mesh,    "--mode",
                                                 "weights", "--out", "x.png"}
                                  << "weights:JOINT";
        QTest::newRow("size") << QStringList{"--mesh", mesh, "--size", "big", "--out", "x.png"}
                              << "expected WxH";
        QTest::newRow("backend") << QStringList{"--mesh", mesh,    "--backend",
                                                "warp",   "--out", "x.png"}
                                 << "unknown backend 'warp'";
        QTest::newRow("no-out") << QStringList{"--mesh", mesh} << "--mesh and --out are required";
        // Numbers that become ints or floats are range-checked before the conversion (a
        // float-to-int conversion out of range is undefined behaviour).
        const auto with = [&](const char* option, const char* value) {
            return QStringList{"--mesh", mesh, option, value, "--out", "x.png"};
        };
        QTest::newRow("samples-huge")
            << with("--samples", "1e30")
            << "--samples: expected a whole number from 0 to 32, got '1e30'";
        QTest::newRow("samples-fraction")
            << with("--samples", "2.5") << "--samples: expected a whole number from 0 to 32";
        QTest::newRow("samples-negative")
            << with("--samples", "-4") << "--samples: expected a whole number from 0 to 32";
        QTest::newRow("repeat-zero")
            << with("--repeat", "0")
            << "--repeat: expected a whole number from 1 to 100000, got '0'";
        QTest::newRow("repeat-huge") << with("--repeat", "4294967297")
                                     << "--repeat: expected a whole number from 1 to 100000";
        QTest::newRow("yaw-huge") << with("--yaw", "1e300")
                                  << "--yaw: expected a number from -1e+06 to 1e+06, got '1e300'";
        QTest::newRow("pitch-huge")
            << with("--pitch", "-1e39") << "--pitch: expected a number from";
    }

    void renderErrors() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = runCli(QStringList{"render"} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void noDisplayIsAClearError() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
        const Result r = runCli(
            {"render", "--mesh", data("arm.basemesh"), "--out", m_dir.filePath("n.png")}, env);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("cannot create an OpenGL 3.3 context"), qPrintable(r.err));
    }

    void gpuSkinMatchesCpuObj() {
        const QString gpu = m_dir.filePath("gpu.obj"), cpu = m_dir.filePath("cpu.obj");
        const QStringList common{
            "skin",   "--mesh", data("arm.basemesh"), "--anim", data("arm_bend.animation"),
            "--time", "0.23"};
        Result r = runCli(common + QStringList{"--backend", "gpu-lbs-seed", "--out", gpu});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        r = runCli(common + QStringList{"--backend", "cpu-lbs-seed", "--out", cpu});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QFile a(gpu), b(cpu);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QList<QByteArray> la = a.readAll().split('\n'), lb = b.readAll().split('\n');
        QCOMPARE(la.size(), lb.size());
        double worst = 0.0;
        for (qsizetype i = 0; i < la.size(); ++i) {
            if (!la[i].startsWith("v ") && !la[i].startsWith("vn ")) continue;
            const QList<QByteArray> ta = la[i].split(' '), tb = lb[i].split(' ');
            for (int k = 1; k < 4; ++k)
                worst = std::max(worst, std::abs(ta[k].toDouble() - tb[k].toDouble()));
        }
        QVERIFY2(worst < 3e-5, qPrintable(QString::number(worst)));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TstCliRender)
#include "tst_cli_render.moc"
