#pragma once
// A plain container with a chosen size hint: dock contents use it so that a fresh layout
// gives each dock a useful size (QMainWindow sizes docks from their contents' hints).

#include <QWidget>

namespace ui {

class SizedWidget : public QWidget {
public:
    explicit SizedWidget(QSize hint, QWidget* parent = nullptr) : QWidget(parent), m_hint(hint) {}
    QSize sizeHint() const override { return m_hint.expandedTo(QWidget::minimumSizeHint()); }

private:
    QSize m_hint;
};

}  // namespace ui
