// The real main window driven with QTest input events (needs a display: xvfb-run in CI).
//
// - start with a file, scrub to a time, check the shown frame;
// - select a joint in the tree, check the inspector and the viewport selection (and back);
// - switch backends, check the rendered image does not change;
// - open a bad file, check the dialog text and that the character is still loaded;
// - the dock layout survives a restart; pick a vertex in the viewport.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeView>
#include <QtTest>
#include <limits>
#include <map>

#include "core/io/basemesh_io.h"
#include "core/sampling.h"
#include "test_config.h"
#include "ui/docks/backend_dock.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/docks/skeleton_dock.h"
#include "ui/docks/timeline_dock.h"
#include "ui/docks/weights_dock.h"
#include "ui/internal/color_legend.h"
#include "ui/internal/format.h"
#include "ui/main_window.h"
#include "ui/models/vertex_influence_model.h"
#include "ui/preferences.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

QString data(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

// Share of pixels whose largest channel difference exceeds `threshold` (0..255).
double differingShare(const QImage& a, const QImage& b, int threshold) {
    if (a.size() != b.size()) return 1.0;
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    qint64 differing = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            const int d = std::max({std::abs(qRed(p[col]) - qRed(q[col])),
                                    std::abs(qGreen(p[col]) - qGreen(q[col])),
                                    std::abs(qBlue(p[col]) - qBlue(q[col]))});
            differing += d > threshold ? 1 : 0;
        }
    }
    return static_cast<double>(differing) / (static_cast<double>(x.width()) * x.height());
}

// The colour of the viewport image at a widget position (logical pixels; the image is in
// device pixels).
QColor colorAt(const QImage& image, const QPointF& position) {
    const QPointF p = position * image.devicePixelRatio();
    return image.pixelColor(qBound(0, qRound(p.x()), image.width() - 1),
                            qBound(0, qRound(p.y()), image.height() - 1));
}

// A joint dot, opaque or seen faintly through the mesh (the wrist sits inside the arm: its
// dot blends over the grey skin, #c0a648). The skin is grey-blue, never this warm.
bool isJointYellow(const QColor& c) {
    return c.red() > 170 && c.green() > 140 && c.blue() < c.red() - 80;
}
bool isSelectedOrange(const QColor& c) {
    return c.red() > 200 && c.green() < 140 && c.blue() < 90;
}

}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();

    void startScrubAndShowFrame();
    void selectJointInTree();
    void pickInViewport();
    void switchBackendKeepsImage();
    void everyBackendInTheChooserDraws();
    void badFileShowsDialog_data();
    void badFileShowsDialog();
    void dockLayoutSurvivesRestart();
    void defaultLayoutLeavesTheTreeRoom();
    void weightsLegendFollowsMode();
    void dropFilesOpensThem();
    void exportAndScreenshot();
    void exportsRefuseTheOpenFiles();
#if SKIN_HAVE_IMPORT
    void importShowsReportAndCancels();
#endif

private:
    // A shown window with `files` loaded; `size` (when valid) replaces the restored one.
    std::unique_ptr<ui::MainWindow> openWindow(const QStringList& files, QSize size = {1100, 760});
    QTemporaryDir m_settingsDir;
};

void TestMainWindow::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestMainWindow::init() {
    QSettings().clear();
}

void TestMainWindow::cleanup() {
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
}

std::unique_ptr<ui::MainWindow> TestMainWindow::openWindow(const QStringList& files, QSize size) {
    auto window = std::make_unique<ui::MainWindow>();
    if (size.isValid()) window->resize(size);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    // Window shortcuts (Space, arrows) need the window active (Xvfb has no window manager
    // to activate it).
    QApplication::setActiveWindow(window.get());
    if (!files.isEmpty()) {
        window->openFiles(files);
        if (!window->session()->document()->waitForIdle() ||
            !window->session()->document()->hasCharacter())
            return nullptr;
    }
    // The first frame initialises GL; a failure here is a failure of the test.
    const QImage first = window->viewport()->grabFramebuffer();
    if (first.isNull() || !window->viewport()->errorString().isEmpty()) {
        qWarning("viewport: %s", qPrintable(window->viewport()->errorString()));
        return nullptr;
    }
    return window;
}

