#include "ui/docks/benchmark_dock.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/internal/benchmark_chart.h"
#include "ui/internal/benchmark_table_model.h"
#include "ui/internal/benchmark_worker.h"
#include "ui/internal/format.h"
#include "ui/internal/sized_widget.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr int kNameRole = BenchmarkDock::kValueRole;
constexpr int kThreadsAll = 0;  // SkinningBackend::setThreadCount(0): every hardware thread

QListWidget* checkList(const QString& name) {
    auto* list = new QListWidget;
    list->setObjectName(name);
    list->setSelectionMode(QAbstractItemView::NoSelection);
    list->setUniformItemSizes(true);
    list->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // full names are in the tooltips
    return list;
}

// Tall enough for every row (up to `maxRows`): a choice hidden behind a scroll bar is
// easily missed.
void fitRows(QListWidget* list, int maxRows) {
    const int rows = std::clamp(list->count(), 1, maxRows);
    const int row =
        list->sizeHintForRow(0) > 0 ? list->sizeHintForRow(0) : list->fontMetrics().height() + 4;
    list->setMinimumHeight(rows * row + 2 * list->frameWidth() + 2);
}

// True when an item that is checked and enabled is in `list`.
bool anyChecked(const QListWidget* list) {
    for (int row = 0; row < list->count(); ++row) {
        const QListWidgetItem* item = list->item(row);
        if (item->checkState() == Qt::Checked && (item->flags() & Qt::ItemIsEnabled)) return true;
    }
    return false;
}

}  // namespace

BenchmarkDock::BenchmarkDock(QWidget* parent)
    : QDockWidget(tr("Benchmark"), parent),
      m_worker(new internal::BenchmarkWorker(this)),
      m_model(new internal::BenchmarkTableModel(this)) {
    setObjectName(QStringLiteral("benchmarkDock"));
    // A column of choices (backends and sizes side by side, the run options under them)
    // and the results beside it: the machine line, the table over the chart.
    auto* content = new SizedWidget({900, 440});
    auto* layout = new QHBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* left = new QVBoxLayout;
    m_hint = new QLabel(tr("Open a character to benchmark it."));
    m_hint->setObjectName(QStringLiteral("benchmarkHint"));
    m_hint->setWordWrap(true);
    left->addWidget(m_hint);
    m_controls = new QWidget;
    auto* lists = new QHBoxLayout(m_controls);
    lists->setContentsMargins(0, 0, 0, 0);
    lists->addWidget(createBackendGroup(), 1);
    lists->addWidget(createSizeGroup(), 1);
    left->addWidget(m_controls, 1);
    left->addWidget(createRunGroup(), 0);
    auto* column = new QWidget;
    column->setLayout(left);
    column->setMaximumWidth(380);
    layout->addWidget(column, 0);
    layout->addWidget(createResults(), 1);
    setWidget(content);

    connect(m_worker, &internal::BenchmarkWorker::machineMeasured, this,
            [this](const core::BenchMachine& machine) {
                m_machine = machine;
                m_machineMeasured = true;
                showMachine();
            });
    connect(m_worker, &internal::BenchmarkWorker::caseFinished, this,
            &BenchmarkDock::onCaseFinished);
    connect(m_worker, &internal::BenchmarkWorker::finished, this, &BenchmarkDock::onFinished);
    showMachine();
    updateEnabled();
}

BenchmarkDock::~BenchmarkDock() {
    // Join before the members the worker's posts would touch go away.
    delete m_worker;
    m_worker = nullptr;
}

QWidget* BenchmarkDock::createBackendGroup() {
    auto* group = new QGroupBox(tr("Backends"));
    auto* layout = new QVBoxLayout(group);
    m_backends = checkList(QStringLiteral("benchmarkBackends"));
    connect(m_backends, &QListWidget::itemChanged, this, &BenchmarkDock::updateEnabled);
    layout->addWidget(m_backends);
    return group;
}

