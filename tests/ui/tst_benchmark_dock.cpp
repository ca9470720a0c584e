// The Benchmark dock driven as a user would (QTest clicks), on the arm fixture: needs a
// display (xvfb-run in CI) for the GPU case and the main window.
//
// - Run is disabled without a character and says why;
// - its options start at the runner's defaults (what `skinspect-cli bench` uses);
// - a run of cpu-lbs-seed at the character's own size fills the table and the chart with
//   plausible figures, and Export CSV writes the runner's CSV;
// - Cancel during a long run stops it and leaves the dock usable; a new run clears;
// - a GPU backend runs (on the worker thread's own context) once the viewport has one;
// - loading another character, or closing the window, mid-run cancels it cleanly.

#include <QAction>
#include <QApplication>
#include <QBarSeries>
#include <QBarSet>
#include <QCheckBox>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "core/benchmark_runner.h"
#include "test_config.h"
#include "ui/docks/benchmark_dock.h"
#include "ui/internal/benchmark_chart.h"
#include "ui/internal/benchmark_table_model.h"
#include "ui/main_window.h"
#include "ui/session.h"
#include "ui/viewport_widget.h"
#include "ui/window_test_setup.h"

namespace {

using Model = ui::internal::BenchmarkTableModel;

QString data(const QString& file) {
    return QStringLiteral(SKIN_TEST_DATA_DIR "/") + file;
}

constexpr int kRunMs = 120000;  // generous: CI machines are slow and shared

// Checks exactly the listed backends and sizes (0 = as loaded); the baseline stays checked.
void choose(ui::BenchmarkDock& dock, const QStringList& backends, const QList<qulonglong>& sizes) {
    for (int row = 0; row < dock.backendList()->count(); ++row) {
        QListWidgetItem* item = dock.backendList()->item(row);
        if (item->flags() & Qt::ItemIsUserCheckable)
            item->setCheckState(
                backends.contains(item->data(ui::BenchmarkDock::kValueRole).toString())
                    ? Qt::Checked
                    : Qt::Unchecked);
    }
    for (int row = 0; row < dock.sizeList()->count(); ++row) {
        QListWidgetItem* item = dock.sizeList()->item(row);
        item->setCheckState(sizes.contains(item->data(ui::BenchmarkDock::kValueRole).toULongLong())
                                ? Qt::Checked
                                : Qt::Unchecked);
    }
}

QListWidgetItem* backendItem(const ui::BenchmarkDock& dock, const QString& name) {
    for (int row = 0; row < dock.backendList()->count(); ++row)
        if (dock.backendList()->item(row)->data(ui::BenchmarkDock::kValueRole).toString() == name)
            return dock.backendList()->item(row);
    return nullptr;
}

const core::BenchResult* find(const std::vector<core::BenchResult>& results,
                              const std::string& backend) {
    for (const core::BenchResult& r : results)
        if (r.backend == backend) return &r;
    return nullptr;
}

// The figures of a finished case hang together (independent of the machine's speed).
void verifyPlausible(const core::BenchResult& r, std::size_t vertices, int runs, int frames) {
    QVERIFY2(r.error.empty(), r.error.c_str());
    QCOMPARE(r.vertices, vertices);
    QCOMPARE(r.runs, runs);
    QCOMPARE(r.frames, frames);
    QVERIFY(r.msPerFrame > 0);
    QVERIFY(r.msPerFrameMin > 0 && r.msPerFrameMin <= r.msPerFrame &&
            r.msPerFrame <= r.msPerFrameMax);
    QVERIFY(qFuzzyCompare(r.verticesPerSecond, double(vertices) / (r.msPerFrame / 1000.0)));
}

}  // namespace

class TestBenchmarkDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();

    void runDisabledWithoutCharacter();
    void optionsStartAtRunnerDefaults();
    void runFillsTableAndChart();
    void exportWritesRunnerCsv();
    void cancelStopsAndDockStaysUsable();
    void threadCountsRepeatOnlyThreadedBackends();
    void newCharacterCancelsRun();
    void gpuBackendRunsWithContext();
    void closingWindowMidRunJoins();

private:
    // A shown dock on a Session with the arm and its bend clip loaded.
    bool openArm(ui::Session& session, ui::BenchmarkDock& dock);
    // Clicks Run and waits for the end; false when it did not finish.
    bool runToEnd(ui::BenchmarkDock& dock);
    std::unique_ptr<ui::MainWindow> openWindow();
    QTemporaryDir m_settingsDir;
};