void TestMainWindow::startScrubAndShowFrame() {
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    QCOMPARE(window->timelineDock()->clipCombo()->currentText(),
             QStringLiteral("arm_bend · 10 keys"));
    const core::Animation& clip = *session.currentAnimation();
    const QImage atStart = window->viewport()->grabFramebuffer();

    // Scrub with the slider: one page step is one key frame.
    QSlider* slider = window->timelineDock()->slider();
    slider->setFocus();
    for (int i = 0; i < 4; ++i) QTest::keyClick(slider, Qt::Key_PageUp);
    QCOMPARE(session.keyInterval().current, 4);
    QCOMPARE(session.keyInterval().ratio, 0.0f);
    QVERIFY(session.pose() == clip.key(4));
    const auto* keyLabel = window->timelineDock()->findChild<QLabel*>(QStringLiteral("keyLabel"));
    QCOMPARE(keyLabel->text(), QStringLiteral("/ 9"));
    QCOMPARE(window->timelineDock()->findChild<QSpinBox*>(QStringLiteral("keySpin"))->value(), 4);

    // The viewport shows that frame: the wrist joint is drawn where key 4 puts it.
    const QImage atKey4 = window->viewport()->grabFramebuffer();
    QVERIFY(differingShare(atStart, atKey4, 16) > 0.01);
    const QPointF wrist = window->viewport()->jointPosition(2);
    QVERIFY2(isJointYellow(colorAt(atKey4, wrist)), qPrintable(colorAt(atKey4, wrist).name()));

    // Right arrow (a window shortcut; a focused slider keeps its arrows for fine steps)
    // steps one key; Space plays and pauses.
    window->viewport()->setFocus();
    QTest::keyClick(window->viewport(), Qt::Key_Right);
    QCOMPARE(session.keyInterval().current, 5);
    QTest::keyClick(window->viewport(), Qt::Key_Space);
    QVERIFY(session.isPlaying());
    QTest::qWait(120);
    QTest::keyClick(window->viewport(), Qt::Key_Space);
    QVERIFY(!session.isPlaying());
    QVERIFY(session.time() != 5.0 / clip.keyRate());
    QTest::keyClick(window->viewport(), Qt::Key_Home);
    QCOMPARE(session.time(), 0.0);

    // Reverse: speed -1 typed in the speed box, then play from key 8: time goes down.
    auto* speed = window->timelineDock()->findChild<QDoubleSpinBox*>(QStringLiteral("speedSpin"));
    QVERIFY(speed);
    speed->setFocus();
    speed->selectAll();
    QTest::keyClicks(speed, QStringLiteral("-1"));
    QTest::keyClick(speed, Qt::Key_Enter);
    QCOMPARE(session.speed(), -1.0);
    double wall = 100.0;  // a test clock: the result does not depend on the machine's load
    session.setWallClock([&wall] { return wall; });
    session.setTime(8.0 / clip.keyRate());
    QTest::keyClick(window->viewport(), Qt::Key_Space);
    wall += 0.1;
    QTest::keyClick(window->viewport(), Qt::Key_Space);
    QVERIFY(qAbs(session.time() - (8.0 / clip.keyRate() - 0.1)) < 1e-9);
    session.setWallClock({});
}

