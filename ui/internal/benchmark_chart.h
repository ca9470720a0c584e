#pragma once
// The Benchmark dock's chart: million vertices deformed per second, one bar per backend
// and thread count ("cpu-lbs-palette · 2 threads"; one thread goes unsaid) in groups by mesh
// size, sizes ascending.
// Failed cases draw no bar (a zero).

#include <QChartView>
#include <QStringList>
#include <vector>

#include "core/benchmark_runner.h"

class QBarCategoryAxis;
class QBarSeries;
class QValueAxis;

namespace ui::internal {

class BenchmarkChart : public QChartView {
    Q_OBJECT
public:
    explicit BenchmarkChart(QWidget* parent = nullptr);

    // Rebuilds the bars from `results` (cheap: a run has tens of cases).
    void setResults(const std::vector<core::BenchResult>& results);

    QBarSeries* series() const { return m_series; }
    // The size groups, as labelled ("2,345", "10k", "1M", …).
    QStringList categories() const;

private:
    QBarSeries* m_series;
    QBarCategoryAxis* m_sizes;
    QValueAxis* m_rates;
};

}  // namespace ui::internal
