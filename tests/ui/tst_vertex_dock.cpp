// The Vertex dock (a picked vertex's derivation) in the real main window, with the GPU
// read-back (needs a display with OpenGL: xvfb-run in CI).
//
// - a vertex picked in the viewport: its influences' contributions sum to the position
//   shown, which is the seed formula computed here by hand; the GPU backend's read-back
//   differs from it by less than 0.1 mm;
// - the view follows the timeline, and the backend: the GPU backend of the method is found
//   for a CPU backend, none for rigid skinning;
// - dual quaternion skinning shows the blend, which is the signed, weighted sum of the
//   joints' rotations computed here, and its normalisation;
// - Copy puts the derivation on the clipboard;
// - imported models (Testwuson.X, BCN_Epileptic.X) show numbers.

#include <QAction>
#include <QClipboard>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <limits>

#include "core/quaternion.h"
#include "inspector_views_support.h"
#include "ui/docks/vertex_dock.h"
#include "ui/models/vertex_derivation_model.h"
#include "ui/window_test_setup.h"

using namespace inspector_views;
using Model = ui::VertexDerivationModel;

namespace {

constexpr double kGpuToleranceMm = 0.1;

glm::dvec3 vec3Of(const QString& text) {
    const QVector<double> v = numbers(text);
    if (v.size() < 3) return glm::dvec3(std::nan(""));
    return {v[0], v[1], v[2]};
}

// The seed formula by hand: sum over influences of w (p_j + q_j local), in double.
glm::dvec3 seedFormula(const core::Character& c, const core::Pose& pose, int vertex) {
    glm::dvec3 sum(0.0);
    for (const core::Influence& in : c.mesh.influences(vertex)) {
        const glm::dquat q = glm::normalize(glm::dquat(pose.orientations[in.joint]));
        sum +=
            double(in.weight) * (glm::dvec3(pose.positions[in.joint]) + q * glm::dvec3(in.local));
    }
    return sum;
}

int nonZeroInfluences(const core::Character& c, int vertex) {
    int n = 0;
    for (const core::Influence& in : c.mesh.influences(vertex)) n += in.weight > 0.0f ? 1 : 0;
    return n;
}

// A vertex with at least two influences whose dominant one is `joint`.
int blendedVertexOf(const core::Character& c, int joint) {
    for (int v = 0; v < c.mesh.vertexCount(); ++v)
        if (nonZeroInfluences(c, v) >= 2 &&
            int(c.mesh.influences(v)[size_t(c.mesh.dominantSlot(v))].joint) == joint)
            return v;
    return -1;
}

// The front-most triangle's centre, clicked: returns the picked vertex (-1: none).
int clickNearestTriangle(ui::MainWindow& window) {
    ui::Session& session = *window.session();
    const std::span<const glm::vec3> positions = session.deformedPositions();
    const std::span<const std::uint32_t> triangles =
        session.document()->character()->mesh.triangles();
    const glm::vec3 eye = window.viewport()->camera().eye();
    size_t nearest = 0;
    float nearestDistance = std::numeric_limits<float>::max();
    for (size_t t = 0; t < triangles.size(); t += 3) {
        const glm::vec3 centre =
            (positions[triangles[t]] + positions[triangles[t + 1]] + positions[triangles[t + 2]]) /
            3.0f;
        if (glm::length(centre - eye) < nearestDistance) {
            nearestDistance = glm::length(centre - eye);
            nearest = t;
        }
    }
    QPointF target;
    for (size_t k = 0; k < 3; ++k)
        target += window.viewport()->vertexPosition(int(triangles[nearest + k])) / 3.0;
    QTest::mouseClick(window.viewport(), Qt::LeftButton, {}, target.toPoint());
    return session.selectedVertex();
}

// The dock in front, once its tab is chosen from the View menu.
ui::VertexDock* showDock(ui::MainWindow& window) {
    ui::VertexDock* dock = window.vertexDock();
    if (!dock->isVisible()) dock->toggleViewAction()->trigger();  // closed: View ▸ Vertex opens it
    dock->raise();
    (void)QTest::qWaitFor([dock] { return dock->isVisible(); });  // the caller checks
    return dock;
}

}  // namespace

class TestVertexDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();

    void inTheViewMenuAndEmptyWithoutAVertex();
    void pickedVertexSumsAndMatchesTheGpu();
    void followsTheTimeline();
    void otherMethodsFindTheirGpuBackend();
    void dualQuaternionShowsTheBlend();
    void copyPutsTheDerivationOnTheClipboard();
    // Defects found by trying the dock (each was seen on screen):
    void dualQuaternionColumnsFitTheDock();
    void differenceShowsMicrometres();
    void sumsSitUnderTheTerms();
#if SKIN_HAVE_IMPORT
    void importedModelsShowNumbers_data();
    void importedModelsShowNumbers();
#endif

private:
    QTemporaryDir m_settingsDir;
};

void TestVertexDock::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_vertex_dock"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestVertexDock::init() {
    QSettings().clear();
}

void TestVertexDock::inTheViewMenuAndEmptyWithoutAVertex() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::VertexDock* dock = window->vertexDock();
    QCOMPARE(dock->objectName(), QStringLiteral("vertexDock"));
    bool listed = false;
    for (QAction* action : window->findChildren<QAction*>())
        listed = listed || action == dock->toggleViewAction();
    QVERIFY(listed);
    showDock(*window);
    QVERIFY(dock->isVisible());
    QVERIFY(
        dock->fieldText(QStringLiteral("vertexTitle")).contains(QStringLiteral("pick a vertex")));
    QCOMPARE(dock->model()->rowCount(), 0);
    QVERIFY(!dock->copyButton()->isEnabled());
}

void TestVertexDock::pickedVertexSumsAndMatchesTheGpu() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    QCOMPARE(session.backendName(), QStringLiteral("gpu-lbs-seed"));
    session.setSkeletonVisible(false);  // clicks go to the mesh
    session.setTime(2.0);
    ui::VertexDock* dock = showDock(*window);
    const int picked = clickNearestTriangle(*window);
    QVERIFY(picked >= 0);
    QCOMPARE(dock->derivation().vertex, picked);
    const core::Character& c = *session.document()->character();
    QCOMPARE(dock->model()->rowCount(), nonZeroInfluences(c, picked));

    // The contributions as shown (4 decimals) sum to the position shown.
    glm::dvec3 sum(0.0);
    for (int row = 0; row < dock->model()->rowCount(); ++row)
        sum += vec3Of(dock->model()->index(row, Model::ContributionColumn).data().toString());
    const glm::dvec3 shown = vec3Of(dock->fieldText(QStringLiteral("cpuPosition")));
    QVERIFY2(glm::length(sum - shown) < 1e-4 * dock->model()->rowCount(),
             qPrintable(dock->fieldText("cpuPosition")));
    QVERIFY(glm::length(vec3Of(dock->fieldText(QStringLiteral("sum"))) - shown) < 2e-6);
    // The position is the seed formula, and what the viewport's CPU twin computed.
    QVERIFY(glm::length(shown - seedFormula(c, session.pose(), picked)) < 2e-6);
    QVERIFY(glm::length(shown - glm::dvec3(session.deformedPositions()[size_t(picked)])) < 1e-5);

    // The active backend runs on the GPU: its read-back, within 0.1 mm.
    QTRY_COMPARE(dock->gpuBackend(), QStringLiteral("gpu-lbs-seed"));
    QVERIFY(
        dock->fieldText(QStringLiteral("gpuSource")).contains(QStringLiteral("active backend")));
    QVERIFY2(dock->gpuDifferenceMm() >= 0.0 && dock->gpuDifferenceMm() < kGpuToleranceMm,
             qPrintable(dock->fieldText("difference")));
    qInfo("vertex %d: CPU vs GPU (gpu-lbs-seed) %.6f mm", picked, dock->gpuDifferenceMm());
    const glm::dvec3 gpu = vec3Of(dock->fieldText(QStringLiteral("gpuPosition")));
    QVERIFY(std::abs(glm::length(gpu - shown) * 1000.0 - dock->gpuDifferenceMm()) < 2e-3);
}

