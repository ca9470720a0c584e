#include "ui/internal/joint_chain_view.h"

#include <QClipboard>
#include <QFontDatabase>
#include <QGuiApplication>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/internal/format.h"

namespace ui::internal {

namespace {

constexpr int kMatrixDecimals = 4;  // 4 columns of "%8.4f" fit a dock 260 pixels wide

QFont monoFont(const QFont& base) {
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setPointSizeF(base.pointSizeF() * 0.92);  // as the dock's other values
    return mono;
}

// A cell of a matrix row; rounding to zero drops the sign ("-0.0000" reads as an error).
QString cell(double x) {
    if (std::abs(x) < 0.5 * std::pow(10.0, -kMatrixDecimals)) x = 0.0;
    return QString::asprintf("%8.*f", kMatrixDecimals, x);
}

// Row by row (GLM stores columns: row r is m[0][r] m[1][r] m[2][r] m[3][r]).
QString matrixText(const glm::dmat4& m) {
    QStringList rows;
    for (int r = 0; r < 4; ++r) {
        QStringList cells;
        for (int c = 0; c < 4; ++c) cells << cell(m[c][r]);
        rows << cells.join(QLatin1Char(' '));
    }
    return rows.join(QLatin1Char('\n'));
}

QString vecText(const glm::dvec3& v, int decimals = kMatrixDecimals) {
    return formatVec(glm::vec3(v), decimals);
}

QString quatText(const glm::dquat& q) {
    return formatQuat(glm::quat(q), kMatrixDecimals);
}

QString localText(const core::LocalTransform& l) {
    const double angle = 2.0 * std::acos(std::clamp(std::abs(l.rotation.w), 0.0, 1.0));
    return QStringLiteral("T %1 m\nR %2 %3°\nS %4")
        .arg(vecText(l.translation), quatText(l.rotation))
        .arg(angle * 180.0 / 3.14159265358979323846, 0, 'f', 1)
        .arg(vecText(l.scale));
}

}  // namespace

JointChainView::JointChainView(QWidget* parent)
    : QWidget(parent),
      m_twist(new QLabel),
      m_note(new QLabel),
      m_warnings(new QLabel),
      m_copy(new QPushButton(tr("Copy as text"))) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 6, 0, 0);
    layout->setSpacing(2);
    createHeader(layout);
    m_local = addPart(tr("Local TRS"), QStringLiteral("localTrs"));
    m_local->setToolTip(
        tr("Translation (m), rotation as a unit quaternion x y z w with its angle, "
           "scale: the joint's transform relative to its parent"));
    m_parentWorld = addPart(tr("Parent world"), QStringLiteral("parentWorld"));
    m_world = addPart(tr("World"), QStringLiteral("world"));
    m_inverseBind = addPart(tr("Inverse bind"), QStringLiteral("inverseBind"));
    m_skinning = addPart(tr("Skinning = world × inverse bind"), QStringLiteral("skinning"));
    m_determinant = addPart(tr("Determinant (3×3)"), QStringLiteral("determinant"));
    m_worldScale = addPart(tr("World scale (column lengths)"), QStringLiteral("worldScale"));
    m_dualQuaternion = addPart(tr("Dual quaternion (x y z w)"), QStringLiteral("dualQuaternion"));
    clear();
}

void JointChainView::createHeader(QVBoxLayout* layout) {
    auto* title = new QLabel(tr("Twist and matrix chain"));
    QFont bold = title->font();
    bold.setBold(true);
    title->setFont(bold);
    layout->addWidget(title);
    m_copy->setObjectName(QStringLiteral("copyChainButton"));
    m_copy->setToolTip(
        tr("Copy the chain as text (6 decimals), as `skinspect-cli info --joint` prints it"));
    // Left-aligned under the title: the matrices make the section wider than the default
    // dock, and a button at the right (or beside the title) was scrolled out of view.
    layout->addWidget(m_copy, 0, Qt::AlignLeft);
    connect(m_copy, &QPushButton::clicked, this,
            [this] { QGuiApplication::clipboard()->setText(m_text); });

    m_twist->setObjectName(QStringLiteral("twist"));
    m_twist->setFont(monoFont(font()));
    m_twist->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_twist->setToolTip(
        tr("Rotation about the bone axis relative to the bind pose (swing-twist "
           "decomposition), in (-180°, 180°]; the axis is in the joint's bind frame"));
    layout->addWidget(m_twist);
    m_note->setObjectName(QStringLiteral("chainNote"));
    m_note->setWordWrap(true);
    m_note->setStyleSheet(QStringLiteral("color: gray"));
    layout->addWidget(m_note);
    m_warnings->setObjectName(QStringLiteral("chainWarnings"));
    m_warnings->setWordWrap(true);
    m_warnings->setFont(bold);
    // Amber, not red: a scaled joint is legal, it only breaks methods that assume rigid ones.
    m_warnings->setStyleSheet(
        QStringLiteral("QLabel { background: #fff1c2; color: #5c3b00; "
                       "border: 1px solid #d99a00; padding: 4px; }"));
    layout->addWidget(m_warnings);
}

