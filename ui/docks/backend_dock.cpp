#include "ui/docks/backend_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFontDatabase>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QRegularExpression>
#include <QStandardItemModel>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "render/render_options.h"
#include "ui/internal/sized_widget.h"
#include "ui/session.h"

namespace ui {

namespace {

constexpr int kStatsRefreshMs = 250;  // readable numbers, not a flicker at 500 fps
constexpr int kNameRole = Qt::UserRole + 1;

QString ms(double value) {
    if (value <= 0.0) return QStringLiteral("–");
    return QStringLiteral("%1 ms").arg(value, 0, 'f', value < 1.0 ? 3 : (value < 10.0 ? 2 : 1));
}

// "llvmpipe (LLVM 15.0.6, 256 bits) (OpenGL 4.5)" -> "llvmpipe (OpenGL 4.5)": the driver's
// details go to the tooltip, so that the header keeps the GL version in view.
QString shortRendererName(const QString& info) {
    static const QRegularExpression detail(QStringLiteral(R"( \((?!OpenGL )[^()]*\))"));
    return QString(info).remove(detail);
}

}  // namespace

BackendDock::BackendDock(QWidget* parent)
    : QDockWidget(tr("Backend"), parent),
      m_backends(new QComboBox),
      m_vsync(new QCheckBox(tr("Sync to display refresh (vsync)"))),
      m_antialiasing(new QComboBox) {
    setObjectName(QStringLiteral("backendDock"));
    m_backends->setObjectName(QStringLiteral("backendCombo"));
    m_vsync->setObjectName(QStringLiteral("vsyncCheck"));
    m_vsync->setToolTip(
        tr("On: at most one frame per display refresh. Off: frames are drawn as fast "
           "as possible, for measuring"));

    auto* content = new SizedWidget({320, 195});
    auto* layout = new QVBoxLayout(content);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_backends);
    m_notice = new QLabel;
    m_notice->setObjectName(QStringLiteral("backendNotice"));
    m_notice->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // elided to the width
    m_notice->setStyleSheet(QStringLiteral("color: #b35c00;"));
    m_notice->hide();
    layout->addWidget(m_notice);
    layout->addWidget(createStats());
    layout->addWidget(m_vsync);
    m_antialiasing->setObjectName(QStringLiteral("antialiasingCombo"));
    m_antialiasing->setToolTip(
        tr("Multisample antialiasing of the viewport. Every sample costs time on a "
           "software renderer (llvmpipe): automatic turns it off there"));
    for (const auto& [label, samples] :
         {std::pair{tr("Automatic"), int(ViewportState::kAutoAntialiasing)},
          {tr("Off"), 0},
          {tr("2× MSAA"), 2},
          {tr("4× MSAA"), 4},
          {tr("8× MSAA"), 8}})
        m_antialiasing->addItem(label, samples);
    auto* aaRow = new QHBoxLayout;
    aaRow->addWidget(new QLabel(tr("Antialiasing")));
    aaRow->addWidget(m_antialiasing, 1);
    layout->addLayout(aaRow);
    layout->addStretch(1);
    setWidget(content);

    connect(m_backends, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_session && index >= 0)
            m_session->setBackendName(m_backends->itemData(index, kNameRole).toString());
    });
    connect(m_vsync, &QCheckBox::toggled, this, [this](bool on) {
        if (m_session) m_session->viewportState()->setVsync(on);
    });
    connect(m_antialiasing, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_session && index >= 0)
            m_session->viewportState()->setAntialiasing(m_antialiasing->itemData(index).toInt());
    });
    m_statsTimer.setInterval(kStatsRefreshMs);
    connect(&m_statsTimer, &QTimer::timeout, this, &BackendDock::refreshStats);
    m_statsTimer.start();
}

QGroupBox* BackendDock::createStats() {
    m_stats = new QGroupBox(tr("Per frame, while playing"));
    m_stats->setObjectName(QStringLiteral("frameStats"));
    auto* grid = new QGridLayout(m_stats);
    grid->setHorizontalSpacing(8);
    grid->setVerticalSpacing(2);
    m_fps = statLabel(QStringLiteral("fps"));
    m_frame = statLabel(QStringLiteral("frameMs"));
    m_skinning = statLabel(QStringLiteral("skinningMs"));
    m_upload = statLabel(QStringLiteral("uploadMs"));
    m_draw = statLabel(QStringLiteral("drawMs"));
    const std::pair<QString, QLabel*> cells[] = {{tr("fps"), m_fps},
                                                 {tr("Frame"), m_frame},
                                                 {tr("Skinning"), m_skinning},
                                                 {tr("Upload"), m_upload},
                                                 {tr("Draw"), m_draw}};
    for (int i = 0; i < 5; ++i) {
        auto* name = new QLabel(cells[i].first);
        name->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(name, i / 2, (i % 2) * 2);
        grid->addWidget(cells[i].second, i / 2, (i % 2) * 2 + 1);
    }
    m_frame->setToolTip(tr("Time spent in paintGL (CPU), averaged over half a second"));
    m_skinning->setToolTip(
        tr("CPU backends: deforming on the CPU; GPU backends: building the joint block"));
    m_upload->setToolTip(tr("CPU backends: streaming the deformed vertices to the GPU"));
    for (int column : {1, 3}) grid->setColumnStretch(column, 1);
    return m_stats;
}

QLabel* BackendDock::statLabel(const QString& name) {
    auto* label = new QLabel(QStringLiteral("–"));
    label->setObjectName(name);
    label->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return label;
}