void TestVertexDock::followsTheTimeline() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    const int vertex = blendedVertexOf(c, c.skeleton.findJoint("forearm_l"));
    QVERIFY(vertex >= 0);
    ui::VertexDock* dock = showDock(*window);
    session.setSelectedVertex(vertex);
    session.setTime(0.0);
    const glm::dvec3 atStart = vec3Of(dock->fieldText(QStringLiteral("cpuPosition")));
    session.setTime(1.0);
    QVERIFY(dock->fieldText(QStringLiteral("vertexTitle")).contains(QStringLiteral("1.000 s")));
    const glm::dvec3 later = vec3Of(dock->fieldText(QStringLiteral("cpuPosition")));
    QVERIFY(glm::length(later - atStart) > 1e-3);  // the forearm turned a quarter
    QVERIFY(glm::length(later - seedFormula(c, session.pose(), vertex)) < 2e-6);
    QTRY_VERIFY(dock->gpuDifferenceMm() >= 0.0);
    QVERIFY(dock->gpuDifferenceMm() < kGpuToleranceMm);
    QVERIFY(glm::length(dock->gpuPosition() - later) < 1e-4);  // the GPU's, at the new time
}

void TestVertexDock::otherMethodsFindTheirGpuBackend() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    const int vertex = blendedVertexOf(c, c.skeleton.findJoint("forearm_l"));
    ui::VertexDock* dock = showDock(*window);
    session.setSelectedVertex(vertex);
    session.setTime(1.5);
    // A CPU backend: the first GPU backend of its method.
    session.setBackendName(QStringLiteral("cpu-lbs-palette"));
    QTRY_COMPARE(dock->gpuBackend(), QStringLiteral("gpu-lbs-palette"));
    QVERIFY(
        dock->fieldText(QStringLiteral("gpuSource")).contains(QStringLiteral("first GPU backend")));
    QVERIFY(dock->gpuDifferenceMm() >= 0.0 && dock->gpuDifferenceMm() < kGpuToleranceMm);
    QVERIFY(dock->fieldText(QStringLiteral("vertexTitle")).contains(QStringLiteral("lbs-palette")));
    // Rigid skinning has no GPU backend; only the dominant influence counts.
    session.setBackendName(QStringLiteral("cpu-rigid"));
    QTRY_VERIFY(dock->fieldText(QStringLiteral("gpuSource")).contains(QStringLiteral("none")));
    QVERIFY(dock->gpuBackend().isEmpty());
    QCOMPARE(dock->gpuDifferenceMm(), -1.0);
    QCOMPARE(dock->model()->rowCount(), 1);
    const core::Influence& dominant =
        c.mesh.influences(vertex)[size_t(c.mesh.dominantSlot(vertex))];
    QCOMPARE(dock->model()->index(0, 0).data(Model::JointRole).toInt(), int(dominant.joint));
}