void TestMainWindow::selectJointInTree() {
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setTime(0.2);
    QTreeView* tree = window->skeletonDock()->treeView();
    // shoulder > elbow > wrist, expanded: the wrist is the third row.
    const QModelIndex wrist =
        tree->model()->index(0, 0, tree->model()->index(0, 0, tree->model()->index(0, 0)));
    QCOMPARE(wrist.data().toString(), QStringLiteral("wrist"));
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualRect(wrist).center());
    QCOMPARE(session.selectedJoint(), 2);

    // The inspector shows the wrist at the current time.
    ui::JointInspectorDock* inspector = window->jointInspectorDock();
    QVERIFY(inspector->fieldText("title").contains(QStringLiteral("wrist")));
    QVERIFY(inspector->fieldText("parent").contains(QStringLiteral("elbow")));
    QCOMPARE(inspector->fieldText("worldPosition"),
             ui::formatVec(session.pose().positions[2], 3) + " m");
    QVERIFY(inspector->fieldText("vertexCount").endsWith(QStringLiteral(" of 106 influenced")));
    QVERIFY(!inspector->fieldText("maxWeight").isEmpty());

    // The viewport draws the wrist as the selected joint.
    const QImage image = window->viewport()->grabFramebuffer();
    QCOMPARE(window->viewport()->drawnOptions().selectedJoint, 2);
    QVERIFY2(isSelectedOrange(colorAt(image, window->viewport()->jointPosition(2))),
             qPrintable(colorAt(image, window->viewport()->jointPosition(2)).name()));
    QVERIFY(!isSelectedOrange(colorAt(image, window->viewport()->jointPosition(0))));

    // And back: clicking the shoulder in the viewport selects it in the tree.
    QTest::mouseClick(window->viewport(), Qt::LeftButton, {},
                      window->viewport()->jointPosition(0).toPoint());
    QCOMPARE(session.selectedJoint(), 0);
    QCOMPARE(tree->currentIndex().data().toString(), QStringLiteral("shoulder"));
    QVERIFY(inspector->fieldText("title").contains(QStringLiteral("shoulder")));
    // In the focused tree, Left collapses (it does not step key frames).
    const double before = session.time();
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {},
                      tree->visualRect(wrist.parent()).center());
    QVERIFY(tree->isExpanded(wrist.parent()));
    QTest::keyClick(tree, Qt::Key_Left);
    QVERIFY(!tree->isExpanded(wrist.parent()));
    QCOMPARE(session.time(), before);
    QTest::keyClick(tree, Qt::Key_Right);
    QVERIFY(tree->isExpanded(wrist.parent()));
    // A click on the bone from the elbow to the wrist selects the elbow (the bone moves
    // with its frame).
    const QPointF bone =
        (window->viewport()->jointPosition(1) + window->viewport()->jointPosition(2)) / 2.0;
    QTest::mouseClick(window->viewport(), Qt::LeftButton, {}, bone.toPoint());
    QCOMPARE(session.selectedJoint(), 1);
    QCOMPARE(tree->currentIndex().data().toString(), QStringLiteral("elbow"));
    // Esc in the viewport clears the selection everywhere.
    QTest::keyClick(window->viewport(), Qt::Key_Escape);
    QCOMPARE(session.selectedJoint(), -1);
    QVERIFY(!tree->selectionModel()->hasSelection());
}

void TestMainWindow::pickInViewport() {
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setSkeletonVisible(false);  // clicks go to the mesh
    session.setTime(0.24);
    ui::ViewportWidget* viewport = window->viewport();
    // Click the middle of the triangle nearest to the eye: its vertices are the candidates.
    const std::span<const glm::vec3> positions = session.deformedPositions();
    const std::span<const std::uint32_t> triangles =
        session.document()->character()->mesh.triangles();
    const glm::vec3 eye = viewport->camera().eye();
    size_t nearest = 0;
    float nearestDistance = std::numeric_limits<float>::max();
    for (size_t t = 0; t < triangles.size(); t += 3) {
        const glm::vec3 centroid =
            (positions[triangles[t]] + positions[triangles[t + 1]] + positions[triangles[t + 2]]) /
            3.0f;
        if (glm::length(centroid - eye) < nearestDistance) {
            nearestDistance = glm::length(centroid - eye);
            nearest = t;
        }
    }
    QPointF target;
    for (size_t k = 0; k < 3; ++k)
        target += viewport->vertexPosition(int(triangles[nearest + k])) / 3.0;
    QTest::mouseClick(viewport, Qt::LeftButton, {}, target.toPoint());
    const int picked = session.selectedVertex();
    QVERIFY(picked >= 0);
    QVERIFY(picked == int(triangles[nearest]) || picked == int(triangles[nearest + 1]) ||
            picked == int(triangles[nearest + 2]));
    const QString summary = window->weightsDock()->vertexSummary();
    QVERIFY2(summary.contains(QStringLiteral("Vertex %1").arg(picked)), qPrintable(summary));
    QVERIFY(window->weightsDock()->influenceModel()->rowCount() >= 1);
    // Σ contributions is the deformed position (linear blend backend).
    const QStringList lines = summary.split('\n');
    QCOMPARE(lines.value(2), lines.value(3));
    // Empty space clears the vertex; Esc clears too.
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(3, 3));
    QCOMPARE(session.selectedVertex(), -1);
}

