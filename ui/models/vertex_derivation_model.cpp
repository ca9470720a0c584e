#include "ui/models/vertex_derivation_model.h"

#include <QColor>
#include <QFontDatabase>

#include "ui/internal/format.h"

namespace ui {

namespace {

constexpr int kDecimals = 4;

// Components on lines of their own: narrow columns that still line the digits up.
QString stacked(const glm::dvec3& v) {
    return QStringLiteral("%1\n%2\n%3")
        .arg(formatNumber(float(v.x), kDecimals), formatNumber(float(v.y), kDecimals),
             formatNumber(float(v.z), kDecimals));
}

// x y z w on four lines (the files' order, as the rest of the inspector writes them).
QString stacked(const glm::dquat& q) {
    return QStringLiteral("%1\n%2\n%3\n%4")
        .arg(formatNumber(float(q.x), kDecimals), formatNumber(float(q.y), kDecimals),
             formatNumber(float(q.z), kDecimals), formatNumber(float(q.w), kDecimals));
}

bool isDualQuaternion(const core::VertexDerivation& d) {
    return d.family == core::SkinningMethod::DualQuaternion;
}

double signedWeight(const core::InfluenceTerm& term) {
    return (term.flipped ? -1.0 : 1.0) * term.weight;
}

}  // namespace

VertexDerivationModel::VertexDerivationModel(QObject* parent) : QAbstractTableModel(parent) {}

void VertexDerivationModel::setDerivation(std::shared_ptr<const core::Character> character,
                                          const core::VertexDerivation& derivation) {
    const bool sameRows = character == m_character && derivation.vertex == m_derivation.vertex &&
                          derivation.family == m_derivation.family &&
                          derivation.terms.size() == m_derivation.terms.size();
    if (!sameRows) beginResetModel();
    m_character = std::move(character);
    m_derivation = m_character ? derivation : core::VertexDerivation{};
    if (!sameRows) {
        endResetModel();
    } else if (rowCount() > 0) {
        // Playing changes the numbers only: keep the view's selection and scroll position.
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
}

void VertexDerivationModel::clear() {
    setDerivation(nullptr, {});
}

bool VertexDerivationModel::isColumnUsed(int column) const {
    return isDualQuaternion(m_derivation) || (column != DualColumn && column != SignColumn);
}

int VertexDerivationModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !m_character ? 0 : static_cast<int>(m_derivation.terms.size());
}

int VertexDerivationModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant VertexDerivationModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const core::InfluenceTerm& term = m_derivation.terms[static_cast<size_t>(index.row())];
    switch (role) {
        case JointRole:
            return term.joint;
        case FlippedRole:
            return term.flipped;
        case Qt::FontRole: {
            if (index.column() == JointColumn) return {};
            QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
            mono.setPointSizeF(mono.pointSizeF() * 0.92);  // stacked lines per row stay compact
            return mono;
        }
        case Qt::TextAlignmentRole:
            return index.column() == JointColumn ? int(Qt::AlignLeft | Qt::AlignVCenter)
                                                 : int(Qt::AlignRight | Qt::AlignVCenter);
        case Qt::ForegroundRole:
            if (index.column() == SignColumn && term.flipped) return QColor(0xb0, 0x00, 0x20);
            return {};
        case Qt::DisplayRole:
        case Qt::ToolTipRole:
            return display(term, index.column());
        default:
            return {};
    }
}

QVariant VertexDerivationModel::display(const core::InfluenceTerm& term, int column) const {
    const bool dq = isDualQuaternion(m_derivation);
    switch (column) {
        case JointColumn:
            return QStringLiteral("%1 #%2")
                .arg(jointName(m_character->skeleton, term.joint))
                .arg(term.joint);
        case WeightColumn:
            return QString::number(term.weight, 'f', kDecimals);
        case LocalColumn:
            return stacked(term.local);
        case ContributionColumn:
            return dq ? stacked(signedWeight(term) * term.dualReal) : stacked(term.contribution);
        case DualColumn:
            return dq ? QVariant(stacked(signedWeight(term) * term.dualDual)) : QVariant();
        case SignColumn:
            if (!dq) return {};
            return term.flipped ? QStringLiteral("−1") : QStringLiteral("+1");
        default:
            return {};
    }
}

QVariant VertexDerivationModel::headerData(int section, Qt::Orientation orientation,
                                           int role) const {
    if (orientation != Qt::Horizontal) return {};
    const bool dq = isDualQuaternion(m_derivation);
    if (role == Qt::ToolTipRole) {
        switch (section) {
            case LocalColumn:
                return tr("The vertex in the joint's bind frame, as stored in the mesh file");
            case ContributionColumn:
                return dq ? tr("s · w · r: the real part of the joint's unit dual quaternion (x y "
                               "z w), weighted and signed, as it enters the blend")
                          : tr("The influence's term of the deformed position under the method");
            case DualColumn:
                return tr("s · w · d: the dual part (x y z w), weighted and signed");
            case SignColumn:
                return tr(
                    "−1 where the joint's rotation is antipodal to the dominant influence's "
                    "(negative dot product): the dual quaternion is negated before blending");
            default:
                return {};
        }
    }
    if (role != Qt::DisplayRole) return {};
    switch (section) {
        case JointColumn:
            return tr("Joint");
        case WeightColumn:
            return tr("Weight");
        case LocalColumn:
            return tr("Local");
        case ContributionColumn:
            return dq ? tr("s·w·r") : tr("Contrib.");
        case DualColumn:
            return dq ? tr("s·w·d") : QString();
        case SignColumn:
            return dq ? tr("s") : QString();
        default:
            return {};
    }
}

}  // namespace ui
