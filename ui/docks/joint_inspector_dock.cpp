#include "ui/docks/joint_inspector_dock.h"

#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>
#include <glm/gtc/quaternion.hpp>

#include "core/analysis/joint_chain.h"
#include "core/analysis/twist.h"
#include "core/quaternion.h"
#include "ui/internal/format.h"
#include "ui/internal/joint_chain_view.h"
#include "ui/internal/pose_editor.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr int kDecimals = 3;  // millimetres; keeps a value on one line in a narrow dock

// A bold section title spanning the form.
void addSection(QFormLayout* form, const QString& title) {
    auto* label = new QLabel(title);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    label->setContentsMargins(0, 6, 0, 0);
    form->addRow(label);
}

}  // namespace

JointInspectorDock::JointInspectorDock(QWidget* parent)
    : QDockWidget(tr("Joint Inspector"), parent),
      m_title(new QLabel),
      m_chain(new internal::JointChainView),
      m_poseEditor(new internal::PoseEditor) {
    setObjectName(QStringLiteral("jointInspectorDock"));
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    m_title->setObjectName(QStringLiteral("title"));
    m_title->setWordWrap(true);
    m_title->setTextFormat(Qt::RichText);
    layout->addWidget(m_title);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->setLabelAlignment(Qt::AlignRight);
    form->setVerticalSpacing(3);
    layout->addLayout(form);
    addSection(form, tr("Pose by hand"));
    form->addRow(m_poseEditor);
    addSection(form, tr("Hierarchy"));
    m_parent = addField(form, tr("Parent"), QStringLiteral("parent"));
    m_parent->setTextInteractionFlags(Qt::TextBrowserInteraction);
    connect(m_parent, &QLabel::linkActivated, this, [this](const QString& link) {
        if (m_session) m_session->setSelectedJoint(link.toInt());
    });
    m_children = addField(form, tr("Children"), QStringLiteral("children"));
    m_children->setWordWrap(true);
    m_children->setTextFormat(Qt::RichText);
    m_children->setTextInteractionFlags(Qt::TextBrowserInteraction);
    connect(m_children, &QLabel::linkActivated, this, [this](const QString& link) {
        if (m_session) m_session->setSelectedJoint(link.toInt());
    });

    addSection(form, tr("World, current time"));
    m_worldPosition = addField(form, tr("Position"), QStringLiteral("worldPosition"));
    m_worldQuat = addField(form, tr("Rotation"), QStringLiteral("worldQuaternion"));
    m_worldEuler = addField(form, tr("Euler XYZ"), QStringLiteral("worldEuler"));
    m_fromBind = addField(form, tr("From bind"), QStringLiteral("fromBind"));

    addSection(form, tr("Relative to parent"));
    m_localPosition = addField(form, tr("Translation"), QStringLiteral("localPosition"));
    m_localQuat = addField(form, tr("Rotation"), QStringLiteral("localQuaternion"));
    m_localEuler = addField(form, tr("Euler XYZ"), QStringLiteral("localEuler"));

    addSection(form, tr("Skin weights"));
    m_vertexCount = addField(form, tr("Vertices"), QStringLiteral("vertexCount"));
    m_maxWeight = addField(form, tr("Largest weight"), QStringLiteral("maxWeight"));
    m_chain->setObjectName(QStringLiteral("jointChain"));
    layout->addWidget(m_chain);
    layout->addStretch(1);

    auto* scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    setWidget(scroll);
    clearFields(tr("No character loaded."));
}

QLabel* JointInspectorDock::addField(QFormLayout* form, const QString& label, const QString& name) {
    auto* value = new QLabel;
    value->setObjectName(name);
    QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    mono.setPointSizeF(mono.pointSizeF() * 0.92);  // a quaternion fits a narrow dock on one line
    value->setFont(mono);
    value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(label, value);
    if (label == tr("Rotation"))
        value->setToolTip(tr("Unit quaternion, x y z w (the files' order)"));
    if (label == tr("Euler XYZ"))
        value->setToolTip(tr("Degrees about X, then Y, then Z (glm::eulerAngles)"));
    return value;
}

void JointInspectorDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    m_poseEditor->setSession(session);
    if (m_session) {
        connect(m_session, &Session::characterChanged, this,
                &JointInspectorDock::onCharacterChanged);
        connect(m_session, &Session::selectedJointChanged, this, &JointInspectorDock::refresh);
        connect(m_session, &Session::poseChanged, this, &JointInspectorDock::refresh);
        // The dual quaternion block comes with the method (the pose does not change).
        connect(m_session, &Session::backendNameChanged, this, &JointInspectorDock::refresh);
    }
    onCharacterChanged();
}

QString JointInspectorDock::fieldText(const QString& field) const {
    if (field == QLatin1String("title")) return m_title->text();
    const auto* label = widget()->findChild<QLabel*>(field);
    return label ? label->text() : QString();
}

void JointInspectorDock::onCharacterChanged() {
    m_stats.clear();
    m_boneAxes.clear();
    if (m_session && m_session->document()->character()) {
        const core::Character& c = *m_session->document()->character();
        m_stats = core::jointWeightStats(c.mesh, c.skeleton.jointCount());
        m_boneAxes = core::boneAxes(c);
    }
    refresh();
}