QWidget* BenchmarkDock::createSizeGroup() {
    auto* group = new QGroupBox(tr("Vertices"));
    auto* layout = new QVBoxLayout(group);
    m_sizes = checkList(QStringLiteral("benchmarkSizes"));
    m_sizes->setToolTip(
        tr("Mesh sizes: the character as loaded, or copies of its mesh (each deforms exactly "
           "like the original) up to the count"));
    auto* loaded = new QListWidgetItem(tr("As loaded"), m_sizes);
    loaded->setData(kNameRole, qulonglong(0));
    loaded->setCheckState(Qt::Checked);
    for (std::size_t n : kSizes) {
        auto* item = new QListWidgetItem(internal::formatVertexCount(n), m_sizes);
        item->setData(kNameRole, qulonglong(n));
        item->setCheckState(n == 100'000 ? Qt::Checked : Qt::Unchecked);
    }
    fitRows(m_sizes, 8);
    connect(m_sizes, &QListWidget::itemChanged, this, &BenchmarkDock::updateEnabled);
    layout->addWidget(m_sizes);
    return group;
}

QWidget* BenchmarkDock::createRunGroup() {
    const core::BenchConfig defaults;  // the CLI's defaults, stated once in the runner
    auto* group = new QGroupBox(tr("Run"));
    auto* layout = new QVBoxLayout(group);
    auto* form = new QFormLayout;
    auto* threadRow = new QHBoxLayout;
    const int hardware = std::max(1, QThread::idealThreadCount());
    const std::pair<QString, int> threadChoices[] = {{QStringLiteral("1"), 1},
                                                     {QStringLiteral("2"), 2},
                                                     {tr("All (%1)").arg(hardware), kThreadsAll}};
    for (const auto& [text, threads] : threadChoices) {
        auto* check = new QCheckBox(text);
        check->setObjectName(QStringLiteral("benchmarkThreads%1").arg(threads));
        check->setProperty("threads", threads);
        check->setChecked(threads == defaults.threads);
        check->setToolTip(
            tr("Worker threads for the backends that use several (the others run on one)"));
        connect(check, &QCheckBox::toggled, this, &BenchmarkDock::updateEnabled);
        threadRow->addWidget(check);
        m_threads << check;
    }
    form->addRow(tr("Threads"), threadRow);
    m_frames = new QSpinBox;
    m_frames->setObjectName(QStringLiteral("benchmarkFrames"));
    m_frames->setRange(1, 100'000);
    m_frames->setValue(defaults.frames);
    m_frames->setToolTip(
        tr("Frames per timed run (after %1 warm-up frames)").arg(defaults.warmupFrames));
    m_runs = new QSpinBox;
    m_runs->setObjectName(QStringLiteral("benchmarkRuns"));
    m_runs->setRange(1, 1'000);
    m_runs->setValue(defaults.runs);
    m_runs->setToolTip(
        tr("Timed runs per case: the median is reported, with the fastest and slowest"));
    auto* counts = new QHBoxLayout;
    counts->addWidget(m_frames, 1);
    counts->addWidget(new QLabel(tr("Runs")));
    counts->addWidget(m_runs, 1);
    form->addRow(tr("Frames"), counts);
    m_positionsOnly = new QCheckBox(tr("Positions only"));
    m_positionsOnly->setObjectName(QStringLiteral("benchmarkPositionsOnly"));
    m_positionsOnly->setChecked(!defaults.normals);
    m_positionsOnly->setToolTip(
        tr("Skip the normals where the backend can (GPU shaders always deform both)"));
    form->addRow(QString(), m_positionsOnly);
    m_unitNormals = new QCheckBox(tr("Unit normals"));
    m_unitNormals->setObjectName(QStringLiteral("benchmarkUnitNormals"));
    m_unitNormals->setChecked(defaults.normalLength == core::NormalLength::Unit);
    m_unitNormals->setToolTip(
        tr("Renormalise the normals (what export needs); unchecked, they keep the blend's "
           "length, as a renderer draws them"));
    form->addRow(QString(), m_unitNormals);
    layout->addLayout(form);

    m_run = new QPushButton(tr("Run"));
    m_run->setObjectName(QStringLiteral("benchmarkRun"));
    m_run->setDefault(true);
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setObjectName(QStringLiteral("benchmarkCancel"));
    m_export = new QPushButton(tr("Export CSV…"));
    m_export->setObjectName(QStringLiteral("benchmarkExport"));
    m_export->setToolTip(tr("Save the results as CSV, the format of skinspect-cli bench --csv"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_export);
    layout->addLayout(buttons);
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("benchmarkProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("%v / %m cases"));
    layout->addWidget(m_progress);
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("benchmarkStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    connect(m_run, &QPushButton::clicked, this, &BenchmarkDock::run);
    connect(m_cancel, &QPushButton::clicked, this, &BenchmarkDock::cancel);
    connect(m_export, &QPushButton::clicked, this, &BenchmarkDock::exportDialog);
    return group;
}

QWidget* BenchmarkDock::createResults() {
    auto* results = new QWidget;
    auto* layout = new QVBoxLayout(results);
    layout->setContentsMargins(0, 0, 0, 0);
    m_machineLabel = new QLabel;
    m_machineLabel->setObjectName(QStringLiteral("benchmarkMachine"));
    m_machineLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_machineLabel);
    auto* split = new QSplitter(Qt::Vertical);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("benchmarkTable"));
    m_table->setModel(m_model);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setAlternatingRowColors(true);
    split->addWidget(m_table);
    m_chart = new internal::BenchmarkChart;
    split->addWidget(m_chart);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);
    return results;
}

void BenchmarkDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    if (m_session) disconnect(m_session->viewportState(), nullptr, this, nullptr);
    cancel();
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::characterChanged, this, &BenchmarkDock::onCharacterChanged);
        connect(m_session->viewportState(), &ViewportState::rendererInfoChanged, this,
                &BenchmarkDock::updateGpuAvailability);
    }
    refreshBackends();
    onCharacterChanged();
}

