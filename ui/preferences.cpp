#include "ui/preferences.h"

#include <QFileInfo>
#include <QStandardPaths>

namespace ui::prefs {
namespace {

QString saveKey(SaveKind kind) {
    switch (kind) {
        case SaveKind::Screenshot:
            return QStringLiteral("files/saveDirectory/screenshot");
        case SaveKind::DeformedMesh:
            return QStringLiteral("files/saveDirectory/deformedMesh");
        case SaveKind::Gltf:
            return QStringLiteral("files/saveDirectory/gltf");
        case SaveKind::BenchmarkCsv:
            return QStringLiteral("files/saveDirectory/benchmarkCsv");
        case SaveKind::Pose:
            return QStringLiteral("files/saveDirectory/pose");
    }
    return QStringLiteral("files/saveDirectory/other");
}

}  // namespace

QString saveDirectory(SaveKind kind) {
    const QString last = QSettings().value(saveKey(kind)).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (!documents.isEmpty() && QFileInfo(documents).isDir()) return documents;
    return QStandardPaths::writableLocation(QStandardPaths::HomeLocation);
}

void rememberSaveDirectory(SaveKind kind, const QString& savedFile) {
    QSettings().setValue(saveKey(kind), QFileInfo(savedFile).absolutePath());
}

}  // namespace ui::prefs
