#include "ui/internal/benchmark_chart.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QLegend>
#include <QValueAxis>
#include <algorithm>
#include <set>

#include "ui/internal/benchmark_table_model.h"

namespace ui::internal {

namespace {

// Ten hues that stay apart (the "category10" palette of d3 / matplotlib's tab10): the
// theme's own colours grow pale beyond the sixth set.
const QColor kColors[] = {QColor(0x1f77b4), QColor(0xff7f0e), QColor(0x2ca02c), QColor(0xd62728),
                          QColor(0x9467bd), QColor(0x8c564b), QColor(0xe377c2), QColor(0x7f7f7f),
                          QColor(0xbcbd22), QColor(0x17becf)};

// One bar set per backend and thread count.
struct SetKey {
    std::string backend;
    int threads = 1;
    bool operator==(const SetKey& other) const {
        return backend == other.backend && threads == other.threads;
    }
};

// Qt Charts measures text with a function-static QGraphicsTextItem that lives until the
// program's static destruction, after QApplication, holding the font engines of the last
// text it measured. A font engine that QPainter also used on an OpenGL surface (the
// viewport's overlay text: same font, same engine) carries an OpenGL glyph cache whose
// destructor then crashes. A style strategy nothing else asks for gives the chart's text
// font engines of its own; PreferQuality changes nothing visible with fontconfig.
QFont chartFont(QFont font, qreal scale = 1.0) {
    font.setStyleStrategy(QFont::PreferQuality);
    if (scale != 1.0) font.setPointSizeF(font.pointSizeF() * scale);
    return font;
}

}  // namespace

BenchmarkChart::BenchmarkChart(QWidget* parent)
    : QChartView(parent),
      m_series(new QBarSeries),
      m_sizes(new QBarCategoryAxis),
      m_rates(new QValueAxis) {
    setObjectName(QStringLiteral("benchmarkChart"));
    setRenderHint(QPainter::Antialiasing);
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);  // results arrive one by one: no jumping bars
    chart->setBackgroundRoundness(0);
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->legend()->setFont(chartFont(font()));
    chart->setTitleFont(chartFont(font()));
    chart->addSeries(m_series);
    m_sizes->setTitleText(tr("vertices"));
    m_rates->setTitleText(tr("M vertices/s"));
    m_rates->setLabelFormat(QStringLiteral("%g"));  // 0 0.25 .. 1 while empty, not 0 0 1 1 1
    m_rates->setRange(0, 1);
    for (QAbstractAxis* axis :
         {static_cast<QAbstractAxis*>(m_sizes), static_cast<QAbstractAxis*>(m_rates)}) {
        axis->setLabelsFont(chartFont(font(), 0.9));
        axis->setTitleFont(chartFont(font()));
    }
    chart->addAxis(m_sizes, Qt::AlignBottom);
    chart->addAxis(m_rates, Qt::AlignLeft);
    m_series->attachAxis(m_sizes);
    m_series->attachAxis(m_rates);
    setChart(chart);  // the view owns it
    setMinimumSize(260, 180);
    setResults({});
}

void BenchmarkChart::setResults(const std::vector<core::BenchResult>& results) {
    std::set<std::size_t> sizes;
    std::vector<SetKey> keys;  // in the order the backends first ran
    for (const core::BenchResult& r : results) {
        sizes.insert(r.vertices);
        const SetKey key{r.backend, r.threads};
        if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    const std::vector<std::size_t> sizeOrder(sizes.begin(), sizes.end());

    m_series->clear();  // deletes the old sets
    m_sizes->clear();
    QStringList labels;
    for (std::size_t n : sizeOrder) labels << formatVertexCount(n);
    m_sizes->append(labels);
    double highest = 0;
    for (const SetKey& key : keys) {
        QString name = QString::fromStdString(key.backend);
        if (key.threads > 1)
            name += tr(" · %1 threads").arg(key.threads);  // one thread goes unsaid
        auto* set = new QBarSet(name);
        set->setColor(kColors[static_cast<std::size_t>(m_series->count()) % std::size(kColors)]);
        set->setBorderColor(set->color().darker(130));
        for (std::size_t n : sizeOrder) {
            double value = 0;
            // The first measurement: the baseline is measured again for each thread count.
            for (const core::BenchResult& r : results) {
                if (r.backend == key.backend && r.threads == key.threads && r.vertices == n &&
                    r.error.empty()) {
                    value = r.verticesPerSecond / 1e6;
                    break;
                }
            }
            set->append(value);
            highest = std::max(highest, value);
        }
        m_series->append(set);
    }
    m_rates->setRange(0, highest > 0 ? highest * 1.08 : 1.0);
    if (highest > 0) m_rates->applyNiceNumbers();
    chart()->setTitle(results.empty()
                          ? tr("Vertices per second by mesh size appear here as cases finish")
                          : QString());
}

QStringList BenchmarkChart::categories() const {
    return m_sizes->categories();
}

}  // namespace ui::internal
