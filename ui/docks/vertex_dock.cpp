#include "ui/docks/vertex_dock.h"

#include <QClipboard>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <vector>

#include "ui/internal/deformation_probe.h"
#include "ui/internal/format.h"
#include "ui/internal/sized_widget.h"
#include "ui/models/vertex_derivation_model.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr int kPositionDecimals = 6;  // micrometres: a GPU difference of 0.01 mm shows
constexpr const char* kFields[] = {"sum",         "blendReal", "normalizedReal", "flipped",
                                   "cpuPosition", "gpuSource", "gpuPosition",    "difference"};

QString position(const glm::dvec3& p) {
    return formatVec(glm::vec3(p), kPositionDecimals) + QStringLiteral(" m");
}

QString dualQuaternion(const glm::dquat& real, const glm::dquat& dual) {
    return QStringLiteral("r %1\nd %2")
        .arg(formatQuat(glm::quat(real), 5), formatQuat(glm::quat(dual), 5));
}

const core::BackendInfo* activeBackend(const Session& session) {
    return session.backends().find(session.backendName().toStdString());
}

}  // namespace

VertexDock::VertexDock(QWidget* parent) : QDockWidget(tr("Vertex"), parent) {
    setObjectName(QStringLiteral("vertexDock"));
    setWidget(createContent());
    clear(tr("No character loaded."));
}

QWidget* VertexDock::createContent() {
    auto* content = new SizedWidget({340, 480});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* header = new QHBoxLayout;
    m_title = new QLabel;
    m_title->setObjectName(QStringLiteral("vertexTitle"));
    m_title->setWordWrap(true);
    m_title->setTextFormat(Qt::RichText);
    m_copy = new QPushButton(tr("Copy"));
    m_copy->setObjectName(QStringLiteral("copyDerivationButton"));
    m_copy->setToolTip(tr("Copy the derivation as text"));
    connect(m_copy, &QPushButton::clicked, this,
            [this] { QGuiApplication::clipboard()->setText(derivationText()); });
    header->addWidget(m_title, 1);
    header->addWidget(m_copy, 0, Qt::AlignTop);
    layout->addLayout(header);
    layout->addWidget(createTable());

    m_form = new QFormLayout;
    m_form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_form->setLabelAlignment(Qt::AlignRight);
    addRow(m_form, tr("Σ contributions"), QStringLiteral("sum"));
    addRow(m_form, tr("Blend Σ s·w·q"), QStringLiteral("blendReal"));
    addRow(m_form, tr("Normalised"), QStringLiteral("normalizedReal"));
    addRow(m_form, tr("Flipped"), QStringLiteral("flipped"));
    addRow(m_form, tr("CPU reference"), QStringLiteral("cpuPosition"));
    addRow(m_form, tr("GPU backend"), QStringLiteral("gpuSource"));
    addRow(m_form, tr("GPU read-back"), QStringLiteral("gpuPosition"));
    addRow(m_form, tr("GPU − CPU"), QStringLiteral("difference"));
    layout->addLayout(m_form);
    layout->addStretch(1);
    return content;
}

QTableView* VertexDock::createTable() {
    m_model = new VertexDerivationModel(this);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("derivationTable"));
    m_table->setModel(m_model);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(VertexDerivationModel::JointColumn,
                                                      QHeaderView::Stretch);
    m_table->horizontalHeader()->setStretchLastSection(false);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setWordWrap(false);
    m_table->setTextElideMode(Qt::ElideMiddle);
    m_table->setToolTip(tr("Double-click a row to select its joint"));
    // As tall as its rows (up to the dock's room): the sums below stay next to the terms.
    m_table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    m_table->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
    connect(m_table, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
        if (m_session)
            m_session->setSelectedJoint(index.data(VertexDerivationModel::JointRole).toInt());
    });
    return m_table;
}

void VertexDock::addRow(QFormLayout* form, const QString& label, const QString& name) {
    auto* value = new QLabel(QStringLiteral("–"));
    value->setObjectName(name);
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setPointSizeF(mono.pointSizeF() * 0.92);
    value->setFont(mono);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    if (name == QLatin1String("gpuSource") || name == QLatin1String("flipped")) {
        value->setWordWrap(true);
        value->setFont(font());
    }
    form->addRow(label, value);
}

void VertexDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::characterChanged, this, &VertexDock::onCharacterChanged);
        connect(m_session, &Session::selectedVertexChanged, this, &VertexDock::refresh);
        connect(m_session, &Session::poseChanged, this, &VertexDock::refresh);
        connect(m_session, &Session::backendNameChanged, this, &VertexDock::refresh);
    }
    onCharacterChanged();
}

