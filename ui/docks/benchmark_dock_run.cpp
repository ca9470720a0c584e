// BenchmarkDock: starting, following and ending a run, and the CSV export (the widgets and
// their state are in benchmark_dock.cpp).

#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QThread>
#include <algorithm>

#include "ui/docks/benchmark_dock.h"
#include "ui/internal/benchmark_chart.h"
#include "ui/internal/benchmark_table_model.h"
#include "ui/internal/benchmark_worker.h"
#include "ui/internal/format.h"
#include "ui/preferences.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr int kNameRole = BenchmarkDock::kValueRole;

// The checked, enabled items' names, in list (registration) order.
std::vector<std::string> checkedBackends(const QListWidget* list) {
    std::vector<std::string> names;
    for (int row = 0; row < list->count(); ++row) {
        const QListWidgetItem* item = list->item(row);
        if (item->checkState() == Qt::Checked && (item->flags() & Qt::ItemIsEnabled))
            names.push_back(item->data(kNameRole).toString().toStdString());
    }
    return names;
}

// The checked sizes, 0 for the character as loaded, without repeating its own count.
std::vector<std::size_t> checkedSizes(const QListWidget* list, std::size_t loaded) {
    std::vector<std::size_t> sizes;
    std::vector<std::size_t> resolved;
    for (int row = 0; row < list->count(); ++row) {
        const QListWidgetItem* item = list->item(row);
        if (item->checkState() != Qt::Checked) continue;
        const auto n = static_cast<std::size_t>(item->data(kNameRole).toULongLong());
        const std::size_t actual = n == 0 ? loaded : n;
        if (std::find(resolved.begin(), resolved.end(), actual) != resolved.end()) continue;
        resolved.push_back(actual);
        sizes.push_back(actual == loaded ? 0 : n);
    }
    return sizes;
}

// The checked thread counts, "all" dropped where it equals 1 or 2 also checked.
std::vector<int> checkedThreads(const QList<QCheckBox*>& checks) {
    const int hardware = std::max(1, QThread::idealThreadCount());
    std::vector<int> counts;
    for (QCheckBox* check : checks) {
        if (!check->isChecked()) continue;
        const int threads = check->property("threads").toInt();
        const int actual = threads == 0 ? hardware : threads;
        const bool repeated = std::any_of(counts.begin(), counts.end(),
                                          [&](int c) { return (c == 0 ? hardware : c) == actual; });
        if (!repeated) counts.push_back(threads);
    }
    return counts;
}

QString gigabytesPerSecond(double bytesPerSecond) {
    return QLocale().toString(bytesPerSecond / 1e9, 'f', 1);
}

}  // namespace

std::vector<core::BenchConfig> BenchmarkDock::makeConfigs() const {
    const auto character = m_session->document()->character();
    core::BenchConfig base;  // warm-up, pose cycle and baseline stay the runner's defaults
    base.backends = checkedBackends(m_backends);
    base.vertexCounts =
        checkedSizes(m_sizes, static_cast<std::size_t>(character->mesh.vertexCount()));
    base.normals = !m_positionsOnly->isChecked();
    base.normalLength =
        m_unitNormals->isChecked() ? core::NormalLength::Unit : core::NormalLength::Unnormalised;
    base.frames = m_frames->value();
    base.runs = m_runs->value();
    if (base.backends.empty() || base.vertexCounts.empty()) return {};
    // The same passes as the CLI's --threads list.
    return core::benchPasses(base, checkedThreads(m_threads), m_session->backends());
}

bool BenchmarkDock::run() {
    if (!m_session || !m_session->document()->hasCharacter() || isRunning()) return false;
    internal::BenchmarkJob job;
    job.configs = makeConfigs();
    if (job.configs.empty()) {
        m_status->setText(tr("Choose at least one backend, size and thread count."));
        return false;
    }
    job.character = m_session->document()->character();
    const int clip = m_session->currentClip();
    if (clip >= 0)
        job.clip = m_session->document()->clips()[static_cast<std::size_t>(clip)].animation;
    job.registry = m_session->backends();
    for (const std::string& name : job.configs.front().backends)
        if (const core::BackendInfo* info = job.registry.find(name);
            info && info->device == core::SkinningDevice::Gpu)
            job.needsGl = true;

    m_model->clear();
    m_chart->setResults({});
    QString error;
    if (!m_worker->start(std::move(job), &error)) {
        m_status->setText(error);
        updateEnabled();
        return false;
    }
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
    m_progress->setRange(0, 0);  // busy until the first case reports the total
    m_progress->setFormat(tr("%v / %m cases"));
    m_status->setText(tr("Measuring the machine, then the cases…"));
    updateEnabled();
    emit runStarted();
    return true;
}

