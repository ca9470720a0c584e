// The Joint Inspector's twist and matrix chain in the real main window (needs a display:
// xvfb-run in CI).
//
// - the shipped character in the twist clip: forearm_l at 2 s is twisted half a turn, and
//   the skinning matrix shown and copied maps the bind pose onto the pose (checked against
//   core::skinningMatrix and against the joint's own bind and posed frames);
// - the chain follows the time and the backend (the dual quaternion for DQS);
// - Copy puts the chain on the clipboard;
// - a glTF clip that scales its bone shows the scale warning;
// - imported models (Testwuson.X, BCN_Epileptic.X) show numbers.

#include <QClipboard>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "core/skinning/skinning_math.h"
#include "inspector_views_support.h"
#include "scaled_gltf.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/internal/joint_chain_view.h"
#include "ui/window_test_setup.h"

using namespace inspector_views;

namespace {

// The 16 numbers of a matrix shown row by row, as GLM's column-major matrix.
glm::dmat4 matrixOf(const QVector<double>& rowMajor) {
    glm::dmat4 m(0.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = rowMajor.value(r * 4 + c, std::nan(""));
    return m;
}

double largestDifference(const glm::dmat4& a, const glm::dmat4& b) {
    double worst = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return std::isfinite(worst) ? worst : 1e300;
}

// core::skinningMatrix() as a 4x4 matrix.
glm::dmat4 expectedSkinning(const core::Character& c, const core::Pose& pose, int joint) {
    const core::AffineTransform a = core::skinningMatrix(c.bindPose, pose, size_t(joint));
    glm::dmat4 m(a.linear);
    m[3] = glm::dvec4(a.translation, 1.0);
    return m;
}

// The shown twist in degrees ("Twist 179.99° about (…)").
double shownTwist(const ui::internal::JointChainView& view) {
    return numbers(view.partText(QStringLiteral("twist"))).value(0, std::nan(""));
}

}  // namespace

class TestJointInspector : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();

    void emptyUntilAJointIsSelected();
    void forearmTwistAndChain();
    void chainFollowsTimeAndBackend();
    void copyPutsTheChainOnTheClipboard();
    // Defects found by trying the dock (each was seen on screen):
    void copyStaysInViewInANarrowDock();
    void headingsAreLegible();
#if SKIN_HAVE_IMPORT
    void scaledGltfShowsTheWarning();
    void importedModelsShowNumbers_data();
    void importedModelsShowNumbers();
#endif

private:
    QTemporaryDir m_settingsDir;
};

void TestJointInspector::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_joint_inspector"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestJointInspector::init() {
    QSettings().clear();
}

void TestJointInspector::emptyUntilAJointIsSelected() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    const ui::internal::JointChainView* view = window->jointInspectorDock()->chainView();
    QVERIFY(view->chainText().isEmpty());
    QVERIFY(!view->copyButton()->isEnabled());
    QCOMPARE(view->partText(QStringLiteral("skinning")), QStringLiteral("–"));
    window->session()->setSelectedJoint(0);
    QVERIFY(!view->chainText().isEmpty());
    QVERIFY(view->copyButton()->isEnabled());
}

void TestJointInspector::forearmTwistAndChain() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    const int forearm = c.skeleton.findJoint("forearm_l");
    QVERIFY(forearm >= 0);
    session.setSelectedJoint(forearm);
    session.setTime(2.0);
    const ui::internal::JointChainView& view = *window->jointInspectorDock()->chainView();
    QVERIFY(view.isVisible());

    // Half a turn about the bone (the clip's definition): ±180 (the wrap is at 180).
    const double twist = shownTwist(view);
    QVERIFY2(std::abs(std::abs(twist) - 180.0) < 0.5, qPrintable(view.partText("twist")));
    qInfo("forearm_l at 2 s: %s", qPrintable(view.partText("twist")));

    // The skinning matrix shown (4 decimals) is core::skinningMatrix's...
    const core::Pose& pose = session.pose();
    const glm::dmat4 expected = expectedSkinning(c, pose, forearm);
    const glm::dmat4 shown = matrixOf(numbers(view.partText(QStringLiteral("skinning"))));
    QVERIFY2(largestDifference(shown, expected) < 1e-4, qPrintable(view.partText("skinning")));
    // ... and, independently of it, maps the joint's bind frame onto its posed frame: the
    // bind position onto the posed position, the bind rotation onto the posed rotation.
    const glm::dvec3 bindPosition(c.bindPose.positions[size_t(forearm)]);
    const glm::dvec3 mapped = glm::dvec3(shown * glm::dvec4(bindPosition, 1.0));
    QVERIFY(glm::length(mapped - glm::dvec3(pose.positions[size_t(forearm)])) < 5e-4);
    const glm::dmat3 rotation =
        glm::dmat3(glm::mat3_cast(pose.orientations[size_t(forearm)])) *
        glm::transpose(glm::dmat3(glm::mat3_cast(c.bindPose.orientations[size_t(forearm)])));
    QVERIFY(largestDifference(glm::dmat4(rotation), glm::dmat4(glm::dmat3(shown))) < 5e-4);
    // The world matrix is the posed frame; the inverse bind undoes the bind frame.
    const glm::dmat4 world = matrixOf(numbers(view.partText(QStringLiteral("world"))));
    QVERIFY(glm::length(glm::dvec3(world[3]) - glm::dvec3(pose.positions[size_t(forearm)])) < 1e-4);
    const glm::dmat4 inverseBind = matrixOf(numbers(view.partText(QStringLiteral("inverseBind"))));
    QVERIFY(glm::length(glm::dvec3(inverseBind * glm::dvec4(bindPosition, 1.0))) < 5e-4);
    // A rigid joint: determinant 1, no warning, no dual quaternion for linear blending.
    QVERIFY(std::abs(numbers(view.partText(QStringLiteral("determinant"))).value(0) - 1.0) < 1e-5);
    QVERIFY(!view.isPartShown(QStringLiteral("chainWarnings")));
    QVERIFY(!view.isPartShown(QStringLiteral("dualQuaternion")));
    // The copied text (6 decimals) agrees to its precision.
    const QVector<double> copied =
        numbersAfter(view.chainText(), QStringLiteral("skinning = world * inverse bind:"), 16);
    QVERIFY2(largestDifference(matrixOf(copied), expected) < 2e-6, qPrintable(view.chainText()));
}