void TestBenchmarkDock::initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    isolateWindowSettings(m_settingsDir, QStringLiteral("tst_benchmark_dock"));
    if (QGuiApplication::platformName() == QLatin1String("offscreen"))
        QSKIP("needs a display with OpenGL 3.3: run under xvfb-run (as CI does)");
}

void TestBenchmarkDock::init() {
    QSettings().clear();
}

bool TestBenchmarkDock::openArm(ui::Session& session, ui::BenchmarkDock& dock) {
    dock.setSession(&session);
    dock.resize(1200, 360);
    dock.show();
    if (!QTest::qWaitForWindowExposed(&dock)) return false;
    session.document()->openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    return session.document()->waitForIdle() && session.document()->hasCharacter() &&
           session.currentClip() == 0;
}

bool TestBenchmarkDock::runToEnd(ui::BenchmarkDock& dock) {
    QSignalSpy finished(&dock, &ui::BenchmarkDock::runFinished);
    if (!dock.runButton()->isEnabled()) return false;
    QTest::mouseClick(dock.runButton(), Qt::LeftButton);
    if (!dock.isRunning()) return false;
    return finished.wait(kRunMs) && !finished.front().at(0).toBool() &&
           finished.front().at(1).toString().isEmpty();
}

std::unique_ptr<ui::MainWindow> TestBenchmarkDock::openWindow() {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1400, 900);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    window->openFiles({data("arm.basemesh"), data("arm_bend.animation")});
    if (!window->session()->document()->waitForIdle() ||
        !window->session()->document()->hasCharacter())
        return nullptr;
    if (window->viewport()->grabFramebuffer().isNull()) return nullptr;  // initialises GL
    window->benchmarkDock()->toggleViewAction()->trigger();              // View ▸ Benchmark
    return window;
}

void TestBenchmarkDock::runDisabledWithoutCharacter() {
    ui::Session session;
    ui::BenchmarkDock dock;
    dock.setSession(&session);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QVERIFY(!dock.runButton()->isEnabled());
    QVERIFY(!dock.cancelButton()->isEnabled());
    QVERIFY(!dock.exportButton()->isEnabled());
    auto* hint = dock.findChild<QLabel*>(QStringLiteral("benchmarkHint"));
    QVERIFY(hint && hint->isVisible());
    QVERIFY(hint->text().contains(QStringLiteral("Open a character")));
    QVERIFY(!dock.run());

    session.document()->openCharacter(data("arm.basemesh"));
    QVERIFY(session.document()->waitForIdle() && session.document()->hasCharacter());
    QVERIFY(dock.runButton()->isEnabled());
    QVERIFY(!hint->isVisible());
    QVERIFY(dock.sizeList()->item(0)->text().contains(
        QString::number(session.document()->character()->mesh.vertexCount())));
    // Nothing to run: Run goes off again.
    choose(dock, {}, {});
    QVERIFY(!dock.runButton()->isEnabled());
}

void TestBenchmarkDock::optionsStartAtRunnerDefaults() {
    ui::Session session;
    ui::BenchmarkDock dock;
    dock.setSession(&session);
    const core::BenchConfig defaults;
    QCOMPARE(dock.framesSpin()->value(), defaults.frames);
    QCOMPARE(dock.runsSpin()->value(), defaults.runs);
    QCOMPARE(dock.positionsOnlyCheck()->isChecked(), !defaults.normals);
    QCOMPARE(dock.threadChecks().size(), 3);
    QVERIFY(dock.threadChecks()[0]->isChecked());  // 1 thread, the runner's default
    QVERIFY(!dock.threadChecks()[1]->isChecked() && !dock.threadChecks()[2]->isChecked());
    // Every registered backend is listed; the CPU ones start checked.
    const std::vector<core::BackendInfo> registered = session.backends().list();
    QCOMPARE(dock.backendList()->count(), int(registered.size()));
    for (const core::BackendInfo& info : registered) {
        QListWidgetItem* item = backendItem(dock, QString::fromStdString(info.name));
        QVERIFY(item);
        QCOMPARE(item->checkState() == Qt::Checked, info.device == core::SkinningDevice::Cpu);
    }
    // The sizes: as loaded, then the replicated ones.
    QCOMPARE(dock.sizeList()->count(), 1 + int(std::size(ui::BenchmarkDock::kSizes)));
    QCOMPARE(dock.sizeList()->item(0)->data(ui::BenchmarkDock::kValueRole).toULongLong(), 0ull);
    QCOMPARE(dock.sizeList()->item(4)->data(ui::BenchmarkDock::kValueRole).toULongLong(),
             4'000'000ull);
}

