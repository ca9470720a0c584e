#pragma once
// Helpers of the inspector-view tests (Joint Inspector chain, Vertex dock, Curves dock):
// the shipped files, a shown main window with files loaded, and reading numbers back out
// of the text the views show.

#include <QApplication>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <QTest>
#include <QVector>
#include <memory>

#include "test_config.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"

namespace inspector_views {

inline QString shipped(const QString& file) {
    return QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + file;
}

inline QString fixture(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

// Every decimal number in `text`, in order ("-0.1234", "12", "1e-05").
inline QVector<double> numbers(const QString& text) {
    static const QRegularExpression number(
        QStringLiteral(R"([-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)"));
    QVector<double> out;
    for (auto it = number.globalMatch(text); it.hasNext();) out << it.next().captured().toDouble();
    return out;
}

// The numbers of the block of `text` that starts at the line `heading` (the next `count`
// numbers after it).
inline QVector<double> numbersAfter(const QString& text, const QString& heading, int count) {
    const qsizetype at = text.indexOf(heading);
    if (at < 0) return {};
    return numbers(text.mid(at + heading.size())).mid(0, count);
}

// Closes the import report and any other window a load opened beside `window`.
inline void closeOtherWindows(const QWidget* window) {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (w != window && w->isWindow() && w->isVisible()) w->close();
}

// A shown, active main window with `files` loaded and its first frame drawn (nullptr on
// failure, with a warning saying why).
inline std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files,
                                                  QSize size = {1280, 860}) {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(size);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    QApplication::setActiveWindow(window.get());
    if (!files.isEmpty()) {
        window->openFiles(files);
        if (!window->session()->document()->waitForIdle(120000) ||
            !window->session()->document()->hasCharacter()) {
            qWarning("could not load %s", qPrintable(files.join(' ')));
            return nullptr;
        }
    }
    closeOtherWindows(window.get());
    const QImage first = window->viewport()->grabFramebuffer();
    if (first.isNull() || !window->viewport()->errorString().isEmpty()) {
        qWarning("viewport: %s", qPrintable(window->viewport()->errorString()));
        return nullptr;
    }
    return window;
}

}  // namespace inspector_views
