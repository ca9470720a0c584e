#pragma once
// What the inspector keeps between runs (QSettings), every key declared once, here, with its
// type and its default; nothing else in ui/ names a settings key.

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <QVariant>

namespace ui::prefs {

template <class T>
struct Key {
    const char* name;  // "group/key"
    T fallback;        // when the key is missing or holds something else
};

template <class T>
T read(const Key<T>& key) {
    const QVariant value = QSettings().value(QLatin1String(key.name));
    return value.isValid() && value.canConvert<T>() ? value.value<T>() : key.fallback;
}

template <class T>
void write(const Key<T>& key, const T& value) {
    QSettings().setValue(QLatin1String(key.name), QVariant::fromValue(value));
}

// The main window: QMainWindow::saveGeometry() and saveState() (empty: a fresh layout).
inline const Key<QByteArray> kWindowGeometry{"mainWindow/geometry", {}};
inline const Key<QByteArray> kWindowState{"mainWindow/state", {}};

// Files
inline const Key<QString> kOpenDirectory{"files/openDirectory", {}};  // last folder opened from
inline const Key<QStringList> kRecentFiles{"files/recent", {}};

// The kinds of file the inspector saves; each remembers the folder it was last saved to.
enum class SaveKind { Screenshot, DeformedMesh, Gltf, BenchmarkCsv, Pose };

// The folder a save dialog of `kind` starts in: where that kind was last saved, else the
// user's documents folder (home where there is none). Never the folder files were opened from.
QString saveDirectory(SaveKind kind);
// Remembers the folder of `savedFile` for `kind`.
void rememberSaveDirectory(SaveKind kind, const QString& savedFile);

// View
inline const Key<bool> kShowSkeleton{"view/skeleton", true};
// The orientation aids (ViewOverlays); the defaults are ViewOverlays' own.
inline const Key<bool> kShowGrid{"view/grid", true};
inline const Key<bool> kShowAxisGizmo{"view/axisGizmo", true};
inline const Key<bool> kShowJointAxes{"view/jointAxes", false};
inline const Key<bool> kShowJointNames{"view/jointNames", false};
inline const Key<int> kDisplayMode{"view/displayMode", 0};  // Session::DisplayMode
inline const Key<bool> kVsync{"view/vsync", true};
inline const Key<int> kAntialiasing{"view/antialiasing", -1};  // ViewportState::kAutoAntialiasing
inline const Key<QString> kBackend{"view/backend", QStringLiteral("gpu-lbs-seed")};

}  // namespace ui::prefs
