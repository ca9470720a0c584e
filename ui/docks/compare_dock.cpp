#include "ui/docks/compare_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "ui/comparison.h"
#include "ui/internal/color_legend.h"
#include "ui/internal/compare_chart.h"
#include "ui/internal/compare_legend.h"
#include "ui/internal/compare_scan_worker.h"
#include "ui/internal/format.h"
#include "ui/internal/sized_widget.h"

namespace ui {

namespace {

using Mode = Session::DisplayMode;
using Space = core::InterpolationSpace;

QComboBox* spaceCombo(const QString& name) {
    auto* combo = new QComboBox;
    combo->setObjectName(name);
    combo->addItem(QObject::tr("Local"), int(Space::Local));
    combo->addItem(QObject::tr("World"), int(Space::World));
    combo->setItemData(
        0, QObject::tr("Each joint's channels interpolated (as files and engines mean them)"),
        Qt::ToolTipRole);
    combo->setItemData(
        1, QObject::tr("World poses lerped / slerped between keys (the seed lab's way)"),
        Qt::ToolTipRole);
    combo->setToolTip(QObject::tr("The interpolation space this side samples the clip in"));
    return combo;
}

QDoubleSpinBox* millimetreSpin(const QString& name, double min, double max) {
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(name);
    spin->setRange(min, max);
    spin->setDecimals(3);
    spin->setSingleStep(0.5);
    spin->setSuffix(QStringLiteral(" mm"));
    spin->setKeyboardTracking(false);  // the value counts when typed in, not per digit
    return spin;
}

QLabel* figureLabel(const QString& name) {
    auto* label = new QLabel(QStringLiteral("–"));
    label->setObjectName(name);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Wrapped, not widening the dock: a longer figure must not push the viewport aside.
    label->setWordWrap(true);
    return label;
}

// The dock's contents, in a scroll area that fills the dock and scrolls only below their
// minimum height: QScrollArea sizes contents whose layout has height-for-width (the wrapped
// labels) by heightForWidth(), which is the preferred height; this returns the minimum.
class ScrolledContent : public SizedWidget {
public:
    using SizedWidget::SizedWidget;
    int heightForWidth(int width) const override {
        return layout() ? layout()->totalMinimumHeightForWidth(width)
                        : SizedWidget::heightForWidth(width);
    }
};

void selectData(QComboBox* combo, const QVariant& data) {
    const QSignalBlocker block(combo);
    combo->setCurrentIndex(combo->findData(data, CompareDock::kNameRole));
}

}  // namespace

CompareDock::CompareDock(QWidget* parent)
    : QDockWidget(tr("Compare"), parent), m_worker(new internal::CompareScanWorker(this)) {
    setObjectName(QStringLiteral("compareDock"));
    auto* content = new ScrolledContent({360, 760});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    m_hint = new QLabel(tr("Open a character to compare two backends on it."));
    m_hint->setObjectName(QStringLiteral("compareHint"));
    m_hint->setWordWrap(true);
    layout->addWidget(m_hint);
    layout->addWidget(createSettings());
    layout->addWidget(createFigures());
    layout->addWidget(createScan(), 1);
    // Scrolled, so that the panel asks the dock column for little height: its full height
    // (the chart and the findings under the figures) would otherwise set the window's
    // minimum, and showing the legend would make the window grow.
    auto* scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("compareScroll"));
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    setWidget(scroll);
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (!m_session) return;
        m_session->comparison()->setPanelVisible(visible);
        if (visible) updateFigures();
    });
    connectWidgets();
    connect(m_worker, &internal::CompareScanWorker::progress, this, &CompareDock::onScanProgress);
    connect(m_worker, &internal::CompareScanWorker::finished, this, &CompareDock::onScanFinished);
    updateEnabled();
}

CompareDock::~CompareDock() {
    // Join before the members the worker's posts would touch go away.
    delete m_worker;
    m_worker = nullptr;
}