void TestMainWindow::switchBackendKeepsImage() {
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setTime(0.19);  // mid-bend, between two keys
    // Choose with the keyboard in the backend chooser, as a user tabbing through would.
    QComboBox* combo = window->backendDock()->backendCombo();
    auto clickBackend = [&](const QString& name) {
        combo->setFocus();
        const int target = combo->findData(name, Qt::UserRole + 1);
        if (target < 0) return false;
        while (combo->currentIndex() != target)
            QTest::keyClick(combo, combo->currentIndex() < target ? Qt::Key_Down : Qt::Key_Up);
        return session.backendName() == name;
    };
    QVERIFY(clickBackend(QStringLiteral("gpu-lbs-seed")));
    const QImage gpu = window->viewport()->grabFramebuffer();
    QCOMPARE(window->viewport()->drawnBackend(), std::string("gpu-lbs-seed"));
    QVERIFY(clickBackend(QStringLiteral("cpu-lbs-seed")));
    const QImage cpu = window->viewport()->grabFramebuffer();
    QCOMPARE(window->viewport()->drawnBackend(), std::string("cpu-lbs-seed"));
    QCOMPARE(session.time(), 0.19);
    // The same pose by two devices: at most a few edge pixels differ (float round-off).
    const double share = differingShare(gpu, cpu, 24);
    QVERIFY2(share < 0.002, qPrintable(QString::number(share)));
    // The comparison is sensitive: rigid skinning visibly changes the bend.
    QVERIFY(clickBackend(QStringLiteral("cpu-rigid")));
    const double rigid = differingShare(cpu, window->viewport()->grabFramebuffer(), 24);
    QVERIFY2(rigid > 0.0005 && rigid > 4 * share, qPrintable(QString::number(rigid)));
}

