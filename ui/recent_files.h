#pragma once
// The File ▸ Open Recent menu: the last files opened (meshes and animations), newest first,
// kept in QSettings under "recentFiles". Missing files are dropped when the menu opens.

#include <QObject>
#include <QStringList>

class QMenu;

namespace ui {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxFiles = 10;

    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    void add(const QString& path);
    QStringList files() const;
    void clear();

signals:
    void fileTriggered(const QString& path);

private:
    void rebuildMenu();
    void store(const QStringList& files) const;

    QMenu* m_menu;
};

}  // namespace ui