void BenchmarkDock::refreshBackends() {
    const QSignalBlocker block(m_backends);
    m_backends->clear();
    if (m_session) {
        for (const core::BackendInfo& info : m_session->backends().list()) {
            auto* item = new QListWidgetItem(QString::fromStdString(info.name), m_backends);
            item->setData(kNameRole, QString::fromStdString(info.name));
            item->setData(kDeviceRole, int(info.device));
            const bool baseline = info.name == core::kBaselineBackend;
            item->setCheckState(info.device == core::SkinningDevice::Cpu ? Qt::Checked
                                                                         : Qt::Unchecked);
            QString tip = QStringLiteral("%1\n%2").arg(QString::fromStdString(info.label),
                                                       QString::fromStdString(info.description));
            if (baseline) {
                // The runner always measures it first: the × baseline column is relative to it.
                item->setFlags(item->flags() & ~Qt::ItemIsUserCheckable);
                tip += QLatin1Char('\n') +
                       tr("The baseline: always run, every ratio is relative to it.");
            }
            item->setToolTip(tip);
        }
    }
    fitRows(m_backends, 10);
    updateGpuAvailability();
}

void BenchmarkDock::updateGpuAvailability() {
    // The viewport reports its renderer once it has a context: then the driver has OpenGL.
    m_gpuAvailable = m_session && !m_session->viewportState()->rendererInfo().isEmpty() &&
                     internal::BenchmarkWorker::threadedOpenGl();
    const QString why = !m_session || m_session->viewportState()->rendererInfo().isEmpty()
                            ? tr("Needs OpenGL: available once the viewport has a context.")
                            : tr("This OpenGL driver cannot run contexts off the GUI thread.");
    const QSignalBlocker block(m_backends);
    for (int row = 0; row < m_backends->count(); ++row) {
        QListWidgetItem* item = m_backends->item(row);
        if (item->data(kDeviceRole).toInt() != int(core::SkinningDevice::Gpu)) continue;
        item->setFlags(m_gpuAvailable ? item->flags() | Qt::ItemIsEnabled
                                      : item->flags() & ~Qt::ItemIsEnabled);
        const QString tip = item->toolTip().section(QLatin1Char('\n'), 0, 1);
        item->setToolTip(m_gpuAvailable ? tip : tip + QLatin1Char('\n') + why);
    }
    updateEnabled();
}

void BenchmarkDock::onCharacterChanged() {
    cancel();  // the cases under way would be for the character that is gone
    const auto character = m_session ? m_session->document()->character() : nullptr;
    {
        const QSignalBlocker block(m_sizes);
        m_sizes->item(0)->setText(
            character ? tr("As loaded (%1)")
                            .arg(internal::formatVertexCount(
                                static_cast<std::size_t>(character->mesh.vertexCount())))
                      : tr("As loaded"));
    }
    updateEnabled();
}

void BenchmarkDock::updateEnabled() {
    const bool has = m_session && m_session->document()->hasCharacter();
    const bool running = isRunning();
    m_hint->setVisible(!has);
    m_controls->setEnabled(has && !running);
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_frames, m_runs, m_positionsOnly, m_unitNormals})
        w->setEnabled(has && !running);
    for (QCheckBox* check : m_threads) check->setEnabled(has && !running);
    const bool anyThreads = std::any_of(m_threads.begin(), m_threads.end(),
                                        [](QCheckBox* c) { return c->isChecked(); });
    const bool ready = has && anyChecked(m_backends) && anyChecked(m_sizes) && anyThreads;
    m_run->setEnabled(ready && !running);
    m_run->setToolTip(has ? QString() : m_hint->text());
    m_cancel->setEnabled(running);
    m_export->setEnabled(!running && !m_model->results().empty());
    if (!running && m_model->results().empty()) showCasesToRun(has);
}

void BenchmarkDock::showCasesToRun(bool hasCharacter) {
    // Before a run the bar says what Run would do (it said "0 / 1 cases").
    int total = 0;
    if (hasCharacter)
        for (const core::BenchConfig& c : makeConfigs()) {
            const bool baselineListed = std::find(c.backends.begin(), c.backends.end(),
                                                  core::kBaselineBackend) != c.backends.end();
            const int backends = int(c.backends.size()) + (c.includeBaseline && !baselineListed);
            total += backends * int(c.vertexCounts.size());
        }
    m_progress->setRange(0, std::max(total, 1));
    m_progress->setValue(0);
    m_progress->setFormat(total > 0 ? tr("%1 to run").arg(countOf(total, tr("case"), tr("cases")))
                                    : tr("no case chosen"));
}

bool BenchmarkDock::isRunning() const {
    return m_worker && m_worker->isRunning();
}

const std::vector<core::BenchResult>& BenchmarkDock::results() const {
    return m_model->results();
}

}  // namespace ui