// Every backend of the registry is in the chooser, draws when chosen, and a GPU backend
// draws what the CPU backend of its method draws (dual quaternion included), on the
// shipped character at 180 degrees of the twist clip.
void TestMainWindow::everyBackendInTheChooserDraws() {
    auto window = openWindow({QStringLiteral(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh"),
                              QStringLiteral(SKIN_SHIPPED_DATA_DIR "/anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setTime(2.0);
    QComboBox* combo = window->backendDock()->backendCombo();
    const std::vector<core::BackendInfo> backends = session.backends().list();
    QCOMPARE(combo->count(), int(backends.size()));
    std::map<const core::MethodModule*, QImage> cpuImages;
    for (const core::BackendInfo& info : backends) {
        const QString name = QString::fromStdString(info.name);
        const int index = combo->findData(name, Qt::UserRole + 1);
        QVERIFY2(index >= 0, qPrintable(name));
        combo->setCurrentIndex(index);  // what a click on the item does
        QCOMPARE(session.backendName(), name);
        const QImage image = window->viewport()->grabFramebuffer();
        QCOMPARE(window->viewport()->drawnBackend(), info.name);
        if (info.device == core::SkinningDevice::Cpu) {
            cpuImages.emplace(info.module, image);
            continue;
        }
        QVERIFY2(cpuImages.count(info.module),
                 qPrintable(name + ": its method's CPU backend comes first"));
        const double share = differingShare(image, cpuImages.at(info.module), 24);
        QVERIFY2(share < 0.002, qPrintable(name + QString(": %1").arg(share)));
    }
    // Dual quaternion and linear blend are different methods: the twisted elbows show it.
    const QImage& lbs = cpuImages.at(session.backends().find("cpu-lbs-palette")->module);
    const QImage& dqs = cpuImages.at(session.backends().find("cpu-dqs")->module);
    QVERIFY(differingShare(lbs, dqs, 24) > 0.0005);
}

void TestMainWindow::badFileShowsDialog_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("bad-mesh") << "bad/not_a_number.basemesh";
    QTest::newRow("mismatched-animation") << "bad/sixty_joints.animation";
    QTest::newRow("bad-animation") << "bad/nan.animation";
}

void TestMainWindow::badFileShowsDialog() {
    QFETCH(QString, file);
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const auto character = session.document()->character();
    const auto clip = session.document()->clips().front().animation;
    window->openFiles({data(file)});
    QVERIFY(session.document()->waitForIdle());

    QTRY_VERIFY(window->errorDialog() && window->errorDialog()->isVisible());
    QMessageBox* box = window->errorDialog();
    QCOMPARE(QApplication::activeModalWidget(), box);
    const QString name = file.section('/', -1);
    QCOMPARE(box->text(), QStringLiteral("Could not open %1.").arg(name));
    // The reader's message: file and line.
    QVERIFY2(box->informativeText().contains(name + ':'), qPrintable(box->informativeText()));
    QVERIFY(box->informativeText().contains(QStringLiteral("unchanged")));
    if (file.endsWith(QLatin1String(".basemesh"))) {
        core::Report report;
        QVERIFY(!core::io::readBasemeshFile(data(file).toStdString(), 0, report));
        const QString first =
            QString::fromStdString(report.firstError()).section(':', 1);  // path-independent
        QVERIFY2(box->informativeText().contains(first), qPrintable(first));
    }

    // Everything as it was.
    QCOMPARE(session.document()->character(), character);
    QCOMPARE(int(session.document()->clips().size()), 1);
    QCOMPARE(session.document()->clips().front().animation, clip);
    QCOMPARE(window->skeletonDock()->treeView()->model()->rowCount(), 1);
    QCOMPARE(window->timelineDock()->clipCombo()->count(), 1);
    QTest::keyClick(box, Qt::Key_Escape);
    QTRY_VERIFY(!window->errorDialog());
}

void TestMainWindow::dockLayoutSurvivesRestart() {
    QRect geometry;
    {
        auto window = openWindow({});
        QVERIFY(window);
        window->backendDock()->toggleViewAction()->trigger();  // View ▸ Backend off
        window->addDockWidget(Qt::LeftDockWidgetArea, window->weightsDock());
        window->resize(1180, 720);
        QTRY_COMPARE(window->size(), QSize(1180, 720));
        window->resizeDocks({window->timelineDock()}, {150}, Qt::Vertical);
        QTRY_COMPARE(window->timelineDock()->height(), 150);
        QVERIFY(window->backendDock()->isHidden());
        window->close();
    }
    auto window = openWindow({}, QSize());
    QVERIFY(window);
    QCOMPARE(window->size(), QSize(1180, 720));
    QVERIFY(window->backendDock()->isHidden());
    QCOMPARE(window->dockWidgetArea(window->weightsDock()), Qt::LeftDockWidgetArea);
    QTest::qWait(50);  // a default-size pass would run now: the saved sizes must win
    QCOMPARE(window->timelineDock()->height(), 150);
    QVERIFY(!window->backendDock()->toggleViewAction()->isChecked());
    window->resetLayout();
    QCOMPARE(window->dockWidgetArea(window->weightsDock()), Qt::RightDockWidgetArea);
    QVERIFY(window->backendDock()->isVisible());
}

// At the default 1280 x 800 the timeline sits between the side columns; its controls once
// needed ~650 px and squeezed the joint tree's column to ~150 px (names cut to "nec...").
void TestMainWindow::defaultLayoutLeavesTheTreeRoom() {
    auto window = openWindow({data("arm.basemesh")}, QSize(1280, 800));
    QVERIFY(window);
    QTRY_COMPARE(window->size(), QSize(1280, 800));
    QTest::qWait(50);
    QVERIFY2(window->skeletonDock()->width() >= 200,
             qPrintable(QStringLiteral("skeleton column %1 px, timeline %2 px (minimum %3)")
                            .arg(window->skeletonDock()->width())
                            .arg(window->timelineDock()->width())
                            .arg(window->timelineDock()->minimumSizeHint().width())));
}

void TestMainWindow::weightsLegendFollowsMode() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    QComboBox* mode = window->weightsDock()->modeCombo();
    mode->setCurrentIndex(mode->findData(int(ui::Session::DisplayMode::InfluenceCount)));
    QCOMPARE(window->session()->displayMode(), ui::Session::DisplayMode::InfluenceCount);
    QVERIFY(window->findChild<ui::ColorLegend*>() != nullptr);
    // The View menu's radio action follows the Session.
    QAction* checked = nullptr;
    for (QAction* a : window->findChildren<QAction*>())
        if (a->isCheckable() && a->isChecked() &&
            a->data().toInt() == int(ui::Session::DisplayMode::InfluenceCount))
            checked = a;
    QVERIFY(checked);
    // Choosing a joint in the tree sets the heatmap joint.
    window->session()->setDisplayMode(ui::Session::DisplayMode::WeightHeatmap);
    window->session()->setSelectedJoint(1);
    QCOMPARE(window->weightsDock()->jointCombo()->currentIndex(), 1);
    const QImage image = window->viewport()->grabFramebuffer();
    QCOMPARE(window->viewport()->drawnOptions().weightJoint, 1);
    QVERIFY(!image.isNull());
}

void TestMainWindow::dropFilesOpensThem() {
    auto window = openWindow({});
    QVERIFY(window);
    // A .skeleton dropped with an animation opens the mesh beside it and the clip.
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(data("arm.skeleton")),
                  QUrl::fromLocalFile(data("arm_bend.animation"))});
    const QPoint at = window->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &drop);
    QVERIFY(window->session()->document()->waitForIdle());
    QVERIFY(window->session()->document()->hasCharacter());
    QCOMPARE(int(window->session()->document()->clips().size()), 1);
    // Open Recent now lists the character's mesh.
    const QStringList recent = ui::prefs::read(ui::prefs::kRecentFiles);
    QCOMPARE(recent, QStringList{QFileInfo(data("arm.basemesh")).absoluteFilePath()});
    // Files Skinspect does not read are refused at the door.
    QMimeData text;
    text.setUrls({QUrl::fromLocalFile(data("make_fixtures.py"))});
    QDragEnterEvent refused(at, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &refused);
    QVERIFY(!refused.isAccepted());
}

