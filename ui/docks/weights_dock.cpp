#include "ui/docks/weights_dock.h"

#include <QComboBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "core/mesh_stats.h"
#include "ui/comparison.h"
#include "ui/internal/color_legend.h"
#include "ui/internal/format.h"
#include "ui/internal/legend_content.h"
#include "ui/internal/sized_widget.h"
#include "ui/models/vertex_influence_model.h"
#include "ui/session.h"

namespace ui {

namespace {

using Mode = Session::DisplayMode;
constexpr int kLegendMaxHeight = 110;  // px: about six joints, then the legend scrolls

QLabel* monoLabel(const QString& name) {
    auto* label = new QLabel(QStringLiteral("–"));
    label->setObjectName(name);
    label->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

}  // namespace

WeightsDock::WeightsDock(QWidget* parent) : QDockWidget(tr("Weights"), parent) {
    setObjectName(QStringLiteral("weightsDock"));
    auto* content = new SizedWidget({320, 515});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(createDisplayGroup());
    layout->addWidget(createVertexGroup(), 1);
    setWidget(content);
}

QWidget* WeightsDock::createDisplayGroup() {
    auto* box = new QGroupBox(tr("Display"));
    auto* form = new QFormLayout(box);
    m_displayForm = form;
    m_mode = new QComboBox;
    m_mode->setObjectName(QStringLiteral("displayModeCombo"));
    for (const auto& [mode, text] : displayModeNames()) m_mode->addItem(text, int(mode));
    m_joint = new QComboBox;
    m_joint->setObjectName(QStringLiteral("heatmapJointCombo"));
    m_joint->setToolTip(
        tr("The joint whose weights the heatmap shows (also set by selecting a joint)"));
    m_legend = new ColorLegend;
    m_legend->setObjectName(QStringLiteral("colorLegend"));
    m_legendNote = new QLabel;
    m_legendNote->setObjectName(QStringLiteral("legendNote"));
    m_legendNote->setWordWrap(true);
    form->addRow(tr("Mode"), m_mode);
    form->addRow(tr("Joint"), m_joint);
    // Every joint of the dominant-joint map is listed: past a few rows the legend scrolls.
    m_legendScroll = new QScrollArea;
    m_legendScroll->setObjectName(QStringLiteral("legendScroll"));
    m_legendScroll->setWidget(m_legend);
    m_legendScroll->setWidgetResizable(true);
    m_legendScroll->setFrameShape(QFrame::NoFrame);
    m_legendScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    form->addRow(m_legendScroll);
    form->addRow(m_legendNote);

    connect(m_mode, &QComboBox::currentIndexChanged, this, [this] {
        if (m_session) m_session->setDisplayMode(Mode(m_mode->currentData().toInt()));
    });
    connect(m_joint, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_session && index >= 0) m_session->setHeatmapJoint(index);
    });
    return box;
}

QWidget* WeightsDock::createVertexGroup() {
    auto* box = new QGroupBox(tr("Picked vertex"));
    auto* layout = new QVBoxLayout(box);
    m_vertexTitle = new QLabel;
    m_vertexTitle->setObjectName(QStringLiteral("vertexTitle"));
    m_vertexTitle->setWordWrap(true);
    auto* form = new QFormLayout;
    m_vertexBind = monoLabel(QStringLiteral("vertexBind"));
    m_vertexDeformed = monoLabel(QStringLiteral("vertexDeformed"));
    m_vertexBlend = monoLabel(QStringLiteral("vertexBlend"));
    form->addRow(tr("Bind position"), m_vertexBind);
    form->addRow(tr("Deformed"), m_vertexDeformed);
    // The contributions below are the seed formula's, whatever the active method: the Vertex
    // dock derives the vertex under the active one.
    form->addRow(tr("Σ seed formula"), m_vertexBlend);
    m_influences = new VertexInfluenceModel(this);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("influenceTable"));
    m_table->setModel(m_influences);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(VertexInfluenceModel::JointColumn,
                                                      QHeaderView::Stretch);
    m_table->horizontalHeader()->setStretchLastSection(false);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setWordWrap(false);
    m_table->setTextElideMode(Qt::ElideMiddle);
    m_table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_table->setToolTip(tr("Double-click a row to select its joint"));
    connect(m_table, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
        if (m_session)
            m_session->setSelectedJoint(index.data(VertexInfluenceModel::JointRole).toInt());
    });
    layout->addWidget(m_vertexTitle);
    layout->addLayout(form);
    layout->addWidget(m_table, 1);
    return box;
}

void WeightsDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    if (m_session) disconnect(m_session->comparison(), nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        // The Compare modes' legends follow the live difference and the volume field.
        Comparison* comparison = m_session->comparison();
        auto legendFor = [this](Mode mode) {
            return [this, mode] {
                if (m_session && m_session->displayMode() == mode && isVisible()) updateLegend();
            };
        };
        connect(comparison, &Comparison::resultsChanged, this, legendFor(Mode::Difference));
        connect(comparison, &Comparison::autoRangeChanged, this, legendFor(Mode::Difference));
        connect(comparison, &Comparison::rangeMaxChanged, this, legendFor(Mode::Difference));
        connect(comparison, &Comparison::volumeChanged, this, legendFor(Mode::VolumeChange));
        connect(m_session, &Session::characterChanged, this, &WeightsDock::onCharacterChanged);
        connect(m_session, &Session::displayModeChanged, this, &WeightsDock::onModeChanged);
        connect(m_session, &Session::heatmapJointChanged, this,
                &WeightsDock::onHeatmapJointChanged);
        connect(m_session, &Session::selectedVertexChanged, this, &WeightsDock::onVertexChanged);
        connect(m_session, &Session::poseChanged, this, &WeightsDock::onPoseChanged);
        connect(m_session, &Session::backendNameChanged, this, &WeightsDock::updateVertexPositions);
    }
    onCharacterChanged();
}

void WeightsDock::onCharacterChanged() {
    {
        const QSignalBlocker block(m_joint);
        m_joint->clear();
        m_dominantCounts.clear();
        if (m_session && m_session->document()->character()) {
            const core::Character& c = *m_session->document()->character();
            for (int j = 0; j < c.skeleton.jointCount(); ++j)
                m_joint->addItem(QStringLiteral("%1 #%2").arg(jointName(c.skeleton, j)).arg(j));
            m_dominantCounts = dominantJointCounts(c);
        }
    }
    onModeChanged();
    onHeatmapJointChanged();
    onVertexChanged();
}

void WeightsDock::onModeChanged() {
    const Mode mode = m_session ? m_session->displayMode() : Mode::Shaded;
    {
        const QSignalBlocker block(m_mode);
        m_mode->setCurrentIndex(m_mode->findData(int(mode)));
    }
    // The joint only matters to the heatmap: elsewhere its row would take the table's room.
    m_joint->setEnabled(m_session && m_session->document()->hasCharacter());
    m_displayForm->setRowVisible(m_joint, mode == Mode::WeightHeatmap);
    updateLegend();
}

void WeightsDock::onHeatmapJointChanged() {
    if (m_session) {
        const QSignalBlocker block(m_joint);
        m_joint->setCurrentIndex(m_session->heatmapJoint());
    }
    updateLegend();
}

void WeightsDock::updateLegend() {
    const Mode mode = m_session ? m_session->displayMode() : Mode::Shaded;
    const core::Character* c = m_session ? m_session->document()->character().get() : nullptr;
    LegendContent content =
        legendContent(mode, c, m_session ? m_session->heatmapJoint() : 0, m_dominantCounts,
                      m_session ? m_session->comparison() : nullptr);
    if (content.ramp)
        m_legend->setRamp(std::move(content.ramp), std::move(content.ticks),
                          std::move(content.swatches));
    else
        m_legend->setSwatches(std::move(content.swatches));
    const bool shown = content.ramp || !m_legend->labels().isEmpty();
    m_legend->setVisible(shown);
    m_legendScroll->setVisible(shown);
    m_legendScroll->setFixedHeight(std::min(m_legend->sizeHint().height(), kLegendMaxHeight));
    m_legendNote->setText(content.note);
}

void WeightsDock::onVertexChanged() {
    const int vertex = m_session ? m_session->selectedVertex() : -1;
    if (m_session)
        m_influences->setVertex(m_session->document()->character(), vertex, m_session->pose());
    if (vertex < 0) {
        m_vertexTitle->setText(m_session && m_session->document()->hasCharacter()
                                   ? tr("Click the mesh in the viewport to pick a vertex.")
                                   : tr("No character loaded."));
    } else {
        m_vertexTitle->setText(
            tr("<b>Vertex %1</b>, %2")
                .arg(vertex)
                .arg(countOf(m_influences->rowCount(), tr("influence"), tr("influences"))));
    }
    updateVertexPositions();
}

void WeightsDock::onPoseChanged() {
    if (m_influences->vertex() < 0 || !isVisible()) return;
    m_influences->setPose(m_session->pose());
    updateVertexPositions();
}

void WeightsDock::updateVertexPositions() {
    const int vertex = m_influences->vertex();
    if (!m_session || vertex < 0 || !m_session->document()->character()) {
        for (QLabel* label : {m_vertexBind, m_vertexDeformed, m_vertexBlend})
            label->setText(QStringLiteral("–"));
        return;
    }
    const auto v = static_cast<size_t>(vertex);
    m_vertexBind->setText(formatVec(m_session->document()->character()->mesh.positions()[v]));
    m_vertexDeformed->setText(formatVec(m_session->deformedVertex(vertex)));
    m_vertexBlend->setText(formatVec(m_influences->blendedPosition()));
}

QString WeightsDock::vertexSummary() const {
    return QStringList{m_vertexTitle->text(), m_vertexBind->text(), m_vertexDeformed->text(),
                       m_vertexBlend->text()}
        .join('\n');
}

}  // namespace ui