void VertexDock::onCharacterChanged() {
    m_model->clear();
    refresh();
}

void VertexDock::showEvent(QShowEvent* event) {
    QDockWidget::showEvent(event);
    refresh();  // hidden, it skipped the work
}

const core::VertexDerivation& VertexDock::derivation() const {
    return m_model->derivation();
}

QString VertexDock::fieldText(const QString& name) const {
    const auto* label = widget()->findChild<QLabel*>(name);
    return label ? label->text() : QString();
}

QLabel* VertexDock::field(const char* name) const {
    return widget()->findChild<QLabel*>(QLatin1String(name));
}

void VertexDock::showUsedColumns() {
    for (int column = 0; column < VertexDerivationModel::ColumnCount; ++column)
        m_table->setColumnHidden(column, !m_model->isColumnUsed(column));
}

void VertexDock::clear(const QString& why) {
    m_model->clear();
    showUsedColumns();
    m_title->setText(why);
    for (const char* name : kFields) field(name)->setText(QStringLiteral("–"));
    for (const char* name : {"blendReal", "normalizedReal", "flipped"})
        m_form->setRowVisible(field(name), false);
    m_gpuBackend.clear();
    m_gpuDifferenceMm = -1.0;
    m_copy->setEnabled(false);
}

void VertexDock::refresh() {
    if (!m_session || !m_session->document()->character()) return clear(tr("No character loaded."));
    const int vertex = m_session->selectedVertex();
    if (vertex < 0) return clear(tr("Click the mesh in the viewport to pick a vertex."));
    const core::BackendInfo* backend = activeBackend(*m_session);
    if (!backend) return clear(tr("No skinning backend is chosen."));
    if (!isVisible()) return;  // showEvent() catches up
    showCpu();
    showDualQuaternion();
    scheduleGpu();
}

void VertexDock::showCpu() {
    const core::Character& c = *m_session->document()->character();
    const core::BackendInfo& backend = *activeBackend(*m_session);
    const core::VertexDerivation d =
        core::deriveVertex(c, m_session->pose(), *backend.module, m_session->selectedVertex());
    m_model->setDerivation(m_session->document()->character(), d);
    showUsedColumns();
    m_title->setText(tr("<b>Vertex %1</b> · %2 · <i>%3</i> (%4) · %5 s")
                         .arg(d.vertex)
                         .arg(countOf(int(d.terms.size()), tr("influence"), tr("influences")))
                         .arg(QString::fromLatin1(backend.module->label).toHtmlEscaped(),
                              QString::fromLatin1(backend.module->id))
                         .arg(m_session->time(), 0, 'f', 3));
    glm::dvec3 sum(0.0);
    for (const core::InfluenceTerm& t : d.terms) sum += t.contribution;
    const bool dq = d.family == core::SkinningMethod::DualQuaternion;
    m_form->setRowVisible(field("sum"), !dq);
    field("sum")->setText(position(sum));
    field("cpuPosition")
        ->setText(position(d.position) +
                  (d.fallback ? tr("\n(degenerate blend: linear blend used)") : QString()));
    m_copy->setEnabled(true);
}

void VertexDock::showDualQuaternion() {
    const core::VertexDerivation& d = m_model->derivation();
    const bool dq = d.family == core::SkinningMethod::DualQuaternion;
    for (const char* name : {"blendReal", "normalizedReal", "flipped"})
        m_form->setRowVisible(field(name), dq);
    if (!dq) return;
    field("blendReal")->setText(dualQuaternion(d.blendReal, d.blendDual));
    field("normalizedReal")
        ->setText(d.fallback ? tr("degenerate (|r| ≈ 0): not normalised")
                             : dualQuaternion(d.normalizedReal, d.normalizedDual));
    QStringList flipped;
    for (const core::InfluenceTerm& t : d.terms)
        if (t.flipped)
            flipped << QStringLiteral("%1 #%2")
                           .arg(jointName(m_session->document()->character()->skeleton, t.joint))
                           .arg(t.joint);
    field("flipped")->setText(flipped.isEmpty()
                                  ? tr("none (every rotation on the dominant one's side)")
                                  : flipped.join(QStringLiteral(", ")));
}

void VertexDock::scheduleGpu() {
    if (m_gpuPending) return;
    m_gpuPending = true;
    // One read-back per event-loop turn: a scrub emits poseChanged many times.
    QTimer::singleShot(0, this, [this] {
        m_gpuPending = false;
        if (m_session && m_session->document()->character() && m_session->selectedVertex() >= 0 &&
            isVisible())
            showGpu();
    });
}

