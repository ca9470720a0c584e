#pragma once
// For the Compare tests: a copy of the arm fixture whose influences no longer agree on one
// bind position per vertex (slot 0's local x moved by 0.3 m), so the bind-position-form
// methods (dual quaternions, matrix palette) refuse it while the seed formula still deforms
// it: a backend's refusal, as the Compare panel must show it.

#include <QFile>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include "test_config.h"

// Writes scattered.basemesh and scattered.skeleton into `dir`; returns the mesh path, or
// an empty string when the fixture cannot be read or written.
inline QString writeScatteredArm(const QTemporaryDir& dir) {
    QFile mesh(QStringLiteral(SKIN_TEST_DATA_DIR "/arm.basemesh"));
    if (!mesh.open(QIODevice::ReadOnly | QIODevice::Text)) return {};
    QStringList lines = QString::fromUtf8(mesh.readAll()).split('\n');
    // AOFF, a comment, the counts, then one line per vertex: x y z, four slots of
    // (joint weight lx ly lz), u v.
    const int vertices = lines.value(2).section(' ', 0, 0).toInt();
    for (int v = 0; v < vertices && 3 + v < lines.size(); ++v) {
        QStringList tokens = lines[3 + v].split(' ');
        if (tokens.size() < 6) return {};
        tokens[5] = QString::number(tokens[5].toDouble() + 0.3, 'g', 9);
        lines[3 + v] = tokens.join(' ');
    }
    QFile out(dir.filePath(QStringLiteral("scattered.basemesh")));
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text) ||
        out.write(lines.join('\n').toUtf8()) < 0)
        return {};
    out.close();
    const QString skeleton = dir.filePath(QStringLiteral("scattered.skeleton"));
    if (!QFile::copy(QStringLiteral(SKIN_TEST_DATA_DIR "/arm.skeleton"), skeleton)) return {};
    return out.fileName();
}
