#include "ui/docks/curves_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "core/analysis/joint_curves.h"
#include "ui/internal/curves_chart.h"
#include "ui/internal/format.h"
#include "ui/internal/sized_widget.h"
#include "ui/session.h"

namespace ui {

namespace {

using Quantity = internal::CurvesChart::Quantity;
using Overlay = internal::CurvesChart::Overlay;

QString interpolationName(const core::Animation& clip, int node) {
    if (node < 0 || node >= static_cast<int>(clip.nodes().size())) return {};
    const core::Channel<glm::dquat>& rotation = clip.nodes()[static_cast<size_t>(node)].rotation;
    if (rotation.empty()) return QCoreApplication::translate("ui::CurvesDock", "not animated");
    switch (rotation.interpolation) {
        case core::ChannelInterpolation::Step:
            return QStringLiteral("step");
        case core::ChannelInterpolation::Linear:
            return QStringLiteral("linear");
        case core::ChannelInterpolation::CubicSpline:
            return QStringLiteral("cubic spline");
    }
    return {};
}

}  // namespace

CurvesDock::CurvesDock(QWidget* parent) : QDockWidget(tr("Curves"), parent) {
    setObjectName(QStringLiteral("curvesDock"));
    auto* content = new SizedWidget({640, 300});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setSpacing(4);
    layout->addWidget(createControls());
    m_stack = new QStackedWidget;
    m_message = new QLabel;
    m_message->setObjectName(QStringLiteral("curvesMessage"));
    m_message->setAlignment(Qt::AlignCenter);
    m_message->setWordWrap(true);
    m_chart = new internal::CurvesChart;
    m_stack->addWidget(m_message);
    m_stack->addWidget(m_chart);
    layout->addWidget(m_stack, 1);
    setWidget(content);
    connect(m_chart, &internal::CurvesChart::timeClicked, this, [this](double t) {
        if (m_session) m_session->setTime(t);
    });
    showMessage(tr("No character loaded."));
}

QWidget* CurvesDock::createControls() {
    auto* bar = new QWidget;
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    m_title = new QLabel;
    m_title->setObjectName(QStringLiteral("curvesTitle"));
    m_title->setTextFormat(Qt::RichText);
    m_title->setSizePolicy(QSizePolicy::Ignored,
                           QSizePolicy::Preferred);  // elided by the dock width
    m_quantity = new QComboBox;
    m_quantity->setObjectName(QStringLiteral("curvesQuantityCombo"));
    m_quantity->addItem(tr("Rotation angle"), int(Quantity::Angle));
    m_quantity->addItem(tr("Quaternion w x y z"), int(Quantity::Components));
    m_quantity->addItem(tr("Translation x y z"), int(Quantity::Translation));
    m_quantity->setToolTip(
        tr("What to plot: the local rotation's angle from the rest rotation, its "
           "quaternion components as interpolated (keys as stored), or the local translation"));
    m_slerp = new QCheckBox(tr("slerp"));
    m_slerp->setObjectName(QStringLiteral("slerpCheck"));
    m_nlerp = new QCheckBox(tr("nlerp"));
    m_nlerp->setObjectName(QStringLiteral("nlerpCheck"));
    m_nearest = new QCheckBox(tr("nearest"));
    m_nearest->setObjectName(QStringLiteral("nearestCheck"));
    m_slerp->setToolTip(
        tr("Overlay: the keys interpolated by spherical linear interpolation (shortest arc)"));
    m_nlerp->setToolTip(tr("Overlay: the keys lerped on the shortest arc, then normalised"));
    m_nearest->setToolTip(tr("Overlay: the key at or before each time (no interpolation)"));
    row->addWidget(m_title, 1);
    row->addWidget(m_quantity);
    const std::pair<QCheckBox*, Overlay> overlays[] = {
        {m_slerp, Overlay::Slerp}, {m_nlerp, Overlay::Nlerp}, {m_nearest, Overlay::Nearest}};
    for (const auto& [box, overlay] : overlays) {
        row->addWidget(box);
        connect(box, &QCheckBox::toggled, this,
                [this, overlay = overlay](bool on) { m_chart->setOverlayShown(overlay, on); });
    }
    connect(m_quantity, &QComboBox::currentIndexChanged, this, [this] {
        const auto quantity = Quantity(m_quantity->currentData().toInt());
        m_chart->setQuantity(quantity);
        for (QCheckBox* box : {m_slerp, m_nlerp, m_nearest})
            box->setEnabled(quantity == Quantity::Angle);
    });
    return bar;
}

void CurvesDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        for (auto signal : {&Session::characterChanged, &Session::clipsChanged})
            connect(m_session, signal, this, &CurvesDock::rebuild);
        connect(m_session, &Session::currentClipChanged, this, &CurvesDock::rebuild);
        connect(m_session, &Session::selectedJointChanged, this, &CurvesDock::rebuild);
        connect(m_session, &Session::loopingChanged, this, &CurvesDock::rebuild);  // the x range
        connect(m_session, &Session::timeChanged, this, &CurvesDock::onTimeChanged);
    }
    rebuild();
}

