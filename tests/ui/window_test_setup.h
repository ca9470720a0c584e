#pragma once
// Test helper for the tests that open the real main window: keeps their QSettings in
// `settingsDir` (never the user's), under the application name `application`.

#include <QCoreApplication>
#include <QSettings>
#include <QString>
#include <QTemporaryDir>

inline void isolateWindowSettings(const QTemporaryDir& settingsDir, const QString& application) {
    QCoreApplication::setOrganizationName(QStringLiteral("SkinspectTests"));
    QCoreApplication::setApplicationName(application);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
}