void TestVertexDock::dualQuaternionShowsTheBlend() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    const int vertex = blendedVertexOf(c, c.skeleton.findJoint("forearm_l"));
    ui::VertexDock* dock = showDock(*window);
    session.setBackendName(QStringLiteral("gpu-dqs"));
    session.setSelectedVertex(vertex);
    session.setTime(1.0);
    // The blend, computed here: sum of s_k w_k r_k, r_k = q_pose conj(q_bind), s_k the sign
    // that puts r_k on the dominant influence's side.
    const core::Pose& pose = session.pose();
    auto rotation = [&](std::uint32_t j) {
        return glm::normalize(glm::dquat(pose.orientations[j]) *
                              glm::conjugate(glm::dquat(c.bindPose.orientations[j])));
    };
    const glm::dquat pivot =
        rotation(c.mesh.influences(vertex)[size_t(c.mesh.dominantSlot(vertex))].joint);
    glm::dquat blend(0.0, 0.0, 0.0, 0.0);
    int row = 0;
    for (const core::Influence& in : c.mesh.influences(vertex)) {
        if (in.weight == 0.0f) continue;
        const glm::dquat r = rotation(in.joint);
        const bool flipped = glm::dot(r, pivot) < 0.0;
        blend += (flipped ? -1.0 : 1.0) * double(in.weight) * r;
        QCOMPARE(dock->model()->index(row++, 0).data(Model::FlippedRole).toBool(), flipped);
    }
    QVERIFY(dock->fieldText(QStringLiteral("blendReal")).size() > 1);
    const QVector<double> shownBlend =
        numbers(dock->fieldText(QStringLiteral("blendReal")));  // r x y z w, d x y z w
    QCOMPARE(shownBlend.size(), 8);
    const glm::dquat shownReal(shownBlend[3], shownBlend[0], shownBlend[1], shownBlend[2]);
    QVERIFY2(glm::length(shownReal - blend) < 1e-4, qPrintable(dock->fieldText("blendReal")));
    const QVector<double> normalised = numbers(dock->fieldText(QStringLiteral("normalizedReal")));
    QCOMPARE(normalised.size(), 8);
    const glm::dquat unit(normalised[3], normalised[0], normalised[1], normalised[2]);
    QVERIFY(std::abs(glm::length(unit) - 1.0) < 1e-4);
    QVERIFY(glm::length(unit - blend / glm::length(blend)) < 1e-4);
    QVERIFY(!dock->fieldText(QStringLiteral("flipped")).isEmpty());
    QTRY_COMPARE(dock->gpuBackend(), QStringLiteral("gpu-dqs"));
    QVERIFY(dock->gpuDifferenceMm() >= 0.0 && dock->gpuDifferenceMm() < kGpuToleranceMm);
    qInfo("vertex %d: CPU vs GPU (gpu-dqs) %.6f mm", vertex, dock->gpuDifferenceMm());
}

void TestVertexDock::copyPutsTheDerivationOnTheClipboard() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    const int vertex = blendedVertexOf(c, c.skeleton.findJoint("forearm_l"));
    ui::VertexDock* dock = showDock(*window);
    session.setSelectedVertex(vertex);
    QTRY_VERIFY(dock->gpuDifferenceMm() >= 0.0);
    QGuiApplication::clipboard()->setText(QStringLiteral("before"));
    QTest::mouseClick(dock->copyButton(), Qt::LeftButton);
    const QString text = QGuiApplication::clipboard()->text();
    QCOMPARE(text, dock->derivationText());
    QVERIFY(text.startsWith(QStringLiteral("vertex %1 ").arg(vertex)));
    QVERIFY(text.contains(QStringLiteral("forearm_l")));
    // The copied position (6 decimals) is the seed formula.
    const QVector<double> copied = numbersAfter(text, QStringLiteral("cpu reference"), 3);
    QCOMPARE(copied.size(), 3);
    QVERIFY(glm::length(glm::dvec3(copied[0], copied[1], copied[2]) -
                        seedFormula(c, session.pose(), vertex)) < 2e-6);
    QVERIFY(text.contains(QStringLiteral("gpu gpu-lbs-seed read back")));
}

// The dual quaternions, two per cell on one line each, ran past the dock's right edge: the
// s·w·q column was cut off and the sign column out of view.
void TestVertexDock::dualQuaternionColumnsFitTheDock() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    ui::VertexDock* dock = showDock(*window);
    session.setBackendName(QStringLiteral("gpu-dqs"));
    session.setSelectedVertex(blendedVertexOf(c, c.skeleton.findJoint("forearm_l")));
    session.setTime(1.0);
    QTableView* table = dock->table();
    QTRY_VERIFY(table->isVisible());
    for (int column :
         {int(Model::ContributionColumn), int(Model::DualColumn), int(Model::SignColumn)})
        QVERIFY(!table->isColumnHidden(column));
    QTest::qWait(20);
    int right = 0;
    for (int column = 0; column < Model::ColumnCount; ++column)
        if (!table->isColumnHidden(column))
            right =
                std::max(right, table->columnViewportPosition(column) + table->columnWidth(column));
    QVERIFY2(right <= table->viewport()->width(),
             qPrintable(QStringLiteral("%1 > %2").arg(right).arg(table->viewport()->width())));
    // Every component is there: 4 lines of real and 4 of dual part.
    QCOMPARE(numbers(dock->model()->index(0, Model::ContributionColumn).data().toString()).size(),
             4);
    QCOMPARE(numbers(dock->model()->index(0, Model::DualColumn).data().toString()).size(), 4);
    // Linear blending has no dual part and no sign: the columns go.
    session.setBackendName(QStringLiteral("gpu-lbs-seed"));
    QVERIFY(table->isColumnHidden(Model::DualColumn) && table->isColumnHidden(Model::SignColumn));
}