void TestMainWindow::exportAndScreenshot() {
    auto window = openWindow({data("arm.basemesh"), data("arm_bend.animation")});
    QVERIFY(window);
    window->session()->setTime(0.2);
    QTemporaryDir dir;
    QString error;
    const QString obj = dir.filePath(QStringLiteral("arm.obj"));
    QVERIFY2(window->exportDeformedMesh(obj, &error), qPrintable(error));
    QFile file(obj);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    QVERIFY(text.startsWith(QStringLiteral("# arm deformed by Skinspect")));
    QCOMPARE(int(text.count(
                 QRegularExpression(QStringLiteral("^v "), QRegularExpression::MultilineOption))),
             106);
    // The first vertex is written where the Session deformed it.
    const glm::vec3 v0 = window->session()->deformedPositions()[0];
    const QStringList first =
        text.section(QStringLiteral("\nv "), 1, 1).section('\n', 0, 0).split(' ');
    QCOMPARE(first.size(), 3);
    QVERIFY(qAbs(first[0].toFloat() - v0.x) < 1e-5f && qAbs(first[1].toFloat() - v0.y) < 1e-5f);

    const QString png = dir.filePath(QStringLiteral("shot.png"));
    QVERIFY2(window->saveScreenshot(png, &error), qPrintable(error));
    const QImage image(png);
    QCOMPARE(image.size(), window->viewport()->size() * window->viewport()->devicePixelRatio());
    QVERIFY(!window->exportDeformedMesh(dir.filePath(QStringLiteral("missing/dir/x.obj")), &error));
    QVERIFY(!error.isEmpty());
}