void JointInspectorDock::refresh() {
    if (!m_session || !m_session->document()->character())
        return clearFields(tr("No character loaded."));
    const int joint = m_session->selectedJoint();
    if (joint < 0)
        return clearFields(tr("Select a joint in the skeleton tree or click one in the viewport."));
    showJoint(joint);
}

void JointInspectorDock::clearFields(const QString& why) {
    m_title->setText(why);
    for (QLabel* label :
         {m_parent, m_children, m_worldPosition, m_worldQuat, m_worldEuler, m_fromBind,
          m_localPosition, m_localQuat, m_localEuler, m_vertexCount, m_maxWeight})
        label->setText(QStringLiteral("–"));
    m_chain->clear();
}

void JointInspectorDock::showJoint(int joint) {
    const core::Character& c = *m_session->document()->character();
    const core::Skeleton& s = c.skeleton;
    const core::Pose& pose = m_session->pose();
    const auto j = static_cast<size_t>(joint);
    const core::KeyInterval key = m_session->keyInterval();
    m_title->setText(tr("<b>%1</b> &nbsp;#%2 &nbsp;<span style='color:gray'>at %3 s, key %4</span>")
                         .arg(jointName(s, joint).toHtmlEscaped())
                         .arg(joint)
                         .arg(m_session->time(), 0, 'f', 3)
                         .arg(key.current));
    const int parent = s.parent(joint);
    m_parent->setText(parent < 0 ? tr("none (root)")
                                 : QStringLiteral("<a href=\"%1\">%2</a> #%1")
                                       .arg(parent)
                                       .arg(jointName(s, parent).toHtmlEscaped()));
    m_children->setText(childList(s, joint, true));

    const glm::vec3 p = pose.positions[j];
    const glm::quat q = pose.orientations[j];
    m_worldPosition->setText(formatVec(p, kDecimals) + QStringLiteral(" m"));
    m_worldQuat->setText(formatQuat(q, kDecimals));
    m_worldEuler->setText(formatEulerDegrees(q));
    const glm::quat fromBind = q * glm::conjugate(c.bindPose.orientations[j]);
    m_fromBind->setText(tr("%1° turned, %2 m moved")
                            .arg(rotationAngleDegrees(fromBind), 0, 'f', 1)
                            .arg(glm::length(p - c.bindPose.positions[j]), 0, 'f', kDecimals));

    glm::vec3 localP = p;
    glm::quat localQ = q;
    if (parent >= 0) {
        const glm::quat parentInverse =
            glm::conjugate(pose.orientations[static_cast<size_t>(parent)]);
        localP =
            core::applyRotation(parentInverse, p - pose.positions[static_cast<size_t>(parent)]);
        localQ = parentInverse * q;
    }
    m_localPosition->setText(formatVec(localP, kDecimals) + QStringLiteral(" m"));
    m_localQuat->setText(formatQuat(localQ, kDecimals));
    m_localEuler->setText(formatEulerDegrees(localQ));

    const core::JointWeightStats stats = j < m_stats.size() ? m_stats[j] : core::JointWeightStats{};
    m_vertexCount->setText(
        tr("%1 of %2 influenced").arg(stats.vertexCount).arg(c.mesh.vertexCount()));
    m_maxWeight->setText(stats.vertexCount > 0 ? QString::number(stats.maxWeight, 'f', 4)
                                               : tr("none"));
    showChain(joint);
}

void JointInspectorDock::showChain(int joint) {
    const core::Character& c = *m_session->document()->character();
    const core::Animation* clip =
        m_session->isPoseOnBind() ? nullptr : m_session->currentAnimation();
    const core::SampleOptions options{m_session->isLooping(), m_session->interpolation(),
                                      m_session->interpolationSpace()};
    const core::JointChain chain = core::jointChain(c, clip, m_session->time(), options, joint);
    const core::BackendInfo* backend =
        m_session->backends().find(m_session->backendName().toStdString());
    const bool dualQuaternion =
        backend && backend->method() == core::SkinningMethod::DualQuaternion;
    // The twist is of the pose shown (blend included); the chain is of the current clip.
    const double twist = core::twistDegrees(c, m_boneAxes, m_session->pose(), joint);
    QString note;
    if (m_session->hasPoseEdits())
        note = !clip ? tr("The matrices are of the bind pose, without the hand rotations.")
                     : tr("The matrices are of clip '%1', without the hand rotations.")
                           .arg(QString::fromStdString(clip->name()));
    else if (clip && m_session->blendClip() >= 0 && m_session->blendWeight() > 0.0)
        note = tr("The matrices are of clip '%1' alone; the viewport blends in a second clip.")
                   .arg(QString::fromStdString(clip->name()));
    else if (!clip)
        note = tr("No clip: the bind pose.");
    m_chain->showChain(c, chain, twist, m_boneAxes[static_cast<size_t>(joint)], dualQuaternion,
                       note);
}

}  // namespace ui