// The difference was shown with 4 decimals: a 0.02 µm read-back difference read "0.0000 mm".
void TestVertexDock::differenceShowsMicrometres() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    ui::VertexDock* dock = showDock(*window);
    session.setSelectedVertex(blendedVertexOf(c, c.skeleton.findJoint("forearm_l")));
    session.setTime(1.3);
    QTRY_VERIFY(dock->gpuDifferenceMm() >= 0.0);
    const QVector<double> shown = numbers(dock->fieldText(QStringLiteral("difference")));
    QCOMPARE(shown.size(), 1);
    QVERIFY2(std::abs(shown[0] - dock->gpuDifferenceMm()) <= 5e-7,
             qPrintable(dock->fieldText("difference")));
}

// The table took the dock's height whatever its rows, leaving the sums at the bottom edge.
void TestVertexDock::sumsSitUnderTheTerms() {
    auto window = openWindow({shipped("mesh/body.basemesh"), shipped("anim/twist.animation")});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    ui::VertexDock* dock = showDock(*window);
    session.setSelectedVertex(blendedVertexOf(c, c.skeleton.findJoint("forearm_l")));
    QTRY_VERIFY(dock->gpuDifferenceMm() >= 0.0);
    QTest::qWait(20);
    QTableView* table = dock->table();
    const auto* sum = dock->findChild<QLabel*>(QStringLiteral("sum"));
    QVERIFY(sum && sum->isVisible());
    const int tableBottom = table->mapTo(dock, QPoint(0, table->height())).y();
    QVERIFY2(sum->mapTo(dock, QPoint(0, 0)).y() - tableBottom < 30,
             "the sum right under the table");
    // And the table shows every row without scrolling.
    QCOMPARE(table->verticalScrollBar()->maximum(), 0);
}

#if SKIN_HAVE_IMPORT
void TestVertexDock::importedModelsShowNumbers_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("Testwuson.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/Testwuson.X");
    QTest::newRow("BCN_Epileptic.X") << QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/X/BCN_Epileptic.X");
}

void TestVertexDock::importedModelsShowNumbers() {
    QFETCH(QString, file);
    auto window = openWindow({file});
    QVERIFY(window);
    ui::Session& session = *window->session();
    const core::Character& c = *session.document()->character();
    int vertex = 0;
    while (vertex < c.mesh.vertexCount() && nonZeroInfluences(c, vertex) < 2) ++vertex;
    if (vertex == c.mesh.vertexCount()) vertex = 0;
    ui::VertexDock* dock = showDock(*window);
    session.setTime(session.duration() / 2.0);
    session.setSelectedVertex(vertex);
    const glm::dvec3 shown = vec3Of(dock->fieldText(QStringLiteral("cpuPosition")));
    QVERIFY2(std::isfinite(glm::length(shown)), qPrintable(dock->fieldText("cpuPosition")));
    QCOMPARE(dock->model()->rowCount(), nonZeroInfluences(c, vertex));
    // The active backend's CPU twin computes the image's positions: the same, to float.
    const double size = std::max(1.0, glm::length(shown));
    QVERIFY(glm::length(shown - glm::dvec3(session.deformedPositions()[size_t(vertex)])) <
            1e-5 * size);
    QTRY_VERIFY(!dock->gpuBackend().isEmpty());
    QVERIFY2(dock->gpuDifferenceMm() >= 0.0 && dock->gpuDifferenceMm() < kGpuToleranceMm * size,
             qPrintable(dock->fieldText("difference")));
}
#endif

SKIN_WINDOW_TEST_MAIN(TestVertexDock)

#include "tst_vertex_dock.moc"
