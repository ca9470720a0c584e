#pragma once
// For the window tests on the shipped character: the main window shown at 1280x800 with the
// body and its walk loaded.

#include <QString>
#include <QtTest>

#include "test_config.h"
#include "ui/main_window.h"
#include "ui/session.h"

inline QString shippedFile(const char* file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + QLatin1String(file);
}

// False when the window did not show or the files did not load.
inline bool showBodyWalking(ui::MainWindow& window) {
    window.resize(1280, 800);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    window.openFiles({shippedFile("mesh/body.basemesh"), shippedFile("anim/walk.animation")});
    return window.session()->document()->waitForIdle() &&
           window.session()->document()->hasCharacter();
}