QString VertexDock::chooseGpuBackend(QString* why) const {
    const core::BackendInfo* active = activeBackend(*m_session);
    if (active->device == core::SkinningDevice::Gpu) return QString::fromStdString(active->name);
    for (const core::BackendInfo& info : m_session->backends().list())
        if (info.device == core::SkinningDevice::Gpu && info.module == active->module) {
            *why =
                tr("%1, the first GPU backend of the method (the active backend %2 runs on the "
                   "CPU)")
                    .arg(QString::fromStdString(info.name), QString::fromStdString(active->name));
            return QString::fromStdString(info.name);
        }
    *why = tr("none: no GPU backend computes %1").arg(QString::fromLatin1(active->module->label));
    return {};
}

void VertexDock::showGpu() {
    m_gpuDifferenceMm = -1.0;
    QString why;
    m_gpuBackend = chooseGpuBackend(&why);
    if (why.isEmpty()) why = tr("%1, the active backend").arg(m_gpuBackend);
    field("gpuSource")->setText(why);
    if (m_gpuBackend.isEmpty()) {
        field("gpuPosition")->setText(QStringLiteral("–"));
        field("difference")->setText(QStringLiteral("–"));
        return;
    }
    std::vector<glm::vec3> positions;
    QString error;
    if (!m_session->deformationProbe().deform(m_gpuBackend.toStdString(), m_session->pose(),
                                              positions, nullptr, &error)) {
        field("gpuPosition")->setText(tr("failed: %1").arg(error));
        field("difference")->setText(QStringLiteral("–"));
        m_gpuBackend.clear();
        return;
    }
    const core::VertexDerivation& d = m_model->derivation();
    m_gpuPosition = glm::dvec3(positions[static_cast<size_t>(d.vertex)]);
    m_gpuDifferenceMm = glm::length(m_gpuPosition - d.position) * 1000.0;
    field("gpuPosition")->setText(position(m_gpuPosition));
    field("difference")->setText(tr("%1 mm").arg(m_gpuDifferenceMm, 0, 'f', 6));
}

QString VertexDock::derivationText() const {
    const core::VertexDerivation& d = m_model->derivation();
    if (!m_session || !m_session->document()->character() || d.vertex < 0) return {};
    const core::Skeleton& s = m_session->document()->character()->skeleton;
    const bool dq = d.family == core::SkinningMethod::DualQuaternion;
    auto vec = [](const glm::dvec3& v) {
        return QString::asprintf("(%.6f, %.6f, %.6f)", v.x, v.y, v.z);
    };
    auto quat = [](const glm::dquat& q) {
        return QString::asprintf("(%.6f, %.6f, %.6f, %.6f)", q.x, q.y, q.z, q.w);
    };
    QStringList lines;
    lines << QStringLiteral("vertex %1 at %2 s, method %3, backend %4")
                 .arg(d.vertex)
                 .arg(m_session->time(), 0, 'f', 6)
                 .arg(QString::fromLatin1(d.methodId), m_session->backendName());
    lines << QStringLiteral("bind position %1").arg(vec(d.bindPosition));
    for (const core::InfluenceTerm& t : d.terms) {
        QString line = QStringLiteral("slot %1 joint %2 %3 weight %4 local %5")
                           .arg(t.slot)
                           .arg(t.joint)
                           .arg(QString::fromStdString(s.name(t.joint)))
                           .arg(t.weight, 0, 'f', 6)
                           .arg(vec(t.local));
        if (dq)
            line += QStringLiteral(" sign %1 dual quaternion real %2 dual %3 (x y z w)")
                        .arg(t.flipped ? QStringLiteral("-1") : QStringLiteral("+1"),
                             quat(t.dualReal), quat(t.dualDual));
        else
            line += QStringLiteral(" contribution %1").arg(vec(t.contribution));
        lines << line;
    }
    if (dq) {
        lines << QStringLiteral("blend real %1 dual %2").arg(quat(d.blendReal), quat(d.blendDual));
        lines << QStringLiteral("normalised real %1 dual %2")
                     .arg(quat(d.normalizedReal), quat(d.normalizedDual));
    } else {
        glm::dvec3 sum(0.0);
        for (const core::InfluenceTerm& t : d.terms) sum += t.contribution;
        lines << QStringLiteral("sum %1").arg(vec(sum));
    }
    lines << QStringLiteral("cpu reference %1").arg(vec(d.position));
    if (m_gpuDifferenceMm >= 0.0)
        lines << QStringLiteral("gpu %1 read back %2, difference %3 mm")
                     .arg(m_gpuBackend, vec(m_gpuPosition))
                     .arg(m_gpuDifferenceMm, 0, 'f', 6);
    else
        lines << QStringLiteral("gpu %1").arg(fieldText(QStringLiteral("gpuSource")));
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

}  // namespace ui
