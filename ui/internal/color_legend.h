#pragma once
// A colour legend: either a continuous ramp with labelled ticks (weights, weight error) or
// a list of swatches with labels (influence counts, dominant joints), plus optional extra
// swatches under the ramp (e.g. the colour of "no influence").

#include <QColor>
#include <QString>
#include <QWidget>
#include <functional>
#include <vector>

namespace ui {

class ColorLegend : public QWidget {
    Q_OBJECT
public:
    struct Tick {
        float position;  // 0..1 along the ramp
        QString label;
    };
    struct Swatch {
        QColor color;
        QString label;
    };

    explicit ColorLegend(QWidget* parent = nullptr);

    // A ramp: `color(t)` for t in [0, 1], labels at `ticks`, then `extras` below it.
    void setRamp(std::function<QColor(float)> color, std::vector<Tick> ticks,
                 std::vector<Swatch> extras = {});
    void setSwatches(std::vector<Swatch> swatches);
    void clear();
    // The labels shown, in order (ticks then swatches), for tests and accessibility.
    QStringList labels() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    int rampHeight() const;
    int swatchRowHeight() const;
    void paintRamp(QPainter& painter, int top) const;
    void paintSwatches(QPainter& painter, const std::vector<Swatch>& swatches, int top) const;

    std::function<QColor(float)> m_color;
    std::vector<Tick> m_ticks;
    std::vector<Swatch> m_swatches;
};

}  // namespace ui