void TestJointInspector::chainFollowsTimeAndBackend() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const int forearm = session.document()->character()->skeleton.findJoint("forearm_l");
    session.setSelectedJoint(forearm);
    const ui::internal::JointChainView& view = *window->jointInspectorDock()->chainView();
    // The clip turns the forearm 0 -> 180 -> 0 over 4 s: a quarter turn at 1 s, none at 0.
    session.setTime(1.0);
    QVERIFY2(std::abs(std::abs(shownTwist(view)) - 90.0) < 2.0, qPrintable(view.partText("twist")));
    session.setTime(0.0);
    QVERIFY2(std::abs(shownTwist(view)) < 0.5, qPrintable(view.partText("twist")));
    // Nearest interpolation holds the key at or before the time: the chain and the twist
    // of 1.02 s are those of the key at 1.0 s (25 keys a second), and differ with slerp.
    session.setTime(1.0);
    const QString atKey = view.partText(QStringLiteral("skinning"));
    const double twistAtKey = shownTwist(view);
    session.setTime(1.02);
    QVERIFY(view.partText(QStringLiteral("skinning")) != atKey);
    session.setInterpolation(core::Interpolation::Nearest);
    QCOMPARE(view.partText(QStringLiteral("skinning")), atKey);
    QCOMPARE(shownTwist(view), twistAtKey);
    session.setInterpolation(core::Interpolation::Slerp);
    session.setTime(1.0);

    // Dual quaternion skinning adds the joint's unit dual quaternion: its real part is the
    // skinning rotation q_pose conj(q_bind) (up to sign).
    session.setBackendName(QStringLiteral("gpu-dqs"));
    QVERIFY(view.isPartShown(QStringLiteral("dualQuaternion")));
    const QVector<double> dq = numbers(view.partText(QStringLiteral("dualQuaternion")));
    QCOMPARE(dq.size(), 8);
    const core::Character& c = *session.document()->character();
    const glm::quat r = session.pose().orientations[size_t(forearm)] *
                        glm::conjugate(c.bindPose.orientations[size_t(forearm)]);
    const double dot = dq[0] * r.x + dq[1] * r.y + dq[2] * r.z + dq[3] * r.w;
    QVERIFY2(std::abs(std::abs(dot) - 1.0) < 1e-3, qPrintable(view.partText("dualQuaternion")));
    QVERIFY(view.chainText().contains(QStringLiteral("dual quaternion")));
    session.setBackendName(QStringLiteral("cpu-lbs-palette"));
    QVERIFY(!view.isPartShown(QStringLiteral("dualQuaternion")));
    QVERIFY(!view.chainText().contains(QStringLiteral("dual quaternion")));
}

void TestJointInspector::copyPutsTheChainOnTheClipboard() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setSelectedJoint(session.document()->character()->skeleton.findJoint("forearm_l"));
    session.setTime(2.0);
    QGuiApplication::clipboard()->setText(QStringLiteral("before"));
    const ui::internal::JointChainView& view = *window->jointInspectorDock()->chainView();
    QTest::mouseClick(view.copyButton(), Qt::LeftButton);
    const QString text = QGuiApplication::clipboard()->text();
    QCOMPARE(text, view.chainText());
    QVERIFY(text.startsWith(QStringLiteral("joint %1 forearm_l").arg(session.selectedJoint())));
    QVERIFY(text.contains(QStringLiteral("inverse bind:")));
    QVERIFY(text.contains(QStringLiteral("warnings: none")));
}

