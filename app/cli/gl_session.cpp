#include "app/cli/gl_session.h"

#include <QGuiApplication>
#include <QString>
#include <cstdlib>

#include "render/offscreen.h"

namespace cli {
namespace {

bool hasEnv(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

}  // namespace

bool ensureGuiApplication(std::string& error) {
    if (QGuiApplication::instance()) return true;
    // Qt's xcb/wayland plugins abort the process when they cannot connect; check first so
    // the user gets a sentence and exit code 2 instead of a core dump.
    if (!hasEnv("QT_QPA_PLATFORM") && !hasEnv("DISPLAY") && !hasEnv("WAYLAND_DISPLAY")) {
        error =
            "cannot create an OpenGL 3.3 context: no display (DISPLAY is not set); "
            "on a headless machine run under xvfb-run -a";
        return false;
    }
    static int argc = 1;
    static char name[] = "skinspect-cli";
    static char* argv[] = {name, nullptr};
    // Deliberately never deleted: destroying it from an exit handler runs after Qt's own
    // statics are gone (crash), and every GL object is released before the command returns.
    new QGuiApplication(argc, argv);
    return true;
}

std::unique_ptr<render::OffscreenContext> makeOffscreenContext(std::string& error) {
    if (!ensureGuiApplication(error)) return nullptr;
    auto context = std::make_unique<render::OffscreenContext>();
    QString why;
    if (!context->create(&why)) {
        error = why.toStdString();
        return nullptr;
    }
    return context;
}

}  // namespace cli