QLabel* JointChainView::addPart(const QString& title, const QString& name) {
    auto* heading = new QLabel(title);
    heading->setObjectName(name + QStringLiteral("Title"));
    // Set apart by weight, in the text colour: a palette(mid) grey was too faint to read.
    QFont weight = heading->font();
    weight.setWeight(QFont::DemiBold);
    heading->setFont(weight);
    heading->setContentsMargins(0, 4, 0, 0);
    auto* value = new QLabel;
    value->setObjectName(name);
    value->setFont(monoFont(font()));
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout()->addWidget(heading);
    layout()->addWidget(value);
    return value;
}

void JointChainView::showChain(const core::Character& character, const core::JointChain& chain,
                               double twistDegrees, const glm::dvec3& axis, bool withDualQuaternion,
                               const QString& note) {
    m_text = QString::fromStdString(core::formatJointChain(character, chain, withDualQuaternion));
    m_copy->setEnabled(true);
    m_twist->setText(
        tr("Twist %1° about %2")
            .arg(twistDegrees, 0, 'f', 2)
            .arg(glm::length(axis) > 0.0 ? vecText(axis, 3) : tr("no axis (zero-length bones)")));
    m_note->setText(note);
    m_note->setVisible(!note.isEmpty());
    QStringList warnings;
    for (const std::string& w : chain.warnings)
        warnings << QStringLiteral("⚠ ") + QString::fromStdString(w);
    m_warnings->setText(warnings.join(QLatin1Char('\n')));
    m_warnings->setVisible(!warnings.isEmpty());

    findChild<QLabel*>(QStringLiteral("localTrsTitle"))
        ->setText(chain.localFromClip ? tr("Local TRS (from the clip)")
                                      : tr("Local TRS (bind pose)"));
    m_local->setText(localText(chain.local));
    m_parentWorld->setText(matrixText(chain.parentWorld));
    m_world->setText(matrixText(chain.world));
    m_inverseBind->setText(matrixText(chain.inverseBind));
    m_skinning->setText(matrixText(chain.skinning));
    m_determinant->setText(chain.mirrored
                               ? tr("%1  (negative: mirrored)").arg(chain.determinant, 0, 'f', 6)
                               : QString::number(chain.determinant, 'f', 6));
    m_determinant->setStyleSheet(
        chain.mirrored ? QStringLiteral("color: #b00020; font-weight: bold") : QString());
    m_worldScale->setText(vecText(chain.worldScale, 6));
    m_worldScale->setStyleSheet(chain.scaled || chain.sheared
                                    ? QStringLiteral("color: #9a5b00; font-weight: bold")
                                    : QString());
    m_dualQuaternion->setText(
        tr("real %1\ndual %2").arg(quatText(chain.dualReal), quatText(chain.dualDual)));
    m_dualQuaternion->setVisible(withDualQuaternion);
    findChild<QLabel*>(QStringLiteral("dualQuaternionTitle"))->setVisible(withDualQuaternion);
}

void JointChainView::clear() {
    m_text.clear();
    m_copy->setEnabled(false);
    m_twist->setText(QStringLiteral("–"));
    m_note->hide();
    m_warnings->hide();
    for (QLabel* label : {m_local, m_parentWorld, m_world, m_inverseBind, m_skinning, m_determinant,
                          m_worldScale, m_dualQuaternion})
        label->setText(QStringLiteral("–"));
    m_dualQuaternion->hide();
    findChild<QLabel*>(QStringLiteral("dualQuaternionTitle"))->hide();
}

QString JointChainView::partText(const QString& name) const {
    const auto* label = findChild<QLabel*>(name);
    return label ? label->text() : QString();
}

bool JointChainView::isPartShown(const QString& name) const {
    const auto* label = findChild<QLabel*>(name);
    return label && label->isVisibleTo(this);
}

}  // namespace ui::internal
