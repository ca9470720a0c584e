// Pose mode as a user works it, in the real window on the shipped body walking:
// - typing an angle in the Joint Inspector turns the joint by hand: its world rotation
//   becomes the clip's times the typed rotation, its subtree moves rigidly with it (the CPU
//   twin's mesh checked as a rigid motion about the joint, the viewport image changes), and
//   the slider follows the box;
// - Reset Joint and Reset All put the clip's pose back, "Pose the bind pose" poses the bind
//   pose instead;
// - File ▸ Export Pose writes a one-key .animation whose key, read back, is the pose shown.

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "test_config.h"
#include "ui/body_window.h"
#include "ui/docks/joint_inspector_dock.h"
#include "ui/docks/skeleton_dock.h"
#include "ui/internal/pose_editor.h"
#include "ui/main_window.h"
#include "ui/models/joint_tree_model.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

constexpr int kForearm = 15;  // forearm_l in body.skeleton

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    return glm::length(a - b) <= tolerance;
}

// 1 - |cos(half the angle between them)|, in double after normalising (a float quaternion's
// own length is 1 only to ~1e-7).
double rotationGap(const glm::quat& a, const glm::quat& b) {
    return 1.0 - std::abs(glm::dot(glm::normalize(glm::dquat(a)), glm::normalize(glm::dquat(b))));
}

bool inSubtree(const core::Skeleton& skeleton, int joint, int root) {
    for (; joint >= 0; joint = skeleton.parent(joint))
        if (joint == root) return true;
    return false;
}

// Types `text` into a spin box as a user does: select all, type, Enter.
void typeInto(QDoubleSpinBox* box, const QString& text) {
    auto* edit = box->findChild<QLineEdit*>();
    box->setFocus();
    edit->selectAll();
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}

}  // namespace

class TestMainWindowPose : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void typedAngleTurnsTheJointAndItsSubtree();
    void resetAndBindPose();
    void exportsThePoseAsOneKey();
    void ctrlDragTurnsTheJointAboutTheViewAxis();

private:
    bool openBody();
    ui::internal::PoseEditor* editor() const {
        return m_window->findChild<ui::JointInspectorDock*>()->poseEditor();
    }
    QTemporaryDir m_settingsDir;
    std::unique_ptr<ui::MainWindow> m_window;
};

void TestMainWindowPose::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_main_window_pose"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
    QVERIFY(openBody());
}

bool TestMainWindowPose::openBody() {
    m_window = std::make_unique<ui::MainWindow>();
    if (!showBodyWalking(*m_window)) return false;
    ui::Session& session = *m_window->session();
    session.setPlaying(false);
    session.setTime(0.5);
    session.setSelectedJoint(kForearm);
    return true;
}

