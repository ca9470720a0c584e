#pragma once
// Runs skinspect-cli (SKIN_CLI_PATH, set per test target) and collects what it printed,
// for the end-to-end CLI tests.

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QtTest>

#include "test_config.h"

namespace cli_runner {

struct Result {
    int exitCode = -1;  // -2 when the process crashed
    QString out;
    QString err;
};

inline Result runCli(const QStringList& args,
                     const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(SKIN_CLI_PATH, args);
    if (!p.waitForFinished(120000)) qFatal("skinspect-cli did not finish");
    Result r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

// tests/data/<name>
inline QString data(const char* name) {
    return QString(SKIN_TEST_DATA_DIR) + "/" + name;
}

}  // namespace cli_runner