void TestBenchmarkDock::runFillsTableAndChart() {
    ui::Session session;
    ui::BenchmarkDock dock;
    QVERIFY(openArm(session, dock));
    const auto vertices =
        static_cast<std::size_t>(session.document()->character()->mesh.vertexCount());
    choose(dock, {QStringLiteral("cpu-lbs-seed")}, {0});
    dock.framesSpin()->setValue(5);
    dock.runsSpin()->setValue(3);
    QSignalSpy started(&dock, &ui::BenchmarkDock::runStarted);
    QVERIFY(runToEnd(dock));
    QCOMPARE(started.count(), 1);

    // The baseline runs first whenever the registry has it, then the chosen backend.
    const bool hasBaseline = session.backends().find(core::kBaselineBackend) != nullptr;
    const std::vector<core::BenchResult>& results = dock.results();
    QCOMPARE(int(results.size()), hasBaseline ? 2 : 1);
    QCOMPARE(results.back().backend, std::string("cpu-lbs-seed"));
    const core::BenchResult& seed = results.back();
    verifyPlausible(seed, vertices, 3, 5);
    QCOMPARE(seed.threads, 1);
    QCOMPARE(seed.device, core::SkinningDevice::Cpu);
    if (hasBaseline) {
        QCOMPARE(results.front().backend, std::string(core::kBaselineBackend));
        QVERIFY(qFuzzyCompare(results.front().ratioToBaseline, 1.0));
        QVERIFY(seed.ratioToBaseline > 0);
    }

    // The table shows the same rows.
    QAbstractItemModel* model = dock.table()->model();
    QCOMPARE(model->rowCount(), int(results.size()));
    const int last = model->rowCount() - 1;
    QCOMPARE(model->index(last, Model::Backend).data().toString(), QStringLiteral("cpu-lbs-seed"));
    QCOMPARE(model->index(last, Model::Vertices).data(Model::kValueRole).toULongLong(),
             qulonglong(vertices));
    QCOMPARE(model->index(last, Model::Threads).data().toInt(), 1);
    QVERIFY(model->index(last, Model::MsPerFrame).data(Model::kValueRole).toDouble() > 0);
    QVERIFY(model->index(last, Model::MVerticesPerSecond).data(Model::kValueRole).toDouble() > 0);
    QVERIFY(!model->index(last, Model::MsPerFrame).data().toString().isEmpty());

    // The chart: one size group, a bar per backend, the seed's bar positive.
    ui::internal::BenchmarkChart* chart = dock.chart();
    QCOMPARE(chart->categories().size(), 1);
    QCOMPARE(chart->series()->count(), int(results.size()));
    const QBarSet* seedBars = chart->series()->barSets().back();
    QCOMPARE(seedBars->label(), QStringLiteral("cpu-lbs-seed"));
    QVERIFY(seedBars->at(0) > 0);
    QVERIFY(qFuzzyCompare(seedBars->at(0), seed.verticesPerSecond / 1e6));

    // Progress complete, the machine measured and shown, Run back, Export possible.
    QCOMPARE(dock.progressBar()->value(), dock.progressBar()->maximum());
    QCOMPARE(dock.progressBar()->maximum(), int(results.size()));
    QVERIFY(dock.machine().copyBytesPerSecond > 0);
    QVERIFY(dock.machine().hardwareThreads >= 1);
    QVERIFY(dock.machineLabel()->text().contains(QString::fromStdString(dock.machine().cpuModel)));
    QVERIFY(dock.runButton()->isEnabled());
    QVERIFY(!dock.cancelButton()->isEnabled());
    QVERIFY(dock.exportButton()->isEnabled());

    // A new run replaces the results instead of adding to them.
    QVERIFY(runToEnd(dock));
    QCOMPARE(int(dock.results().size()), int(results.size()));
    QCOMPARE(model->rowCount(), int(results.size()));
}

