#include "ui/internal/benchmark_table_model.h"

#include <QBrush>
#include <QLocale>

namespace ui::internal {

namespace {

const QString kNone = QStringLiteral("–");

QString fixed(double value, int decimals) {
    return QLocale().toString(value, 'f', decimals);
}

// Three significant digits for rates and ratios, at most two decimals.
QString rate(double value) {
    return fixed(value, value < 10.0 ? 2 : (value < 100.0 ? 1 : 0));
}

}  // namespace

QString formatMilliseconds(double ms) {
    if (ms <= 0.0) return kNone;
    return fixed(ms, ms < 1.0 ? 3 : (ms < 10.0 ? 2 : (ms < 100.0 ? 1 : 0)));
}

QString formatVertexCount(std::size_t vertices) {
    const auto n = static_cast<qulonglong>(vertices);
    if (n >= 1'000'000 && n % 1'000'000 == 0) return QStringLiteral("%1M").arg(n / 1'000'000);
    if (n >= 10'000 && n % 1'000 == 0) return QStringLiteral("%1k").arg(n / 1'000);
    return QLocale().toString(n);
}

BenchmarkTableModel::BenchmarkTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void BenchmarkTableModel::clear() {
    if (m_results.empty()) return;
    beginResetModel();
    m_results.clear();
    endResetModel();
}

void BenchmarkTableModel::append(const core::BenchResult& result) {
    const int row = static_cast<int>(m_results.size());
    beginInsertRows({}, row, row);
    m_results.push_back(result);
    endInsertRows();
}

int BenchmarkTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_results.size());
}

int BenchmarkTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant BenchmarkTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const core::BenchResult& result = m_results[static_cast<std::size_t>(index.row())];
    const int column = index.column();
    switch (role) {
        case Qt::DisplayRole:
            return display(result, column);
        case kValueRole:
            return value(result, column);
        case Qt::TextAlignmentRole:
            return QVariant::fromValue(column <= Simd ? Qt::AlignLeft | Qt::AlignVCenter
                                                      : Qt::AlignRight | Qt::AlignVCenter);
        case Qt::ForegroundRole:
            if (!result.error.empty() && column == MsPerFrame) return QBrush(Qt::red);
            return {};
        case Qt::ToolTipRole:
            if (!result.error.empty()) return QString::fromStdString(result.error);
            if (column == Backend)
                return tr("%1 · %2 · %3 runs of %4 frames")
                    .arg(result.device == core::SkinningDevice::Gpu ? tr("GPU") : tr("CPU"),
                         result.normals ? tr("positions and normals") : tr("positions only"))
                    .arg(result.runs)
                    .arg(result.frames);
            if (column == PercentOfBound && result.boundVerticesPerSecond > 0)
                return tr("Bound: %1 M vertices/s (copy bandwidth / bytes per vertex)")
                    .arg(rate(result.boundVerticesPerSecond / 1e6));
            return {};
        default:
            return {};
    }
}

QVariant BenchmarkTableModel::display(const core::BenchResult& result, int column) const {
    const bool failed = !result.error.empty();
    switch (column) {
        case Backend:
            return QString::fromStdString(result.backend);
        case Simd:
            return result.simdTarget.empty() ? kNone : QString::fromStdString(result.simdTarget);
        case Vertices:
            return QLocale().toString(static_cast<qulonglong>(result.vertices));
        case Threads:
            return result.threads;
        case MsPerFrame:
            return failed ? tr("failed: %1").arg(QString::fromStdString(result.error))
                          : formatMilliseconds(result.msPerFrame);
        case Spread:
            if (failed) return kNone;
            return QStringLiteral("%1–%2").arg(formatMilliseconds(result.msPerFrameMin),
                                               formatMilliseconds(result.msPerFrameMax));
        case MVerticesPerSecond:
            return failed ? kNone : rate(result.verticesPerSecond / 1e6);
        case XBaseline:
            return failed || result.ratioToBaseline <= 0
                       ? kNone
                       : QStringLiteral("%1×").arg(rate(result.ratioToBaseline));
        case PercentOfBound:
            return failed || result.ratioToBound <= 0
                       ? kNone
                       : QStringLiteral("%1 %").arg(fixed(result.ratioToBound * 100.0, 0));
        default:
            return {};
    }
}

QVariant BenchmarkTableModel::value(const core::BenchResult& result, int column) const {
    switch (column) {
        case Backend:
            return QString::fromStdString(result.backend);
        case Simd:
            return QString::fromStdString(result.simdTarget);
        case Vertices:
            return static_cast<qulonglong>(result.vertices);
        case Threads:
            return result.threads;
        case MsPerFrame:
            return result.error.empty() ? QVariant(result.msPerFrame)
                                        : QString::fromStdString(result.error);
        case Spread:
            return result.msPerFrameMax - result.msPerFrameMin;
        case MVerticesPerSecond:
            return result.verticesPerSecond / 1e6;
        case XBaseline:
            return result.ratioToBaseline;
        case PercentOfBound:
            return result.ratioToBound * 100.0;
        default:
            return {};
    }
}

QVariant BenchmarkTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) return {};
    static const char* const kTitles[ColumnCount] = {
        QT_TR_NOOP("Backend"),  QT_TR_NOOP("SIMD"),       QT_TR_NOOP("Vertices"),
        QT_TR_NOOP("Threads"),  QT_TR_NOOP("ms/frame"),   QT_TR_NOOP("min–max"),
        QT_TR_NOOP("M vert/s"), QT_TR_NOOP("× baseline"), QT_TR_NOOP("% of bound")};
    static const char* const kTips[ColumnCount] = {
        QT_TR_NOOP("The skinning backend"),
        QT_TR_NOOP("The instruction set the backend's kernel runs with on this machine"),
        QT_TR_NOOP("Vertices deformed per frame (copies of the character)"),
        QT_TR_NOOP("Worker threads the backend ran with"),
        QT_TR_NOOP("Median over the runs of the milliseconds per frame"),
        QT_TR_NOOP("Fastest and slowest run, ms per frame"),
        QT_TR_NOOP("Million vertices deformed per second (from the median)"),
        QT_TR_NOOP("Speed relative to the baseline, the plain scalar loop %1, at the same size and "
                   "thread count"),
        QT_TR_NOOP(
            "Share of the memory-bandwidth bound: measured copy bandwidth / the backend's bytes "
            "per vertex")};
    if (section < 0 || section >= ColumnCount) return {};
    if (role == Qt::DisplayRole) return tr(kTitles[section]);
    if (role == Qt::ToolTipRole)
        return section == XBaseline
                   ? tr(kTips[section]).arg(QString::fromLatin1(core::kBaselineBackend))
                   : tr(kTips[section]);
    return {};
}

}  // namespace ui::internal
