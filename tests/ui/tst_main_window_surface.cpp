// The viewport draws in a GL window of its own (ui::internal::ViewportSurface in a window
// container), so the window system's input arrives at that QWindow, not at the widget the
// other tests send events to. Here every kind of input is sent to the GL window the way the
// window system delivers it (QTest's QWindow overloads go through QGuiApplication, shortcut
// map included) and must do what it does on the widget: a click selects the joint under
// it, the wheel zooms, Esc clears the selection, a window shortcut (F, Frame Character)
// fires while the GL window has the focus, hovering a joint names it in a tooltip, and a
// file dropped on the GL window is opened.

#include <QApplication>
#include <QMimeData>
#include <QTemporaryDir>
#include <QToolTip>
#include <QtTest>

#include "test_config.h"
#include "ui/body_window.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

class TestMainWindowSurface : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void clickOnTheGlWindowSelectsTheJoint();
    void wheelOnTheGlWindowZooms();
    void escapeOnTheGlWindowClearsTheSelection();
    void windowShortcutFiresFromTheGlWindow();
    void hoverOnTheGlWindowNamesTheJoint();
    void fileDroppedOnTheGlWindowIsOpened();
    void grabShowsTheCurrentState();

private:
    QTemporaryDir m_settingsDir;
    std::unique_ptr<ui::MainWindow> m_window;
    QWindow* surface() const { return m_window->viewport()->surface(); }
    // A joint of the paused walk well inside the view, and where it is on the GL window.
    int m_joint = -1;
    QPoint m_jointAt;
};

void TestMainWindowSurface::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_surface"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindowSurface::init() {
    m_window = std::make_unique<ui::MainWindow>();
    QVERIFY(showBodyWalking(*m_window));
    ui::Session& session = *m_window->session();
    session.setPlaying(false);
    session.setTime(0.5);
    QVERIFY(!m_window->viewport()->grabFramebuffer().isNull());  // drawn, framed
    QVERIFY(surface() && surface()->isExposed());
    // The head (joint "head"): away from the other joints, inside the view.
    const core::Skeleton& skeleton = session.document()->character()->skeleton;
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.name(j) == "head") m_joint = j;
    QVERIFY(m_joint >= 0);
    const QPointF at = m_window->viewport()->jointPosition(m_joint);
    m_jointAt = at.toPoint();
    QVERIFY(surface()->geometry().contains(m_jointAt + surface()->position()));
    // The widget and its GL window cover the same rectangle: one coordinate system.
    QCOMPARE(surface()->size(), m_window->viewport()->size());
}

void TestMainWindowSurface::cleanup() {
    m_window.reset();
}

void TestMainWindowSurface::clickOnTheGlWindowSelectsTheJoint() {
    ui::Session& session = *m_window->session();
    QCOMPARE(session.selectedJoint(), -1);
    QTest::mouseClick(surface(), Qt::LeftButton, Qt::NoModifier, m_jointAt);
    QCOMPARE(session.selectedJoint(), m_joint);
}