QWidget* CompareDock::createSettings() {
    m_settings = new QGroupBox(tr("Backends"));
    auto* grid = new QGridLayout(m_settings);
    m_backendA = new QComboBox;
    m_backendA->setObjectName(QStringLiteral("compareBackendA"));
    m_backendB = new QComboBox;
    m_backendB->setObjectName(QStringLiteral("compareBackendB"));
    m_spaceA = spaceCombo(QStringLiteral("compareSpaceA"));
    m_spaceB = spaceCombo(QStringLiteral("compareSpaceB"));
    for (QComboBox* combo : {m_backendA, m_backendB}) {
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(12);
    }
    grid->addWidget(new QLabel(tr("A")), 0, 0);
    grid->addWidget(m_backendA, 0, 1);
    grid->addWidget(m_spaceA, 0, 2);
    grid->addWidget(new QLabel(tr("B")), 1, 0);
    grid->addWidget(m_backendB, 1, 1);
    grid->addWidget(m_spaceB, 1, 2);
    grid->setColumnStretch(1, 1);

    m_threshold = millimetreSpin(QStringLiteral("compareThreshold"), 0.0, 1000.0);
    m_threshold->setToolTip(tr("Vertices farther apart than this are counted"));
    m_autoRange = new QCheckBox(tr("Auto"));
    m_autoRange->setObjectName(QStringLiteral("compareAutoRange"));
    m_autoRange->setToolTip(tr("The heatmap spans 0 to the largest distance at the current time"));
    m_rangeMax = millimetreSpin(QStringLiteral("compareRangeMax"), 0.001, 10000.0);
    m_rangeMax->setToolTip(tr("The heatmap's top; larger distances show in the clamp colour"));
    auto* range = new QHBoxLayout;
    range->addWidget(m_autoRange);
    range->addWidget(m_rangeMax, 1);
    auto* form = new QFormLayout;
    form->addRow(tr("Threshold"), m_threshold);
    form->addRow(tr("Range max"), range);
    grid->addLayout(form, 2, 0, 1, 3);

    m_showOnMesh = new QCheckBox(tr("Show on mesh"));
    m_showOnMesh->setObjectName(QStringLiteral("compareShowOnMesh"));
    m_showOnMesh->setToolTip(tr("Colour the mesh by |A − B| (display mode Difference)"));
    m_ghost = new QCheckBox(tr("Ghost B"));
    m_ghost->setObjectName(QStringLiteral("compareGhost"));
    m_ghost->setToolTip(tr("Draw B's deformation as a wireframe over the mesh"));
    auto* toggles = new QHBoxLayout;
    toggles->addWidget(m_showOnMesh);
    toggles->addWidget(m_ghost);
    toggles->addStretch(1);
    grid->addLayout(toggles, 3, 0, 1, 3);
    return m_settings;
}

QWidget* CompareDock::createFigures() {
    m_figures = new QGroupBox(tr("Now"));
    m_figures->setObjectName(QStringLiteral("compareFigures"));
    auto* layout = new QVBoxLayout(m_figures);
    auto* form = new QFormLayout;
    m_maxLabel = figureLabel(QStringLiteral("compareMax"));
    m_rmsLabel = figureLabel(QStringLiteral("compareRms"));
    m_aboveLabel = figureLabel(QStringLiteral("compareAbove"));
    m_worstVertex = new QPushButton(QStringLiteral("–"));
    m_worstVertex->setObjectName(QStringLiteral("compareWorstVertex"));
    m_worstVertex->setFlat(true);
    m_worstVertex->setCursor(Qt::PointingHandCursor);
    m_worstVertex->setStyleSheet(
        QStringLiteral("QPushButton { color: palette(link); text-align: left;"
                       " text-decoration: underline; padding: 0; }"
                       "QPushButton:disabled { color: palette(mid);"
                       " text-decoration: none; }"));
    m_worstVertex->setToolTip(tr("Select this vertex (the Weights panel shows it)"));
    form->addRow(tr("Max"), m_maxLabel);
    form->addRow(tr("RMS"), m_rmsLabel);
    form->addRow(tr("Worst vertex"), m_worstVertex);
    form->addRow(tr("Above threshold"), m_aboveLabel);
    layout->addLayout(form);
    m_errorLabel = new QLabel;
    m_errorLabel->setObjectName(QStringLiteral("compareError"));
    m_errorLabel->setWordWrap(true);
    m_errorLabel->setStyleSheet(QStringLiteral("color: #c0392b;"));
    m_errorLabel->hide();
    layout->addWidget(m_errorLabel);
    m_blendNote =
        new QLabel(tr("A side samples another space: both sample the current clip alone (the blend "
                      "is left out)."));
    m_blendNote->setObjectName(QStringLiteral("compareBlendNote"));
    m_blendNote->setWordWrap(true);
    m_blendNote->setStyleSheet(QStringLiteral("color: #b35c00;"));
    m_blendNote->hide();
    layout->addWidget(m_blendNote);
    m_legend = new ColorLegend;
    m_legend->setObjectName(QStringLiteral("compareLegend"));
    layout->addWidget(m_legend);
    return m_figures;
}

void CompareDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) {
        disconnect(m_session, nullptr, this, nullptr);
        disconnect(m_session->comparison(), nullptr, this, nullptr);
        m_session->comparison()->setPanelVisible(false);
    }
    cancelScan();
    m_session = session;
    fillBackends();
    if (m_session) {
        connect(m_session, &Session::characterChanged, this, &CompareDock::onCharacterChanged);
        connect(m_session, &Session::currentClipChanged, this, &CompareDock::onClipChanged);
        connect(m_session, &Session::clipsChanged, this, &CompareDock::onClipChanged);
        connect(m_session, &Session::displayModeChanged, this, &CompareDock::onModeChanged);
        connect(m_session, &Session::timeChanged, this,
                [this](double t) { m_chart->setCurrentTime(t); });
        connectComparison();
        m_session->comparison()->setPanelVisible(isVisible());
    }
    onSettingsChanged();
    onCharacterChanged();
    onModeChanged();
}

void CompareDock::connectComparison() {
    Comparison* c = m_session->comparison();
    connect(c, &Comparison::resultsChanged, this, &CompareDock::updateFigures);
    connect(c, &Comparison::autoRangeChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::ghostVisibleChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::rangeMaxChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::thresholdChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::backendAChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::backendBChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::spaceAChanged, this, &CompareDock::onSettingsChanged);
    connect(c, &Comparison::spaceBChanged, this, &CompareDock::onSettingsChanged);
}

void CompareDock::connectWidgets() {
    // Edits go straight to the Session's Comparison; its …Changed signals bring them back.
    auto comparison = [this] { return m_session ? m_session->comparison() : nullptr; };
    connect(m_backendA, &QComboBox::currentIndexChanged, this, [this, comparison] {
        if (Comparison* c = comparison())
            c->setBackendA(m_backendA->currentData(kNameRole).toString());
    });
    connect(m_backendB, &QComboBox::currentIndexChanged, this, [this, comparison] {
        if (Comparison* c = comparison())
            c->setBackendB(m_backendB->currentData(kNameRole).toString());
    });
    connect(m_spaceA, &QComboBox::currentIndexChanged, this, [this, comparison] {
        if (Comparison* c = comparison()) c->setSpaceA(Space(m_spaceA->currentData().toInt()));
    });
    connect(m_spaceB, &QComboBox::currentIndexChanged, this, [this, comparison] {
        if (Comparison* c = comparison()) c->setSpaceB(Space(m_spaceB->currentData().toInt()));
    });
    connect(m_threshold, &QDoubleSpinBox::valueChanged, this, [comparison](double mm) {
        if (Comparison* c = comparison()) c->setThresholdMm(mm);
    });
    connect(m_autoRange, &QCheckBox::toggled, this, [comparison](bool on) {
        if (Comparison* c = comparison()) c->setAutoRange(on);
    });
    connect(m_rangeMax, &QDoubleSpinBox::valueChanged, this, [comparison](double mm) {
        if (Comparison* c = comparison()) c->setRangeMaxMm(mm);
    });
    connect(m_ghost, &QCheckBox::toggled, this, [comparison](bool on) {
        if (Comparison* c = comparison()) c->setGhostVisible(on);
    });
    connect(m_showOnMesh, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_session) return;
        const Mode mode = m_session->displayMode();
        if (on && mode != Mode::Difference) {
            m_modeBeforeDifference = mode;
            m_session->setDisplayMode(Mode::Difference);
        } else if (!on && mode == Mode::Difference) {
            m_session->setDisplayMode(m_modeBeforeDifference);
        }
    });
    connect(m_worstVertex, &QPushButton::clicked, this, [this] {
        if (m_session) m_session->setSelectedVertex(m_session->comparison()->stats().worstVertex);
    });
}

void CompareDock::fillBackends() {
    for (QComboBox* combo : {m_backendA, m_backendB}) {
        const QSignalBlocker block(combo);
        combo->clear();
        if (!m_session) continue;
        for (const core::BackendInfo& info : m_session->backends().list()) {
            combo->addItem(QString::fromStdString(info.label), QString::fromStdString(info.name));
            combo->setItemData(
                combo->count() - 1,
                QStringLiteral("%1\n%2").arg(QString::fromStdString(info.name),
                                             QString::fromStdString(info.description)),
                Qt::ToolTipRole);
        }
    }
}

void CompareDock::onSettingsChanged() {
    if (!m_session) return;
    const Comparison* c = m_session->comparison();
    selectData(m_backendA, c->backendA());
    selectData(m_backendB, c->backendB());
    for (auto [combo, space] :
         {std::pair{m_spaceA, c->spaceA()}, std::pair{m_spaceB, c->spaceB()}}) {
        const QSignalBlocker block(combo);
        combo->setCurrentIndex(combo->findData(int(space)));
    }
    for (auto [spin, value] :
         {std::pair{m_threshold, c->thresholdMm()}, std::pair{m_rangeMax, c->rangeMaxMm()}}) {
        const QSignalBlocker block(spin);
        spin->setValue(value);
    }
    for (auto [check, on] :
         {std::pair{m_autoRange, c->isAutoRange()}, std::pair{m_ghost, c->isGhostVisible()}}) {
        const QSignalBlocker block(check);
        check->setChecked(on);
    }
    m_chart->setThresholdMm(c->thresholdMm());
    updateScanCaption();
    updateEnabled();
    updateLegend();
}