void BackendDock::setSession(Session* session) {
    if (m_session == session) return;
    if (m_session) {
        disconnect(m_session, nullptr, this, nullptr);
        disconnect(m_session->viewportState(), nullptr, this, nullptr);
        disconnect(m_session->viewportState(), nullptr, m_vsync, nullptr);
    }
    m_session = session;
    if (m_session) {
        connect(m_session, &Session::backendNameChanged, this, &BackendDock::onBackendChanged);
        connect(m_session, &Session::backendNoticeChanged, this, &BackendDock::onNoticeChanged);
        connect(m_session, &Session::backendRefusalsChanged, this, &BackendDock::onRefusalsChanged);
        connect(m_session->viewportState(), &ViewportState::vsyncChanged, m_vsync,
                &QCheckBox::setChecked);
        connect(m_session->viewportState(), &ViewportState::rendererInfoChanged, this,
                &BackendDock::onRendererChanged);
        m_vsync->setChecked(m_session->viewportState()->vsync());
        connect(m_session->viewportState(), &ViewportState::antialiasingChanged, this,
                &BackendDock::onAntialiasingChanged);
        onAntialiasingChanged(m_session->viewportState()->antialiasing());
    }
    refreshBackends();
    onRendererChanged();
    onNoticeChanged();
}

void BackendDock::onNoticeChanged() {
    const QString notice = m_session ? m_session->backendNotice() : QString();
    // One line, so the dock keeps its layout; the whole text is the tooltip (and goes to the
    // status bar).
    m_notice->setToolTip(notice);
    m_notice->setVisible(!notice.isEmpty());
    elideNotice();
}

void BackendDock::elideNotice() {
    const QString notice = m_notice->toolTip();
    const int width = std::max(80, m_notice->width());
    m_notice->setText(
        m_notice->fontMetrics().elidedText(QStringLiteral("⚠ ") + notice, Qt::ElideRight, width));
}

void BackendDock::resizeEvent(QResizeEvent* event) {
    QDockWidget::resizeEvent(event);
    if (m_notice->isVisible()) elideNotice();
}

void BackendDock::refreshBackends() {
    const QSignalBlocker block(m_backends);
    m_backends->clear();
    if (!m_session) return;
    for (const core::BackendInfo& info : m_session->backends().list()) {
        m_backends->addItem(QString::fromStdString(info.label));
        m_backends->setItemData(m_backends->count() - 1, QString::fromStdString(info.name),
                                kNameRole);
    }
    onRefusalsChanged();
    onBackendChanged();
}

void BackendDock::onRefusalsChanged() {
    auto* model = qobject_cast<QStandardItemModel*>(m_backends->model());
    if (!m_session || !model) return;
    for (int row = 0; row < m_backends->count(); ++row) {
        const QString name = m_backends->itemData(row, kNameRole).toString();
        const core::BackendInfo* info = m_session->backends().find(name.toStdString());
        const QString refusal = m_session->backendRefusal(name);
        // A refused backend stays listed, greyed, with the renderer's reason as its tooltip.
        model->item(row)->setEnabled(refusal.isEmpty());
        model->item(row)->setToolTip(
            refusal.isEmpty()
                ? QStringLiteral("%1: %2").arg(name, QString::fromStdString(info->description))
                : tr("%1 was refused here: %2").arg(name, refusal));
    }
}

void BackendDock::onBackendChanged() {
    if (!m_session) return;
    const int row = m_backends->findData(m_session->backendName(), kNameRole);
    {
        const QSignalBlocker block(m_backends);
        m_backends->setCurrentIndex(row);
    }
    m_backends->setToolTip(row >= 0 ? m_backends->itemData(row, Qt::ToolTipRole).toString()
                                    : QString());
}

void BackendDock::onAntialiasingChanged(int samples) {
    const QSignalBlocker block(m_antialiasing);
    m_antialiasing->setCurrentIndex(std::max(m_antialiasing->findData(samples), 0));
}

void BackendDock::onRendererChanged() {
    // The numbers only mean something with the device they were measured on.
    const QString info = m_session ? m_session->viewportState()->rendererInfo() : QString();
    const QString title = info.isEmpty() ? tr("Per frame, while playing")
                                         : tr("Per frame on %1").arg(shortRendererName(info));
    m_stats->setTitle(fontMetrics().elidedText(title, Qt::ElideRight, 300));
    m_stats->setToolTip(info);
    // Say what "Automatic" means on this renderer.
    const int automatic = render::defaultSamplesFor(info.toStdString());
    m_antialiasing->setItemText(0, info.isEmpty()  ? tr("Automatic")
                                   : automatic > 0 ? tr("Automatic (%1× MSAA)").arg(automatic)
                                                   : tr("Automatic (off)"));
}

void BackendDock::refreshStats() {
    if (!m_session || !isVisible()) return;
    const render::FrameStats& s = m_session->viewportState()->frameStats();
    m_fps->setText(s.fps > 0.0 ? QString::number(s.fps, 'f', 1) : QStringLiteral("–"));
    m_frame->setText(ms(s.frameMs));
    m_skinning->setText(ms(s.skinMs));
    m_upload->setText(ms(s.uploadMs));
    m_draw->setText(ms(s.gpuTimed() ? s.gpuMs : s.drawMs));
    m_draw->setToolTip(s.gpuTimed() ? tr("GPU time of the draw calls (timer queries)")
                                    : tr("CPU time issuing the draw calls (no GPU timer queries)"));
}

}  // namespace ui
