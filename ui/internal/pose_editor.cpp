#include "ui/internal/pose_editor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "ui/session.h"

namespace ui::internal {

namespace {

constexpr double kLimitDegrees = 180.0;
constexpr int kSliderStepsPerDegree = 2;  // half-degree slider steps

const char* const kAxisNames[3] = {"X", "Y", "Z"};

}  // namespace

PoseEditor::PoseEditor(QWidget* parent)
    : QWidget(parent),
      m_resetJoint(new QPushButton(tr("Reset Joint"))),
      m_resetAll(new QPushButton(tr("Reset All"))),
      m_onBind(new QCheckBox(tr("Pose the bind pose (ignore the clip)"))),
      m_summary(new QLabel) {
    setObjectName(QStringLiteral("poseEditor"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(3);
    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(2);
    for (int axis = 0; axis < 3; ++axis) addAxisRow(grid, axis);
    layout->addLayout(grid);

    auto* buttons = new QHBoxLayout;
    m_resetJoint->setObjectName(QStringLiteral("resetJoint"));
    m_resetJoint->setToolTip(tr("Back to the clip's rotation for this joint"));
    m_resetAll->setObjectName(QStringLiteral("resetAll"));
    m_resetAll->setToolTip(tr("Remove the hand rotations of every joint"));
    buttons->addWidget(m_resetJoint);
    buttons->addWidget(m_resetAll);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    m_onBind->setObjectName(QStringLiteral("poseOnBind"));
    m_onBind->setToolTip(
        tr("Apply the hand rotations to the bind pose instead of the clip's "
           "pose at the current time"));
    layout->addWidget(m_onBind);
    m_summary->setObjectName(QStringLiteral("poseSummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);

    connect(m_resetJoint, &QPushButton::clicked, this, [this] {
        if (m_session) m_session->resetJointEdit(m_session->selectedJoint());
    });
    connect(m_resetAll, &QPushButton::clicked, this, [this] {
        if (m_session) m_session->resetAllEdits();
    });
    connect(m_onBind, &QCheckBox::toggled, this, [this](bool on) {
        if (m_session && !m_refreshing) m_session->setPoseOnBind(on);
    });
    refresh();
}

void PoseEditor::addAxisRow(QGridLayout* grid, int axis) {
    const auto a = static_cast<size_t>(axis);
    auto* label = new QLabel(tr("Rotate %1").arg(QLatin1String(kAxisNames[a])));
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setObjectName(QStringLiteral("poseSlider%1").arg(QLatin1String(kAxisNames[a])));
    slider->setRange(static_cast<int>(-kLimitDegrees) * kSliderStepsPerDegree,
                     static_cast<int>(kLimitDegrees) * kSliderStepsPerDegree);
    slider->setToolTip(tr("Degrees about the joint's own %1 axis").arg(kAxisNames[a]));
    auto* box = new QDoubleSpinBox;
    box->setObjectName(QStringLiteral("poseAngle%1").arg(QLatin1String(kAxisNames[a])));
    box->setRange(-kLimitDegrees, kLimitDegrees);
    box->setDecimals(1);
    box->setSingleStep(5.0);
    box->setWrapping(true);
    box->setSuffix(QStringLiteral("°"));
    box->setKeyboardTracking(false);  // typing "25" sets 25, not 2 then 25
    box->setAccelerated(true);
    box->setToolTip(slider->toolTip());
    grid->addWidget(label, axis, 0);
    grid->addWidget(slider, axis, 1);
    grid->addWidget(box, axis, 2);
    grid->setColumnStretch(1, 1);
    m_sliders[a] = slider;
    m_boxes[a] = box;
    connect(slider, &QSlider::valueChanged, this, [this, axis](int value) {
        writeAngle(axis, static_cast<double>(value) / kSliderStepsPerDegree);
    });
    connect(box, &QDoubleSpinBox::valueChanged, this,
            [this, axis](double value) { writeAngle(axis, value); });
}

void PoseEditor::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) disconnect(m_session, nullptr, this, nullptr);
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::characterChanged, this, &PoseEditor::refresh);
        connect(m_session, &Session::selectedJointChanged, this, &PoseEditor::refresh);
        connect(m_session, &Session::poseEditsChanged, this, &PoseEditor::refresh);
        connect(m_session, &Session::poseOnBindChanged, this, &PoseEditor::refresh);
    }
    refresh();
}

void PoseEditor::writeAngle(int axis, double degrees) {
    if (m_refreshing || !m_session) return;
    const int joint = m_session->selectedJoint();
    if (joint < 0) return;
    glm::vec3 edit = m_session->jointEdit(joint);
    edit[axis] = static_cast<float>(degrees);
    m_session->setJointEdit(joint, edit);  // poseEditsChanged: refresh() moves the other control
}

QString PoseEditor::summaryText() const {
    return m_summary->text();
}

void PoseEditor::refresh() {
    m_refreshing = true;
    const bool hasCharacter = m_session && m_session->document()->character();
    const int joint = hasCharacter ? m_session->selectedJoint() : -1;
    const glm::vec3 edit = hasCharacter ? m_session->jointEdit(joint) : glm::vec3(0.0f);
    for (size_t a = 0; a < 3; ++a) {
        m_sliders[a]->setEnabled(joint >= 0);
        m_boxes[a]->setEnabled(joint >= 0);
        m_sliders[a]->setValue(
            static_cast<int>(std::lround(edit[static_cast<int>(a)] * kSliderStepsPerDegree)));
        m_boxes[a]->setValue(edit[static_cast<int>(a)]);
    }
    const int edited = hasCharacter ? m_session->editedJointCount() : 0;
    m_resetJoint->setEnabled(joint >= 0 && edit != glm::vec3(0.0f));
    m_resetAll->setEnabled(edited > 0);
    m_onBind->setEnabled(hasCharacter);
    m_onBind->setChecked(hasCharacter && m_session->isPoseOnBind());
    if (!hasCharacter)
        m_summary->setText(QString());
    else if (edited == 0)
        m_summary->setText(
            tr("No joint rotated by hand. Ctrl + drag in the viewport turns the "
               "selected joint about the view axis."));
    else
        m_summary->setText((edited == 1 ? tr("1 joint rotated by hand")
                                        : tr("%1 joints rotated by hand").arg(edited)) +
                           tr("; File ▸ Export Pose saves the pose."));
    m_refreshing = false;
}

}  // namespace ui::internal
