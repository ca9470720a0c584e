#include "ui/models/vertex_influence_model.h"

#include <QColor>
#include <QFontDatabase>

#include "core/quaternion.h"
#include "ui/internal/format.h"

namespace ui {

namespace {

// x, y and z on three lines: narrow columns that still line the digits up.
QString stackedComponents(const glm::vec3& v) {
    return QStringLiteral("%1\n%2\n%3")
        .arg(formatNumber(v.x), formatNumber(v.y), formatNumber(v.z));
}

}  // namespace

VertexInfluenceModel::VertexInfluenceModel(QObject* parent) : QAbstractTableModel(parent) {}

void VertexInfluenceModel::setVertex(std::shared_ptr<const core::Character> character, int vertex,
                                     const core::Pose& pose) {
    beginResetModel();
    m_character = std::move(character);
    m_vertex = m_character && vertex >= 0 && vertex < m_character->mesh.vertexCount() ? vertex : -1;
    m_rows.clear();
    if (m_vertex >= 0)
        for (const core::Influence& influence : m_character->mesh.influences(m_vertex))
            if (influence.weight > 0.0f) m_rows.push_back({influence, glm::vec3(0.0f)});
    computeContributions(pose);
    endResetModel();
}

void VertexInfluenceModel::setPose(const core::Pose& pose) {
    if (m_rows.empty()) return;
    computeContributions(pose);
    emit dataChanged(index(0, ContributionColumn), index(rowCount() - 1, ContributionColumn));
}

void VertexInfluenceModel::computeContributions(const core::Pose& pose) {
    for (Row& row : m_rows) {
        const auto j = static_cast<size_t>(row.influence.joint);
        if (j >= pose.positions.size()) {
            row.contribution = glm::vec3(0.0f);
            continue;
        }
        // The seed formula's term for this slot: w_k (p_jk + q_jk x_k).
        row.contribution =
            row.influence.weight *
            (pose.positions[j] + core::applyRotation(pose.orientations[j], row.influence.local));
    }
}

glm::vec3 VertexInfluenceModel::blendedPosition() const {
    glm::vec3 sum(0.0f);
    for (const Row& row : m_rows) sum += row.contribution;
    return sum;
}

int VertexInfluenceModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int VertexInfluenceModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant VertexInfluenceModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const Row& row = m_rows[static_cast<size_t>(index.row())];
    const int joint = static_cast<int>(row.influence.joint);
    if (role == JointRole) return joint;
    if (role == Qt::FontRole && index.column() != JointColumn) {
        QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
        mono.setPointSizeF(mono.pointSizeF() * 0.92);  // three stacked lines per row stay compact
        return mono;
    }
    if (role == Qt::TextAlignmentRole && index.column() != JointColumn)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && index.column() == LocalColumn)
        return formatVec(row.influence.local);
    if (role == Qt::ToolTipRole && index.column() == ContributionColumn)
        return formatVec(row.contribution);
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
    switch (index.column()) {
        case JointColumn:
            return QStringLiteral("%1 #%2").arg(jointName(m_character->skeleton, joint)).arg(joint);
        case WeightColumn:
            return QString::number(static_cast<double>(row.influence.weight), 'f', 4);
        case LocalColumn:
            return stackedComponents(row.influence.local);
        case ContributionColumn:
            return stackedComponents(row.contribution);
        default:
            return {};
    }
}

QVariant VertexInfluenceModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
    if (orientation != Qt::Horizontal) return {};
    if (role == Qt::ToolTipRole && section == LocalColumn)
        return tr("The vertex in the joint's bind frame, as stored in the mesh file");
    if (role == Qt::ToolTipRole && section == ContributionColumn)
        return tr(
            "w · (joint position + joint rotation · local): the slot's share of the deformed "
            "position");
    if (role != Qt::DisplayRole) return {};
    switch (section) {
        case JointColumn:
            return tr("Joint");
        case WeightColumn:
            return tr("Weight");
        case LocalColumn:
            return tr("Local");
        case ContributionColumn:
            return tr("Contrib.");
        default:
            return {};
    }
}

}  // namespace ui