void CurvesDock::showEvent(QShowEvent* event) {
    QDockWidget::showEvent(event);
    if (m_stale) rebuild();
}

void CurvesDock::showMessage(const QString& text) {
    m_message->setText(text);
    m_title->clear();
    m_stack->setCurrentWidget(m_message);
}

void CurvesDock::rebuild() {
    if (!m_session || !m_session->document()->character())
        return showMessage(tr("No character loaded."));
    const core::Animation* clip = m_session->currentAnimation();
    if (!clip)
        return showMessage(
            tr("No clip: open an animation (File ▸ Open Animation…) to plot its curves."));
    const int joint = m_session->selectedJoint();
    if (joint < 0 || joint >= clip->jointCount())
        return showMessage(
            tr("Select a joint in the skeleton tree or the viewport to plot its curves in '%1'.")
                .arg(QString::fromStdString(clip->name())));
    if (!isVisible()) {
        m_stale = true;  // showEvent() computes them
        return;
    }
    m_stale = false;
    const core::JointCurves curves = core::jointCurves(*clip, joint);
    int flips = 0;
    for (const core::CurveMarker& m : curves.markers)
        flips += m.kind == core::CurveMarker::Kind::SignFlip ? 1 : 0;
    const int jumps = static_cast<int>(curves.markers.size()) - flips;
    const QString interpolation = interpolationName(*clip, curves.node);
    m_title->setText(
        tr("<b>%1</b> #%2 in <i>%3</i> · rotation %4, %5 · %6 · %7")
            .arg(jointName(m_session->document()->character()->skeleton, joint).toHtmlEscaped())
            .arg(joint)
            .arg(QString::fromStdString(clip->name()).toHtmlEscaped(), interpolation,
                 countOf(int(curves.rotationKeys.size()), tr("key"), tr("keys")))
            .arg(flips > 0 ? tr("<span style='color:#d62728'>%1</span>")
                                 .arg(countOf(flips, tr("sign flip"), tr("sign flips")))
                           : tr("no sign flip"),
                 jumps > 0 ? tr("<span style='color:#9467bd'>%1</span>")
                                 .arg(countOf(jumps, tr("speed jump"), tr("speed jumps")))
                           : tr("no speed jump")));
    m_title->setToolTip(m_title->text());
    m_chart->setCurves(curves, m_session->duration(), interpolation);
    m_chart->setCurrentTime(m_session->time());
    m_stack->setCurrentWidget(m_chart);
}

void CurvesDock::onTimeChanged() {
    m_chart->setCurrentTime(m_session->time());
}

bool CurvesDock::isChartShown() const {
    return m_stack->currentWidget() == m_chart;
}

QString CurvesDock::message() const {
    return isChartShown() ? QString() : m_message->text();
}

QString CurvesDock::title() const {
    return m_title->text();
}

}  // namespace ui