void TestMainWindowSurface::wheelOnTheGlWindowZooms() {
    const float before = m_window->viewport()->camera().distance;
    const QPoint at = m_jointAt;
    QWheelEvent wheel(QPointF(at), QPointF(surface()->mapToGlobal(at)), QPoint(), QPoint(0, 240),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(surface(), &wheel);
    // Two notches in: the distance divided by 1.12 twice (ViewportWidget's zoom step).
    QVERIFY(std::abs(m_window->viewport()->camera().distance * 1.12f * 1.12f - before) <
            1e-3f * before);
}

void TestMainWindowSurface::escapeOnTheGlWindowClearsTheSelection() {
    ui::Session& session = *m_window->session();
    session.setSelectedJoint(m_joint);
    session.setSelectedVertex(100);
    QTest::keyClick(surface(), Qt::Key_Escape);
    QCOMPARE(session.selectedJoint(), -1);
    QCOMPARE(session.selectedVertex(), -1);
}

void TestMainWindowSurface::windowShortcutFiresFromTheGlWindow() {
    ui::ViewportWidget& view = *m_window->viewport();
    const float framed = view.camera().distance;
    render::OrbitCamera zoomed = view.camera();
    zoomed.distance = framed * 4.0f;
    view.setCamera(zoomed);
    surface()->requestActivate();
    QVERIFY(QTest::qWaitForWindowActive(surface()));
    QTest::keyClick(surface(), Qt::Key_F);  // View > Frame Character
    QVERIFY2(std::abs(view.camera().distance - framed) < 1e-3f * framed,
             qPrintable(
                 QStringLiteral("%1 after F, %2 framed").arg(view.camera().distance).arg(framed)));
}

void TestMainWindowSurface::hoverOnTheGlWindowNamesTheJoint() {
    // From elsewhere first: a move to where the pointer already is (an earlier test's
    // click) is no move at all.
    QTest::mouseMove(surface(), QPoint(3, 3));
    QTest::mouseMove(surface(), m_jointAt);
    QTRY_VERIFY(QToolTip::isVisible());
    QCOMPARE(QToolTip::text(), QStringLiteral("head #%1").arg(m_joint));
    QCOMPARE(surface()->cursor().shape(), Qt::PointingHandCursor);
    QTest::mouseMove(surface(), QPoint(3, 3));  // the background, far from every joint
    QTRY_VERIFY(!QToolTip::isVisible());
    QCOMPARE(surface()->cursor().shape(), Qt::ArrowCursor);
}

void TestMainWindowSurface::fileDroppedOnTheGlWindowIsOpened() {
    ui::Document& document = *m_window->session()->document();
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QStringLiteral(SKIN_TEST_DATA_DIR "/arm.basemesh"))});
    const QPointF at(m_jointAt);
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(surface(), &enter);
    QVERIFY(enter.isAccepted());  // the window takes the drag over its GL window
    QDragMoveEvent move(at.toPoint() + QPoint(5, 5), Qt::CopyAction, &mime, Qt::LeftButton,
                        Qt::NoModifier);
    QCoreApplication::sendEvent(surface(), &move);
    QVERIFY(move.isAccepted());  // and keeps it while it moves (else no drop would come)
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(surface(), &drop);
    QVERIFY(document.waitForIdle());
    QVERIFY2(document.characterPath().endsWith(QStringLiteral("arm.basemesh")),
             qPrintable(document.characterPath()));
    // A file the inspector cannot open is refused on entering and while moving.
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(QStringLiteral(SKIN_TEST_DATA_DIR "/no_such.txt"))});
    QDragEnterEvent refused(at.toPoint(), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(surface(), &refused);
    QVERIFY(!refused.isAccepted());
    QDragMoveEvent still(at.toPoint(), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(surface(), &still);
    QVERIFY(!still.isAccepted());
}

// The grab draws a frame first (as QOpenGLWidget's did): a change made just before shows.
void TestMainWindowSurface::grabShowsTheCurrentState() {
    ui::ViewportWidget& view = *m_window->viewport();
    const QImage shaded = view.grabFramebuffer();
    m_window->session()->setDisplayMode(ui::Session::DisplayMode::DominantJoint);
    const QImage dominant = view.grabFramebuffer();
    QCOMPARE(dominant.size(), shaded.size());
    QCOMPARE(view.drawnOptions().mode, render::DisplayMode::Dominant);
    int differing = 0;
    for (int y = 0; y < shaded.height(); y += 4)
        for (int x = 0; x < shaded.width(); x += 4)
            differing += shaded.pixel(x, y) != dominant.pixel(x, y) ? 1 : 0;
    QVERIFY2(differing > 500, qPrintable(QString::number(differing)));
}

SKIN_WINDOW_TEST_MAIN(TestMainWindowSurface)
#include "tst_main_window_surface.moc"
