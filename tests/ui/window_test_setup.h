#pragma once
// Test helpers for the tests that open the real main window: their QSettings in
// `settingsDir` (never the user's), and their main().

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

// main() of a window test: without any display it starts on the offscreen platform so that
// initTestCase() can skip with a reason instead of QApplication aborting (CI runs under
// xvfb-run: no skip there); the viewport's surface format is the default one.
#define SKIN_WINDOW_TEST_MAIN(TestClass)                                       \
    int main(int argc, char** argv) {                                          \
        if (qEnvironmentVariableIsEmpty("DISPLAY") &&                          \
            qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&                  \
            qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))                    \
            qputenv("QT_QPA_PLATFORM", "offscreen");                           \
        QSurfaceFormat::setDefaultFormat(ui::ViewportWidget::surfaceFormat()); \
        QApplication app(argc, argv);                                          \
        TestClass test;                                                        \
        QTEST_SET_MAIN_SOURCE_PATH                                             \
        return QTest::qExec(&test, argc, argv);                                \
    }