void BenchmarkDock::cancel() {
    if (!isRunning()) return;
    m_worker->cancel();
    m_cancel->setEnabled(false);
    m_status->setText(tr("Cancelling…"));
}

void BenchmarkDock::onCaseFinished(int done, int total, const core::BenchResult& result) {
    m_model->append(result);
    m_chart->setResults(m_model->results());
    m_progress->setRange(0, total);
    m_progress->setValue(done);
    m_status->setText(tr("%1 at %2 vertices: %3 ms/frame")
                          .arg(QString::fromStdString(result.backend),
                               QLocale().toString(static_cast<qulonglong>(result.vertices)),
                               result.error.empty()
                                   ? internal::formatMilliseconds(result.msPerFrame)
                                   : tr("failed")));
}

void BenchmarkDock::onFinished(bool cancelled, const QString& error) {
    const int done = static_cast<int>(m_model->results().size());
    const double seconds =
        static_cast<double>(QDateTime::currentMSecsSinceEpoch() - m_startedMs) / 1000.0;
    if (m_progress->maximum() == 0) m_progress->setRange(0, std::max(done, 1));
    if (!error.isEmpty())
        m_status->setText(error);
    else if (cancelled)
        m_status->setText(tr("Cancelled after %1.").arg(countOf(done, tr("case"), tr("cases"))));
    else
        m_status->setText(
            tr("%1 in %2 s.")
                .arg(countOf(done, tr("case"), tr("cases")), QLocale().toString(seconds, 'f', 1)));
    if (!cancelled && error.isEmpty()) m_progress->setValue(m_progress->maximum());
    updateEnabled();
    emit runFinished(cancelled, error);
}

void BenchmarkDock::showMachine() {
    if (!m_machineMeasured) {
        m_machineLabel->setText(
            tr("Machine: measured (CPU, threads, copy bandwidth) when a run starts."));
        return;
    }
    m_machineLabel->setText(
        tr("Machine: %1 · %2 · copy bandwidth %3 GB/s")
            .arg(QString::fromStdString(m_machine.cpuModel),
                 countOf(m_machine.hardwareThreads, tr("hardware thread"), tr("hardware threads")),
                 gigabytesPerSecond(m_machine.copyBytesPerSecond)));
    m_machineLabel->setToolTip(
        tr("Bytes read plus written per second by memcpy over a buffer far beyond the "
           "caches: the bound in the %-of-bound column"));
}

bool BenchmarkDock::exportCsv(const QString& path, QString* error) const {
    auto fail = [error](const QString& text) {
        if (error) *error = text;
        return false;
    };
    if (m_model->results().empty()) return fail(tr("There are no results to export."));
    // Through a temporary file renamed over the target: a failed write keeps the old file.
    QSaveFile file(path);
    const std::string csv = core::benchResultsToCsv(m_machine, m_model->results());
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(csv.data(), static_cast<qint64>(csv.size())) !=
            static_cast<qint64>(csv.size()) ||
        !file.commit())
        return fail(
            tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    return true;
}

void BenchmarkDock::exportDialog() {
    const auto character = m_session ? m_session->document()->character() : nullptr;
    const QString directory = prefs::saveDirectory(prefs::SaveKind::BenchmarkCsv);
    const QString name =
        (character ? QString::fromStdString(character->name) : QStringLiteral("skinspect")) +
        QStringLiteral("_benchmark.csv");
    auto* dialog = new QFileDialog(this, tr("Export Benchmark Results"),
                                   QDir(directory).filePath(name), tr("CSV files (*.csv)"));
    dialog->setObjectName(QStringLiteral("benchmarkCsvDialog"));
    dialog->setAcceptMode(QFileDialog::AcceptSave);
    dialog->setDefaultSuffix(QStringLiteral("csv"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QFileDialog::fileSelected, this, [this](const QString& path) {
        prefs::rememberSaveDirectory(prefs::SaveKind::BenchmarkCsv, path);
        QString error;
        if (exportCsv(path, &error))
            m_status->setText(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
        else
            QMessageBox::warning(this, tr("Export failed"), error);
    });
    dialog->open();
}

}  // namespace ui
