#include "ui/recent_files.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <algorithm>

#include "ui/preferences.h"

namespace ui {

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), m_menu(menu) {
    connect(m_menu, &QMenu::aboutToShow, this, &RecentFiles::rebuildMenu);
    rebuildMenu();
}

QStringList RecentFiles::files() const {
    return prefs::read(prefs::kRecentFiles);
}

void RecentFiles::store(const QStringList& files) const {
    prefs::write(prefs::kRecentFiles, files);
}

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxFiles) list.removeLast();
    store(list);
    rebuildMenu();
}

void RecentFiles::clear() {
    store({});
    rebuildMenu();
}

void RecentFiles::rebuildMenu() {
    QStringList list = files();
    list.erase(std::remove_if(list.begin(), list.end(),
                              [](const QString& f) { return !QFileInfo::exists(f); }),
               list.end());
    m_menu->clear();
    for (int i = 0; i < list.size(); ++i) {
        const QString& path = list[i];
        const QString number = (i < 9 ? QStringLiteral("&") : QString()) + QString::number(i + 1);
        const QString text =
            QStringLiteral("%1  %2  (%3)")
                .arg(number)
                .arg(QFileInfo(path).fileName(), QDir::toNativeSeparators(QFileInfo(path).path()));
        QAction* action = m_menu->addAction(text);
        action->setToolTip(path);
        connect(action, &QAction::triggered, this, [this, path] { emit fileTriggered(path); });
    }
    if (list.isEmpty()) m_menu->addAction(tr("No recent files"))->setEnabled(false);
    m_menu->addSeparator();
    QAction* clearAction = m_menu->addAction(tr("Clear Recent Files"));
    clearAction->setEnabled(!list.isEmpty());
    connect(clearAction, &QAction::triggered, this, &RecentFiles::clear);
}

}  // namespace ui
