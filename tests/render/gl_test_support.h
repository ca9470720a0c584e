#pragma once
// Shared by the OpenGL tests in tests/render/ (label gl).
//
// They must run, never skip, where a display exists (CI runs them under xvfb-run with
// Mesa llvmpipe): there a context that cannot be made is a failure. Only without any
// display (a bare local shell) do they QSKIP, with the reason. Qt's xcb plugin aborts when
// it cannot connect, so without a display the main() below picks the "offscreen" platform
// first (it builds QGuiApplication but offers no OpenGL here), and the skip happens in
// initTestCase().

#include <QGuiApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QtTest>

#include <cstdlib>
#include <optional>
#include <string>
#include "render/gpu_methods.h"

#include "core/character.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "render/offscreen.h"
#include "test_config.h"

namespace gltest {

inline bool hasEnv(const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
}

// True when the environment promises a display: GL must then work.
inline bool& displayPromised() {
    static bool promised = false;
    return promised;
}

inline void preparePlatform() {
    displayPromised() = hasEnv("DISPLAY") || hasEnv("WAYLAND_DISPLAY") || hasEnv("QT_QPA_PLATFORM");
    if (!displayPromised()) qputenv("QT_QPA_PLATFORM", "offscreen");
}

// The arm fixture (tests/data/arm.basemesh) and its bend clip sampled at `time`: what the
// image tests draw. False, with the readers' messages in *why, when a file does not read.
inline bool loadBentArm(double time, std::optional<core::Character>& arm, core::Pose& pose,
                        std::string* why) {
    core::Report report;
    arm = core::loadCharacter(std::string(SKIN_TEST_DATA_DIR) + "/arm.basemesh", report);
    if (arm) {
        const auto clip =
            core::io::readAnimationFile(std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation",
                                        arm->skeleton.jointCount(), report);
        if (clip) {
            core::sample(*clip, time, {}, pose);
            return true;
        }
    }
    if (why) *why = report.text();
    return false;
}

}  // namespace gltest

// Creates `context` (a render::OffscreenContext) or fails / skips as described above.
#define SKIN_REQUIRE_GL(context)                                                                 \
    do {                                                                                         \
        QString glError_;                                                                        \
        if (!(context).create(&glError_)) {                                                      \
            if (gltest::displayPromised()) QFAIL(qPrintable(glError_));                          \
            QSKIP(qPrintable("no display (DISPLAY unset; run under xvfb-run -a): " + glError_)); \
        }                                                                                        \
    } while (0)

// gpu-lbs-compute needs OpenGL 4.3. Mesa llvmpipe (CI under Xvfb) has 4.5, so there a
// context without it is a failure; on a real 3.3-only driver the compute rows skip, saying so.
#define SKIN_REQUIRE_COMPUTE_FOR(backend)                                                          \
    do {                                                                                           \
        QOpenGLContext* ctx_ = QOpenGLContext::currentContext();                                   \
        const render::GpuMethodRow* row_ =                                                         \
            render::findGpuMethodRow(QString(backend).toStdString());                              \
        if (row_ && row_->glVersion >= 43 && ctx_ && ctx_->format().version() < qMakePair(4, 3)) { \
            const QByteArray renderer_(                                                            \
                reinterpret_cast<const char*>(ctx_->functions()->glGetString(GL_RENDERER)));       \
            if (renderer_.contains("llvmpipe"))                                                    \
                QFAIL("llvmpipe without OpenGL 4.3: the 4.3 request failed");                      \
            QSKIP(qPrintable(QString(backend) + " needs OpenGL 4.3; this driver (" + renderer_ +   \
                             ") gives less"));                                                     \
        }                                                                                          \
    } while (0)

#define SKIN_GL_TEST_MAIN(TestClass)            \
    int main(int argc, char** argv) {           \
        gltest::preparePlatform();              \
        QGuiApplication app(argc, argv);        \
        TestClass test;                         \
        QTEST_SET_MAIN_SOURCE_PATH              \
        return QTest::qExec(&test, argc, argv); \
    }