void TestMainWindowPose::typedAngleTurnsTheJointAndItsSubtree() {
    ui::Session& session = *m_window->session();
    const core::Character& body = *session.document()->character();
    // The clip's pose at this time, evaluated apart from the Session.
    core::Pose clip;
    core::sample(*session.currentAnimation(), session.time(), {}, clip);
    QCOMPARE(session.pose(), clip);
    const std::vector<glm::vec3> before(session.deformedPositions().begin(),
                                        session.deformedPositions().end());
    QVERIFY(!editor()->resetJointButton()->isEnabled());
    const QImage imageBefore = m_window->viewport()->grabFramebuffer();

    typeInto(editor()->angleBox(2), QStringLiteral("45"));
    QCOMPARE(session.jointEdit(kForearm), glm::vec3(0.0f, 0.0f, 45.0f));
    QCOMPARE(editor()->angleSlider(2)->value(), 90);  // half-degree steps
    QVERIFY(editor()->resetJointButton()->isEnabled());
    QVERIFY2(editor()->summaryText().contains(QLatin1String("1 joint")),
             qPrintable(editor()->summaryText()));
    // The skeleton tree marks the joint (bold italics).
    QAbstractItemModel* tree =
        m_window->findChild<ui::SkeletonDock*>()->findChild<QTreeView*>()->model();
    const QModelIndexList rows = tree->match(tree->index(0, 0), ui::JointTreeModel::JointRole,
                                             kForearm, 1, Qt::MatchRecursive | Qt::MatchExactly);
    QCOMPARE(rows.size(), 1);
    QVERIFY(rows[0].data(Qt::FontRole).value<QFont>().bold());

    // The joint: the clip's world rotation, then 45 degrees about its own z axis.
    const auto f = static_cast<size_t>(kForearm);
    const glm::quat turned =
        clip.orientations[f] * glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1));
    QVERIFY(rotationGap(session.pose().orientations[f], turned) < 1e-6);
    QCOMPARE(session.pose().positions[f], clip.positions[f]);
    // Its parent does not move; the subtree turns about the joint by turn = turned * clip^-1.
    const auto parent = static_cast<size_t>(body.skeleton.parent(kForearm));
    QCOMPARE(session.pose().orientations[parent], clip.orientations[parent]);
    const glm::quat turn = turned * glm::inverse(clip.orientations[f]);
    const glm::vec3 pivot = clip.positions[f];
    const auto after = session.deformedPositions();
    int checked = 0, untouched = 0;
    for (int v = 0; v < body.mesh.vertexCount(); ++v) {
        bool allInSubtree = true, noneInSubtree = true;
        for (const core::Influence& in : body.mesh.influences(v)) {
            if (in.weight == 0.0f) continue;
            const bool inside = inSubtree(body.skeleton, static_cast<int>(in.joint), kForearm);
            allInSubtree = allInSubtree && inside;
            noneInSubtree = noneInSubtree && !inside;
        }
        const auto i = static_cast<size_t>(v);
        if (allInSubtree) {
            QVERIFY2(near(after[i], pivot + turn * (before[i] - pivot), 1e-4f),
                     qPrintable(QString::number(v)));
            ++checked;
        } else if (noneInSubtree) {
            QCOMPARE(after[i], before[i]);
            ++untouched;
        }
    }
    QVERIFY(checked > 100);
    QVERIFY(untouched > 1000);
    // The viewport draws it through the active (GPU) backend.
    QTest::qWait(100);
    QVERIFY(m_window->viewport()->grabFramebuffer() != imageBefore);

    // The slider writes the same edit; the box follows.
    editor()->angleSlider(0)->setValue(-60);
    QCOMPARE(session.jointEdit(kForearm), glm::vec3(-30.0f, 0.0f, 45.0f));
    QCOMPARE(editor()->angleBox(0)->value(), -30.0);
    // Selecting another joint shows that joint's (empty) edit; coming back shows this one.
    session.setSelectedJoint(kForearm + 2);
    QCOMPARE(editor()->angleBox(2)->value(), 0.0);
    session.setSelectedJoint(kForearm);
    QCOMPARE(editor()->angleBox(2)->value(), 45.0);
    // Playing keeps the edit on every frame.
    session.setTime(0.9);
    core::sample(*session.currentAnimation(), 0.9, {}, clip);
    QVERIFY(rotationGap(session.pose().orientations[f],
                        clip.orientations[f] *
                            glm::angleAxis(glm::radians(-30.0f), glm::vec3(1, 0, 0)) *
                            glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1))) < 1e-6);
}

void TestMainWindowPose::resetAndBindPose() {
    ui::Session& session = *m_window->session();
    const core::Character& body = *session.document()->character();
    session.setJointEdit(kForearm, {0, 0, 30});
    session.setJointEdit(3, {10, 0, 0});
    QCOMPARE(session.editedJointCount(), 2);
    QTest::mouseClick(editor()->resetJointButton(), Qt::LeftButton);
    QCOMPARE(session.jointEdit(kForearm), glm::vec3(0.0f));
    QCOMPARE(session.editedJointCount(), 1);
    QVERIFY(editor()->resetAllButton()->isEnabled());
    QTest::mouseClick(editor()->resetAllButton(), Qt::LeftButton);
    QVERIFY(!session.hasPoseEdits());
    core::Pose clip;
    core::sample(*session.currentAnimation(), session.time(), {}, clip);
    QCOMPARE(session.pose(), clip);

    // On the bind pose: the clip is ignored, the edit applies to the bind rotation.
    editor()->onBindBox()->click();
    QVERIFY(session.isPoseOnBind());
    QCOMPARE(session.pose(), body.bindPose);
    session.setJointEdit(kForearm, {0, 90, 0});
    const auto f = static_cast<size_t>(kForearm);
    QVERIFY(rotationGap(session.pose().orientations[f],
                        body.bindPose.orientations[f] *
                            glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0))) < 1e-6);
    editor()->onBindBox()->click();
    QVERIFY(!session.isPoseOnBind());
    session.resetAllEdits();
}

