// CompareDock: the clip scan (starting, following, ending it), its chart and the collapse
// findings (the settings and live figures are in compare_dock.cpp).

#include <QChart>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "core/analysis/collapse_check.h"
#include "ui/comparison.h"
#include "ui/docks/compare_dock.h"
#include "ui/internal/compare_chart.h"
#include "ui/internal/compare_legend.h"
#include "ui/internal/compare_scan_worker.h"
#include "ui/internal/format.h"

namespace ui {

namespace {

QListWidget* findingsList(const QString& name) {
    auto* list = new QListWidget;
    list->setObjectName(name);
    list->setSelectionMode(QAbstractItemView::SingleSelection);
    // One line per finding, elided (the whole line is its tooltip): the chart above wants
    // the height.
    list->setWordWrap(false);
    list->setTextElideMode(Qt::ElideRight);
    list->setUniformItemSizes(true);
    list->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    return list;
}

// As tall as its rows, up to kFindingRowsShown (then it scrolls).
constexpr int kFindingRowsShown = 4;
void fitRows(QListWidget* list) {
    const int row = std::max(list->sizeHintForRow(0), list->fontMetrics().height() + 2);
    const int rows = std::clamp(list->count(), 1, kFindingRowsShown);
    list->setFixedHeight(rows * row + 2 * list->frameWidth());
}

// A list's one grey, inert row: "none", or what is missing.
void setPlaceholder(QListWidget* list, const QString& text) {
    list->clear();
    auto* item = new QListWidgetItem(text, list);
    item->setFlags(Qt::NoItemFlags);
}

}  // namespace

QWidget* CompareDock::createScan() {
    m_scanGroup = new QGroupBox(tr("Clip scan"));
    auto* layout = new QVBoxLayout(m_scanGroup);
    m_scanButton = new QPushButton(tr("Scan clip"));
    m_scanButton->setObjectName(QStringLiteral("compareScan"));
    m_cancelButton = new QPushButton(tr("Cancel"));
    m_cancelButton->setObjectName(QStringLiteral("compareCancel"));
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("compareProgress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("%v / %m times"));
    auto* row = new QHBoxLayout;
    row->addWidget(m_scanButton);
    row->addWidget(m_cancelButton);
    row->addWidget(m_progress, 1);
    row->addStretch(0);
    layout->addLayout(row);
    m_scanStatus = new QLabel;
    m_scanStatus->setObjectName(QStringLiteral("compareScanStatus"));
    m_scanStatus->setWordWrap(true);
    layout->addWidget(m_scanStatus);

    // The chart takes the height; the findings under it are as tall as their rows.
    m_chart = new internal::CompareChart;
    layout->addWidget(m_chart, 1);
    m_findingsTitleA = new QLabel;
    m_findingsTitleB = new QLabel;
    m_findingsA = findingsList(QStringLiteral("compareFindingsA"));
    m_findingsB = findingsList(QStringLiteral("compareFindingsB"));
    for (auto [title, list] :
         {std::pair{m_findingsTitleA, m_findingsA}, std::pair{m_findingsTitleB, m_findingsB}}) {
        layout->addWidget(title);
        layout->addWidget(list);
        connect(list, &QListWidget::itemClicked, this, &CompareDock::onFindingClicked);
    }

    connect(m_scanButton, &QPushButton::clicked, this, &CompareDock::scan);
    connect(m_cancelButton, &QPushButton::clicked, this, &CompareDock::cancelScan);
    connect(m_chart, &internal::CompareChart::timeClicked, this, &CompareDock::seek);
    clearScan();
    return m_scanGroup;
}

void CompareDock::showStatus(const QString& text) {
    m_scanStatus->setText(text);
    m_scanStatus->setVisible(!text.isEmpty());  // no blank line under the buttons
}

bool CompareDock::isScanning() const {
    return m_worker && m_worker->isRunning();
}

bool CompareDock::scan() {
    if (!m_session || isScanning()) return false;
    const int clip = m_session->currentClip();
    if (!m_session->document()->hasCharacter() || clip < 0) {
        showStatus(tr("Open a character and a clip to scan."));
        return false;
    }
    const Comparison& c = *m_session->comparison();
    internal::CompareScanJob job;
    job.character = m_session->document()->character();
    job.clip = m_session->document()->clips()[static_cast<std::size_t>(clip)].animation;
    job.registry = m_session->backends();
    job.backendA = c.backendA().toStdString();
    job.backendB = c.backendB().toStdString();
    job.optionsA = {m_session->isLooping(), m_session->interpolation(), c.spaceA()};
    job.optionsB = {m_session->isLooping(), m_session->interpolation(), c.spaceB()};
    job.times = core::scanTimes(*job.clip, m_session->isLooping());
    job.threshold = c.thresholdMm() / 1000.0;
    const int total = static_cast<int>(job.times.size());
    const Scanned scanned{c.backendA(), c.backendB(), c.spaceA(), c.spaceB(),
                          QString::fromStdString(job.clip->name())};
    QString error;
    if (!m_worker->start(std::move(job), &error)) {
        showStatus(error);
        updateEnabled();
        return false;
    }
    clearScan();
    m_scanned = scanned;
    m_progress->setRange(0, total);
    m_progress->setValue(0);
    m_progress->show();
    showStatus(tr("Scanning %1 vs %2 at %3…")
                   .arg(scanned.a, scanned.b, countOf(total, tr("time"), tr("times"))));
    updateEnabled();
    emit scanStarted();
    return true;
}

void CompareDock::cancelScan() {
    if (!isScanning()) return;
    m_worker->cancel();
    m_cancelButton->setEnabled(false);
    showStatus(tr("Cancelling…"));
}

void CompareDock::onScanProgress(int done, int total) {
    m_progress->setRange(0, total);
    m_progress->setValue(done);
}

void CompareDock::onScanFinished(const core::ScanResult& result, const QString& error) {
    m_scan = result;
    m_hasScan = !result.points.empty();
    const double duration =
        m_session && m_session->currentAnimation() ? m_session->duration() : 0.0;
    m_chart->setPoints(m_scan.points, duration);
    if (m_session) m_chart->setCurrentTime(m_session->time());
    const int done = static_cast<int>(result.points.size());
    if (!error.isEmpty()) {
        showStatus(tr("The scan failed: %1").arg(error));
    } else if (result.cancelled) {
        showStatus(tr("Cancelled after %1.").arg(countOf(done, tr("time"), tr("times"))));
    } else {
        m_progress->setValue(m_progress->maximum());
        updateScanCaption();
    }
    m_progress->hide();  // the status line says how it ended
    showFindings();
    updateEnabled();
    emit scanFinished(result.cancelled, error);
}

void CompareDock::showFindings() {
    const bool complete = m_hasScan && m_scan.ok && !m_scan.cancelled;
    m_findingsTitleA->setText(
        tr("Collapse in A (%1)").arg(m_hasScan ? m_scanned.a : tr("scan to find")));
    m_findingsTitleB->setText(
        tr("Collapse in B (%1)").arg(m_hasScan ? m_scanned.b : tr("scan to find")));
    const auto character = m_session ? m_session->document()->character() : nullptr;
    for (auto [list, findings] :
         {std::pair{m_findingsA, &m_scan.collapseA}, std::pair{m_findingsB, &m_scan.collapseB}}) {
        if (!complete || !character) {
            setPlaceholder(list, m_hasScan ? tr("(the scan did not finish)") : tr("—"));
            continue;
        }
        list->clear();
        if (findings->empty()) setPlaceholder(list, tr("none"));
        for (const core::CollapseFinding& f : *findings) {
            auto* item = new QListWidgetItem(
                QString::fromStdString(core::formatFinding(*character, f)), list);
            item->setData(kTimeRole, f.time);
            item->setData(kJointRole, f.joint);
            item->setToolTip(tr("%1\nClick to go to %2 s and select the joint.")
                                 .arg(item->text())
                                 .arg(f.time, 0, 'f', 3));
        }
    }
    fitRows(m_findingsA);
    fitRows(m_findingsB);
}

void CompareDock::clearScan() {
    m_scan = core::ScanResult{};
    m_hasScan = false;
    m_chart->setPoints({}, 0.0);
    m_progress->setValue(0);
    m_progress->hide();  // shown while a scan runs
    showStatus(QString());
    m_scanStatus->setStyleSheet(QString());
    showFindings();
}

void CompareDock::onClipChanged() {
    // The scan was of another clip (or of clips that moved): it no longer applies.
    cancelScan();
    if (m_hasScan) clearScan();
    updateEnabled();
}

void CompareDock::updateScanCaption() {
    if (!m_hasScan || !m_session || m_scan.cancelled || !m_scan.ok) return;
    const Comparison& c = *m_session->comparison();
    double worst = 0.0, worstTime = 0.0;
    for (const core::ScanPoint& p : m_scan.points)
        if (p.stats.maxDistance > worst) {
            worst = p.stats.maxDistance;
            worstTime = p.time;
        }
    // The clip and its worst moment title the chart (the backends title the findings); the status
    // line under the buttons stays for progress, errors and this warning.
    m_chart->chart()->setTitle(tr("%1: largest %2 at %3 s")
                                   .arg(m_scanned.clip, formatMillimetres(worst))
                                   .arg(worstTime, 0, 'f', 2));
    const bool stale = m_scanned.a != c.backendA() || m_scanned.b != c.backendB() ||
                       m_scanned.spaceA != c.spaceA() || m_scanned.spaceB != c.spaceB();
    showStatus(stale ? tr("Settings changed since this scan: scan again.") : QString());
    m_scanStatus->setStyleSheet(stale ? QStringLiteral("color: #b35c00;") : QString());
}

void CompareDock::seek(double seconds) {
    if (!m_session) return;
    m_session->setPlaying(false);  // stay where the user pointed
    m_session->setTime(seconds);
}

void CompareDock::onFindingClicked(QListWidgetItem* item) {
    if (!m_session || !item || !item->data(kTimeRole).isValid()) return;
    seek(item->data(kTimeRole).toDouble());
    m_session->setSelectedJoint(item->data(kJointRole).toInt());
}

}  // namespace ui
