#pragma once
// For the Document and Session tests: the fixtures' paths and the arm opened with its clip.

#include <QSignalSpy>
#include <QString>

#include "test_config.h"
#include "ui/document.h"

inline QString data(const char* file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + QLatin1String(file);
}
#if SKIN_HAVE_IMPORT
inline QString model(const QString& file) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + file;
}
#endif

// Opens the arm with its bend clip and waits for the result.
inline bool openArm(ui::Document& document) {
    QSignalSpy ok(&document, &ui::Document::loadSucceeded);
    document.openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    return document.waitForIdle() && ok.count() == 1;
}
