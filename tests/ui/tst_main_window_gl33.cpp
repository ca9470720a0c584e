// The main window on a driver that offers OpenGL 3.3 only (Mesa told so through
// MESA_GL_VERSION_OVERRIDE before anything loads it; needs a display: xvfb-run in CI):
// picking a compute-shader backend (OpenGL 4.3) is refused visibly. Seen before: the
// compute backend stayed selected and a small red line in the viewport was the only sign.

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QStandardItemModel>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include "test_config.h"
#include "ui/docks/backend_dock.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

QString data(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

int rowOf(QComboBox* combo, const QString& backend) {
    for (int row = 0; row < combo->count(); ++row)
        if (combo->itemData(row, Qt::UserRole + 1).toString() == backend) return row;
    return -1;
}

}  // namespace

class TestMainWindowGl33 : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void refusedBackendIsRevertedDisabledAndSaid();

private:
    QTemporaryDir m_settingsDir;
};

void TestMainWindowGl33::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_gl33"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindowGl33::refusedBackendIsRevertedDisabledAndSaid() {
    ui::MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openFiles({data("arm.basemesh")});
    ui::Session& session = *window.session();
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(session.document()->hasCharacter());
    QTRY_VERIFY(session.viewportState()->rendererInfo().contains(QStringLiteral("OpenGL 3.3")));
    QCOMPARE(session.backendName(), QStringLiteral("gpu-lbs-seed"));
    auto* combo = window.backendDock()->findChild<QComboBox*>(QStringLiteral("backendCombo"));
    auto* notice = window.backendDock()->findChild<QLabel*>(QStringLiteral("backendNotice"));
    QVERIFY(combo && notice);
    const int compute = rowOf(combo, QStringLiteral("gpu-lbs-compute"));
    QVERIFY(compute >= 0);
    auto* model = qobject_cast<QStandardItemModel*>(combo->model());
    QVERIFY(model->item(compute)->isEnabled());

    combo->setCurrentIndex(compute);  // what choosing it in the dropdown does
    // The viewport tries it on its next frame, keeps the seed shader, and says so.
    QTRY_VERIFY(!session.backendRefusal(QStringLiteral("gpu-lbs-compute")).isEmpty());
    QCOMPARE(session.backendName(), QStringLiteral("gpu-lbs-seed"));
    QCOMPARE(combo->currentIndex(), rowOf(combo, QStringLiteral("gpu-lbs-seed")));
    QVERIFY(!model->item(compute)->isEnabled());
    QVERIFY2(model->item(compute)->toolTip().contains(QStringLiteral("4.3")),
             qPrintable(model->item(compute)->toolTip()));
    QVERIFY(notice->isVisible());
    QVERIFY2(notice->toolTip().contains(QStringLiteral("gpu-lbs-compute")) &&
                 notice->toolTip().contains(QStringLiteral("4.3")) &&
                 notice->toolTip().contains(QStringLiteral("running gpu-lbs-seed")),
             qPrintable(notice->toolTip()));
    // The other compute backend is refused only once tried; the vertex-shader ones work.
    const int dqsCompute = rowOf(combo, QStringLiteral("gpu-dqs-compute"));
    QVERIFY(model->item(dqsCompute)->isEnabled());
    combo->setCurrentIndex(rowOf(combo, QStringLiteral("gpu-dqs")));
    QCOMPARE(session.backendName(), QStringLiteral("gpu-dqs"));
    QTest::qWait(200);
    QCOMPARE(session.backendName(), QStringLiteral("gpu-dqs"));
    QVERIFY(notice->isHidden());
    // A new character may take what the old one could not: refusals are forgotten.
    window.openFiles({data("arm.basemesh")});
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(session.backendRefusal(QStringLiteral("gpu-lbs-compute")).isEmpty());
    QVERIFY(model->item(compute)->isEnabled());
}

int main(int argc, char** argv) {
    // Before anything loads Mesa: the driver then offers OpenGL 3.3 (GLSL 3.30) at most.
    qputenv("MESA_GL_VERSION_OVERRIDE", "3.3");
    qputenv("MESA_GLSL_VERSION_OVERRIDE", "330");
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QSurfaceFormat::setDefaultFormat(ui::ViewportWidget::surfaceFormat());
    QApplication app(argc, argv);
    TestMainWindowGl33 test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "tst_main_window_gl33.moc"