void CompareDock::onModeChanged() {
    const bool difference = m_session && m_session->displayMode() == Mode::Difference;
    const QSignalBlocker block(m_showOnMesh);
    m_showOnMesh->setChecked(difference);
    updateLegend();
}

void CompareDock::onCharacterChanged() {
    cancelScan();
    clearScan();
    updateEnabled();
    updateFigures();
}

void CompareDock::updateFigures() {
    if (!m_session || !isVisible()) return;
    Comparison& c = *m_session->comparison();
    const bool has = m_session->document()->hasCharacter();
    const core::DifferenceStats& s = c.stats();
    const QString error = c.errorString();
    m_figures->setTitle(has ? tr("At %1 s").arg(m_session->time(), 0, 'f', 3) : tr("Now"));
    m_errorLabel->setText(error);
    m_errorLabel->setVisible(!error.isEmpty());
    m_blendNote->setVisible(c.blendIgnored());
    const bool result = has && error.isEmpty() && s.vertexCount > 0;
    const double size = c.modelSize();
    m_maxLabel->setText(
        result ? tr("%1 (%2 of model size)")
                     .arg(formatMillimetres(s.maxDistance), formatPercent(s.maxDistance / size))
               : QStringLiteral("–"));
    m_maxLabel->setToolTip(
        tr("Model size: the diagonal of the bind bounds, %1 m").arg(size, 0, 'f', 3));
    m_rmsLabel->setText(result ? formatMillimetres(s.rmsDistance) : QStringLiteral("–"));
    const bool worst = result && s.worstVertex >= 0 && s.maxDistance > 0.0;
    if (worst) {
        const core::SkinnedMesh& mesh = m_session->document()->character()->mesh;
        const auto joint =
            mesh.influences(
                    s.worstVertex)[static_cast<std::size_t>(mesh.dominantSlot(s.worstVertex))]
                .joint;
        m_worstVertex->setText(tr("vertex %1 (%2)")
                                   .arg(s.worstVertex)
                                   .arg(jointName(m_session->document()->character()->skeleton,
                                                  static_cast<int>(joint))));
    } else {
        m_worstVertex->setText(QStringLiteral("–"));
    }
    m_worstVertex->setEnabled(worst);
    m_aboveLabel->setText(
        result ? tr("%1 of %2 (%3)")
                     .arg(QLocale().toString(s.aboveThreshold), QLocale().toString(s.vertexCount),
                          formatPercent(static_cast<double>(s.aboveThreshold) / s.vertexCount))
               : QStringLiteral("–"));
    updateLegend();
}

void CompareDock::updateLegend() {
    const bool shown = m_session && m_session->document()->hasCharacter() &&
                       m_session->displayMode() == Mode::Difference;
    m_legend->setVisible(shown);
    if (!shown || !isVisible()) return;
    LegendContent content = differenceLegend(*m_session->comparison());
    if (content.ramp)
        m_legend->setRamp(std::move(content.ramp), std::move(content.ticks),
                          std::move(content.swatches));
    else
        m_legend->setSwatches(std::move(content.swatches));
}

void CompareDock::updateEnabled() {
    const bool has = m_session && m_session->document()->hasCharacter();
    const bool clip = has && m_session->currentAnimation();
    const bool running = isScanning();
    m_hint->setVisible(!has);
    // The scan runs with A, B and their spaces: they stay as they are until it ends.
    for (QWidget* w : std::initializer_list<QWidget*>{m_backendA, m_backendB, m_spaceA, m_spaceB})
        w->setEnabled(has && !running);
    for (QWidget* w :
         std::initializer_list<QWidget*>{m_threshold, m_autoRange, m_showOnMesh, m_ghost})
        w->setEnabled(has);
    m_rangeMax->setEnabled(has && m_session && !m_session->comparison()->isAutoRange());
    m_figures->setEnabled(has);
    m_scanButton->setEnabled(clip && !running);
    m_scanButton->setToolTip(
        !has    ? m_hint->text()
        : !clip ? tr("Needs a clip: the scan visits its keys and the times between them")
                : tr("Compare A and B at every key of the clip and between keys"));
    m_cancelButton->setEnabled(running);
    m_chart->setEnabled(has);
    m_findingsA->setEnabled(has);
    m_findingsB->setEnabled(has);
}

}  // namespace ui