// Copy sat at the far right of the section: in the default (narrow) left column it was
// scrolled out of view.
void TestJointInspector::copyStaysInViewInANarrowDock() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    window->session()->setSelectedJoint(
        window->session()->document()->character()->skeleton.findJoint("forearm_l"));
    ui::JointInspectorDock* dock = window->jointInspectorDock();
    dock->setFloating(true);
    dock->resize(200, 700);
    QTRY_COMPARE(dock->width(), 200);
    auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
    QVERIFY(scroll);
    scroll->horizontalScrollBar()->setValue(0);  // as it opens: scrolled to the left
    const QPushButton* copy = dock->chainView()->copyButton();
    const int right = copy->mapTo(scroll->widget(), QPoint(copy->width(), 0)).x();
    QVERIFY2(right <= scroll->viewport()->width(),
             qPrintable(QStringLiteral("button ends at x %1, viewport %2 wide")
                            .arg(right)
                            .arg(scroll->viewport()->width())));
}

// The part headings were palette(mid) grey: hard to read. What is drawn must reach WCAG's
// 4.5:1 contrast against the background.
void TestJointInspector::headingsAreLegible() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    window->session()->setSelectedJoint(0);
    auto* heading = window->jointInspectorDock()->chainView()->findChild<QLabel*>(
        QStringLiteral("skinningTitle"));
    QVERIFY(heading);
    const QImage image = heading->grab().toImage();
    auto luminance = [](QColor c) {
        auto channel = [](double v) {
            return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
        };
        return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) +
               0.0722 * channel(c.blueF());
    };
    const double background = luminance(image.pixelColor(0, 0));
    double darkest = 1.0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            darkest = std::min(darkest, luminance(image.pixelColor(x, y)));
    const double contrast = (background + 0.05) / (darkest + 0.05);
    QVERIFY2(contrast >= 4.5, qPrintable(QString::number(contrast)));
}

#if SKIN_HAVE_IMPORT
void TestJointInspector::scaledGltfShowsTheWarning() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("grow.gltf"));
    QVERIFY(scaled_gltf::writeFile(file, scaled_gltf::scaledTriangleGltf()));
    auto window = openWindow({file});
    QVERIFY(window);
    ui::Session& session = *window->session();
    session.setSelectedJoint(0);
    session.setTime(0.5);  // the bone scaled by 1.5 (1 -> 2 over a second, linear)
    const ui::internal::JointChainView& view = *window->jointInspectorDock()->chainView();
    QVERIFY(view.isPartShown(QStringLiteral("chainWarnings")));
    const QString warning = view.partText(QStringLiteral("chainWarnings"));
    QVERIFY2(warning.contains(QStringLiteral("scale")), qPrintable(warning));
    const QVector<double> scale = numbers(view.partText(QStringLiteral("worldScale")));
    QCOMPARE(scale.size(), 3);
    for (double s : scale)
        QVERIFY2(std::abs(s - 1.5) < 1e-4, qPrintable(view.partText("worldScale")));
    // Determinant of a uniform scale by 1.5: 1.5^3.
    QVERIFY(std::abs(numbers(view.partText(QStringLiteral("determinant"))).value(0) - 3.375) <
            1e-5);
    QVERIFY(view.chainText().contains(QStringLiteral("flags: scaled")));
    // At 0 s the bone is not scaled: the banner goes.
    session.setTime(0.0);
    QVERIFY(!view.isPartShown(QStringLiteral("chainWarnings")));
}

void TestJointInspector::importedModelsShowNumbers_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("Testwuson.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X");
    QTest::newRow("BCN_Epileptic.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/BCN_Epileptic.X");
}

void TestJointInspector::importedModelsShowNumbers() {
    QFETCH(QString, file);
    auto window = openWindow({file});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    // A joint with a parent and children, in the middle of the clip.
    int joint = -1;
    for (int j = 0; j < c.skeleton.jointCount() && joint < 0; ++j)
        if (c.skeleton.parent(j) >= 0 && !c.skeleton.children(j).empty()) joint = j;
    QVERIFY(joint >= 0);
    session.setSelectedJoint(joint);
    session.setTime(session.duration() / 2.0);
    const ui::internal::JointChainView& view = *window->jointInspectorDock()->chainView();
    QVERIFY(std::isfinite(shownTwist(view)));
    const glm::dmat4 shown = matrixOf(numbers(view.partText(QStringLiteral("skinning"))));
    // Imported units vary (Testwuson is in centimetres): compare relative to the matrix.
    const glm::dmat4 expected = expectedSkinning(c, session.pose(), joint);
    const double size = std::max(
        1.0, std::abs(expected[3][0]) + std::abs(expected[3][1]) + std::abs(expected[3][2]));
    QVERIFY2(largestDifference(shown, expected) < 1e-4 * size,
             qPrintable(view.partText("skinning")));
    QVERIFY(view.chainText().contains(QString::fromStdString(c.skeleton.name(joint))));
}
#endif

SKIN_WINDOW_TEST_MAIN(TestJointInspector)

#include "tst_joint_inspector.moc"