void TestMainWindowPose::exportsThePoseAsOneKey() {
    ui::Session& session = *m_window->session();
    session.setJointEdit(kForearm, {20, -35, 50});
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("posed.animation"));
    QString error;
    QVERIFY2(m_window->exportPose(path, &error), qPrintable(error));
    core::Report report;
    const auto read = core::io::readAnimationFile(
        path.toStdString(), session.document()->character()->skeleton.jointCount(), report,
        session.document()->character()->skeleton.parents());
    QVERIFY2(read, report.text().c_str());
    QCOMPARE(read->frameCount(), 1);
    core::Pose key;
    core::sampleAtKey(*read, 0, key);
    for (int j = 0; j < key.jointCount(); ++j) {
        const auto i = static_cast<size_t>(j);
        QVERIFY2(near(key.positions[i], session.pose().positions[i], 1e-5f),
                 qPrintable(QString::number(j)));
        QVERIFY2(rotationGap(key.orientations[i], session.pose().orientations[i]) < 1e-9,
                 qPrintable(QString::number(j)));
    }
    QVERIFY(!m_window->exportPose(dir.filePath(QStringLiteral("posed.txt")), &error));
    QVERIFY2(error.contains(QLatin1String(".animation")), qPrintable(error));
#if SKIN_HAVE_IMPORT
    const QString glb = dir.filePath(QStringLiteral("posed.glb"));
    QVERIFY2(m_window->exportPose(glb, &error), qPrintable(error));
    QVERIFY(QFileInfo(glb).size() > 1000);
#endif
    session.resetAllEdits();
}

// Ctrl + left drag a quarter turn counter-clockwise around the joint's image: the joint
// turns 90 degrees about the view axis (towards the eye), the camera does not move, and the
// Joint Inspector's boxes show the resulting edit.
void TestMainWindowPose::ctrlDragTurnsTheJointAboutTheViewAxis() {
    ui::Session& session = *m_window->session();
    session.resetAllEdits();
    session.setSelectedJoint(kForearm);
    ui::ViewportWidget* viewport = m_window->viewport();
    const render::OrbitCamera camera = viewport->camera();
    const auto f = static_cast<size_t>(kForearm);
    const glm::quat before = session.pose().orientations[f];
    const QPoint centre = viewport->jointPosition(kForearm).toPoint();
    const int r = 60;
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ControlModifier, centre + QPoint(r, 0));
    for (int step = 1; step <= 9; ++step) {
        const double a = step * M_PI / 18.0;  // 10 degrees a step, counter-clockwise on screen
        QTest::mouseMove(viewport, centre + QPoint(int(std::lround(r * std::cos(a))),
                                                   -int(std::lround(r * std::sin(a)))));
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ControlModifier, centre + QPoint(0, -r));
    QCOMPARE(viewport->camera().yawDeg, camera.yawDeg);
    QCOMPARE(viewport->camera().pitchDeg, camera.pitchDeg);
    QCOMPARE(session.selectedJoint(), kForearm);  // not a pick
    const glm::quat expected = glm::angleAxis(glm::radians(90.0f), -camera.forward()) * before;
    QVERIFY2(rotationGap(session.pose().orientations[f], expected) < 2e-4,
             qPrintable(QString::number(rotationGap(session.pose().orientations[f], expected))));
    const glm::vec3 edit = session.jointEdit(kForearm);
    QVERIFY(glm::length(edit) > 45.0f);
    QCOMPARE(editor()->angleBox(0)->value(), std::round(double(edit.x) * 10.0) / 10.0);
    session.resetAllEdits();
}

SKIN_WINDOW_TEST_MAIN(TestMainWindowPose)
#include "tst_main_window_pose.moc"
