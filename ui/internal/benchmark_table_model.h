#pragma once
// The Benchmark dock's results table: one row per core::BenchResult, in the order the
// cases finished. Columns: backend, SIMD target, vertices, threads, median ms per frame,
// the fastest–slowest run, M vertices/s, × the baseline backend, % of the memory-bandwidth
// bound. A failed case shows its error in the ms column (and in its tooltip).

#include <QAbstractTableModel>
#include <vector>

#include "core/benchmark_runner.h"

namespace ui::internal {

class BenchmarkTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        Backend,
        Simd,
        Vertices,
        Threads,
        MsPerFrame,
        Spread,
        MVerticesPerSecond,
        XBaseline,
        PercentOfBound,
        ColumnCount
    };

    // The unformatted value of a cell (double or qulonglong; the error text for failed
    // cases' MsPerFrame): for sorting, tests and copying.
    static constexpr int kValueRole = Qt::UserRole + 1;

    explicit BenchmarkTableModel(QObject* parent = nullptr);

    const std::vector<core::BenchResult>& results() const { return m_results; }
    void clear();
    void append(const core::BenchResult& result);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QVariant display(const core::BenchResult& result, int column) const;
    QVariant value(const core::BenchResult& result, int column) const;

    std::vector<core::BenchResult> m_results;
};

// "0.412", "12.3", "1 234": milliseconds with three significant-ish decimals.
QString formatMilliseconds(double ms);
// "2,345", "10k", "100k", "1M", "4M": a vertex count as the size list and chart show it
// (exact with separators below 10 000 or when not a round thousand / million).
QString formatVertexCount(std::size_t vertices);

}  // namespace ui::internal