void TestBenchmarkDock::exportWritesRunnerCsv() {
    ui::Session session;
    ui::BenchmarkDock dock;
    QVERIFY(openArm(session, dock));
    choose(dock, {QStringLiteral("cpu-lbs-seed"), QStringLiteral("cpu-rigid")}, {0, 10'000});
    dock.framesSpin()->setValue(3);
    dock.runsSpin()->setValue(2);
    QVERIFY(runToEnd(dock));
    const int rows = int(dock.results().size());
    QVERIFY(rows >= 4);  // two backends at two sizes, the baseline besides
    QCOMPARE(dock.chart()->categories().size(), 2);

    // Through the button and its dialog, as a user does.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("bench.csv"));
    QTest::mouseClick(dock.exportButton(), Qt::LeftButton);
    QFileDialog* dialog = nullptr;
    QTRY_VERIFY((dialog = dock.findChild<QFileDialog*>(QStringLiteral("benchmarkCsvDialog"))) !=
                nullptr);
    QVERIFY(dialog->isVisible());
    dialog->selectFile(path);
    static_cast<QDialog*>(dialog)->accept();  // what the Save button does
    QTRY_VERIFY(QFileInfo::exists(path));

    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
    const QByteArray text = file.readAll();
    const QList<QByteArray> lines = text.trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + rows);
    QVERIFY(lines.front().startsWith("backend,device,simd_target,vertices,threads"));
    for (int i = 1; i <= rows; ++i) {
        const core::BenchResult& r = dock.results()[std::size_t(i - 1)];
        QVERIFY(lines.at(i).startsWith(QByteArray::fromStdString(r.backend + ",cpu,")));
        QVERIFY(lines.at(i).contains(QByteArray::number(qulonglong(r.vertices))));
        QCOMPARE(lines.at(i).count(','), lines.front().count(','));
    }
    const auto rowsOf = [&](const QByteArray& backend) {
        return std::count_if(lines.begin(), lines.end(),
                             [&](const QByteArray& l) { return l.startsWith(backend + ','); });
    };
    QCOMPARE(rowsOf("cpu-rigid"), 2);  // one per size
    QCOMPARE(rowsOf("cpu-lbs-seed"), 2);
    // Exactly the CLI's --csv for the same results and machine.
    QCOMPARE(text.toStdString(), core::benchResultsToCsv(dock.machine(), dock.results()));
    QVERIFY(dock.statusLabel()->text().contains(QStringLiteral("bench.csv")));

    // A path that cannot be written fails with a message.
    QString error;
    QVERIFY(!dock.exportCsv(dir.filePath(QStringLiteral("missing/dir/bench.csv")), &error));
    QVERIFY(error.contains(QStringLiteral("Cannot write")));
}

void TestBenchmarkDock::cancelStopsAndDockStaysUsable() {
    ui::Session session;
    ui::BenchmarkDock dock;
    QVERIFY(openArm(session, dock));
    // Hours of work if left alone: 1M vertices, every CPU backend, many frames.
    choose(dock, {QStringLiteral("cpu-lbs-seed"), QStringLiteral("cpu-rigid")}, {1'000'000});
    dock.framesSpin()->setValue(100'000);
    QSignalSpy finished(&dock, &ui::BenchmarkDock::runFinished);
    QTest::mouseClick(dock.runButton(), Qt::LeftButton);
    QVERIFY(dock.isRunning());
    QVERIFY(dock.cancelButton()->isEnabled());
    QVERIFY(!dock.runButton()->isEnabled());
    QVERIFY(!dock.framesSpin()->isEnabled());
    QTest::qWait(300);  // the GUI thread processes events meanwhile
    QVERIFY(dock.isRunning());
    QTest::mouseClick(dock.cancelButton(), Qt::LeftButton);
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.count(), 1);
    QVERIFY(finished.front().at(0).toBool());  // cancelled
    QVERIFY(!dock.isRunning());
    QVERIFY(dock.results().empty());  // no case of 100 000 frames x 7 runs finished
    QVERIFY(dock.statusLabel()->text().contains(QStringLiteral("Cancelled")));
    QVERIFY(dock.runButton()->isEnabled());
    QVERIFY(!dock.cancelButton()->isEnabled());

    // Usable again: a short run completes.
    choose(dock, {QStringLiteral("cpu-lbs-seed")}, {0});
    dock.framesSpin()->setValue(3);
    dock.runsSpin()->setValue(1);
    QVERIFY(runToEnd(dock));
    QVERIFY(find(dock.results(), "cpu-lbs-seed"));
}

void TestBenchmarkDock::threadCountsRepeatOnlyThreadedBackends() {
    ui::Session session;
    ui::BenchmarkDock dock;
    QVERIFY(openArm(session, dock));
    QStringList cpu;
    for (const core::BackendInfo& info : session.backends().list())
        if (info.device == core::SkinningDevice::Cpu) cpu << QString::fromStdString(info.name);
    choose(dock, cpu, {0});
    dock.threadChecks()[0]->setChecked(true);
    dock.threadChecks()[1]->setChecked(true);
    dock.framesSpin()->setValue(2);
    dock.runsSpin()->setValue(1);
    const QString before = dock.progressBar()->text();
    QVERIFY(runToEnd(dock));
    // Before the run the bar said how many cases Run would measure: as many as it did.
    QCOMPARE(before, QStringLiteral("%1 cases to run").arg(dock.results().size()));
    // One row per backend at one thread; at two, rows only for those that use threads.
    int oneThread = 0;
    int twoThreads = 0;
    for (const core::BenchResult& r : dock.results()) {
        QVERIFY2(r.error.empty(), r.error.c_str());
        if (r.threads == 2) {
            ++twoThreads;
            const auto backend = session.backends().create(r.backend);
            backend->setThreadCount(2);
            QCOMPARE(backend->threadCount(), 2);
        }
    }
    for (const QString& name : cpu) {
        int rows = 0;
        for (const core::BenchResult& r : dock.results())
            rows += r.backend == name.toStdString() && r.threads == 1 ? 1 : 0;
        QVERIFY2(rows >= 1, qPrintable(name));
        oneThread += rows;
    }
    QCOMPARE(oneThread + twoThreads, int(dock.results().size()));
    // The progress counted the cases of both passes.
    QCOMPARE(dock.progressBar()->maximum(), int(dock.results().size()));
    QCOMPARE(dock.progressBar()->value(), dock.progressBar()->maximum());
}

void TestBenchmarkDock::newCharacterCancelsRun() {
    ui::Session session;
    ui::BenchmarkDock dock;
    QVERIFY(openArm(session, dock));
    choose(dock, {QStringLiteral("cpu-lbs-seed")}, {1'000'000});
    dock.framesSpin()->setValue(100'000);
    QSignalSpy finished(&dock, &ui::BenchmarkDock::runFinished);
    QVERIFY(dock.run());
    session.document()->openCharacter(data("arm_flat.basemesh"));
    QVERIFY(session.document()->waitForIdle());
    QVERIFY(finished.count() == 1 || finished.wait(30000));
    QVERIFY(finished.front().at(0).toBool());
    QVERIFY(dock.runButton()->isEnabled());
}

void TestBenchmarkDock::gpuBackendRunsWithContext() {
    auto window = openWindow();
    QVERIFY(window);
    ui::BenchmarkDock& dock = *window->benchmarkDock();
    QTRY_VERIFY(dock.isVisible());
    QVERIFY(!window->session()->viewportState()->rendererInfo().isEmpty());
    QStringList gpu;
    for (const core::BackendInfo& info : window->session()->backends().list())
        if (info.device == core::SkinningDevice::Gpu) gpu << QString::fromStdString(info.name);
    QVERIFY(gpu.contains(QStringLiteral("gpu-lbs-seed")));
    for (const QString& name : gpu) {
        QListWidgetItem* item = backendItem(dock, name);
        QVERIFY(item);
        QVERIFY2(item->flags() & Qt::ItemIsEnabled, qPrintable(item->toolTip()));
        QCOMPARE(item->checkState(), Qt::Unchecked);  // GPU ones are opt-in
    }
    choose(dock, {QStringLiteral("gpu-lbs-seed")}, {0});
    dock.framesSpin()->setValue(4);
    dock.runsSpin()->setValue(2);
    QVERIFY(runToEnd(dock));
    const core::BenchResult* row = find(dock.results(), "gpu-lbs-seed");
    QVERIFY(row);
    QCOMPARE(row->device, core::SkinningDevice::Gpu);
    verifyPlausible(
        *row,
        static_cast<std::size_t>(window->session()->document()->character()->mesh.vertexCount()), 2,
        4);
    QVERIFY(row->simdTarget.empty());
    QCOMPARE(row->ratioToBound, 0.0);  // no bandwidth bound for GPU backends
    // The viewport still draws after the worker's context came and went.
    QVERIFY(!window->viewport()->grabFramebuffer().isNull());
    QVERIFY(window->viewport()->errorString().isEmpty());
}

void TestBenchmarkDock::closingWindowMidRunJoins() {
    QTest::failOnWarning(
        QRegularExpression(QStringLiteral("QThread|QOpenGLContext|still running")));
    auto window = openWindow();
    QVERIFY(window);
    ui::BenchmarkDock& dock = *window->benchmarkDock();
    choose(dock, {QStringLiteral("cpu-lbs-seed"), QStringLiteral("gpu-lbs-seed")}, {1'000'000});
    dock.framesSpin()->setValue(100'000);
    QTest::mouseClick(dock.runButton(), Qt::LeftButton);
    QVERIFY(dock.isRunning());
    QTest::qWait(200);
    const QPointer<ui::BenchmarkDock> watched(&dock);
    window->close();
    window.reset();  // joins the worker, releases its context: no crash, no warning
    QVERIFY(watched.isNull());
}

SKIN_WINDOW_TEST_MAIN(TestBenchmarkDock)

#include "tst_benchmark_dock.moc"