// Every save of the File menu refuses a target that is one of the open files (the mesh, the
// .skeleton read beside it, a clip) and leaves it as it was.
void TestMainWindow::exportsRefuseTheOpenFiles() {
    QTemporaryDir dir;
    for (const char* f : {"arm.basemesh", "arm.skeleton", "arm_bend.animation"})
        QVERIFY(QFile::copy(data(f), dir.filePath(f)));
    auto window = openWindow({dir.filePath("arm.basemesh"), dir.filePath("arm_bend.animation")});
    QVERIFY(window);
    auto bytes = [](const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    for (const char* f : {"arm.basemesh", "arm.skeleton", "arm_bend.animation"}) {
        const QString target = dir.filePath(f);
        const QByteArray before = bytes(target);
        QString error;
        QVERIFY(!window->exportDeformedMesh(target, &error));
        QVERIFY2(error.contains("is one of the open files"), qPrintable(error));
        QVERIFY(!window->saveScreenshot(target, &error));
        QVERIFY(!window->exportCharacterGltf(target, &error));
        QCOMPARE(bytes(target), before);
    }
}

#if SKIN_HAVE_IMPORT
void TestMainWindow::importShowsReportAndCancels() {
    auto window = openWindow({data("arm.basemesh")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const QString wuson = QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X");
    // Cancelled: the previous character stays, the error says why.
    const auto arm = session.document()->character();
    window->openFiles({wuson});
    auto* cancel = window->findChild<QToolButton*>(QStringLiteral("cancelLoadButton"));
    QVERIFY(cancel);
    QVERIFY(cancel->isVisible());
    QVERIFY(window->findChild<QProgressBar*>(QStringLiteral("loadProgress"))->isVisible());
    cancel->click();
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(!cancel->isVisible());
    QTRY_VERIFY(window->errorDialog() && window->errorDialog()->isVisible());
    QVERIFY2(window->errorDialog()->informativeText().contains(QStringLiteral("import cancelled")),
             qPrintable(window->errorDialog()->informativeText()));
    QCOMPARE(session.document()->character(), arm);
    QVERIFY(!window->importReportDialog());
    window->errorDialog()->close();
    // Dropped: accepted, opened with its clips, the report offered in a non-modal dialog.
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(wuson)});
    const QPoint at = window->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &drop);
    QVERIFY(session.document()->waitForIdle());
    QCOMPARE(session.document()->character()->skeleton.jointCount(), 37);
    QCOMPARE(window->timelineDock()->clipCombo()->count(), 3);
    // The report is offered, not forced (tst_main_window_workbench): open it from the menu.
    QVERIFY(!window->importReportDialog());
    window->importReportAction()->trigger();
    QTRY_VERIFY(window->importReportDialog() && window->importReportDialog()->isVisible());
    QVERIFY(!window->importReportDialog()->isModal());
    auto* text = window->importReportDialog()->findChild<QPlainTextEdit*>(
        QStringLiteral("importReportText"));
    QVERIFY(text && text->isReadOnly());
    QCOMPARE(text->toPlainText(), session.document()->lastImportReport());
    QVERIFY(text->toPlainText().contains(QStringLiteral("Testwuson.X")));
}
#endif

SKIN_WINDOW_TEST_MAIN(TestMainWindow)

#include "tst_main_window.moc"
