#include "ui/internal/format.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>
#include <cmath>

namespace ui {

namespace {

constexpr int kChildrenListed = 4;

QString number(float x, int decimals) {
    // Avoid "-0.0000": a negative zero reads as a sign error.
    if (std::abs(x) < 0.5f * std::pow(10.0f, static_cast<float>(-decimals))) x = 0.0f;
    return QString::number(static_cast<double>(x), 'f', decimals);
}

QString tr(const char* text) {
    return QCoreApplication::translate("ui::format", text);
}

}  // namespace

QString countOf(int n, const QString& singular, const QString& plural) {
    return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? singular : plural);
}

QString formatNumber(float x, int decimals) {
    return number(x, decimals);
}

QString formatVec(const glm::vec3& v, int decimals) {
    return QStringLiteral("(%1, %2, %3)")
        .arg(number(v.x, decimals), number(v.y, decimals), number(v.z, decimals));
}

QString formatQuat(const glm::quat& q, int decimals) {
    return QStringLiteral("(%1, %2, %3, %4)")
        .arg(number(q.x, decimals), number(q.y, decimals), number(q.z, decimals),
             number(q.w, decimals));
}

QString formatEulerDegrees(const glm::quat& q) {
    const glm::vec3 e = glm::degrees(glm::eulerAngles(q));
    return QStringLiteral("(%1°, %2°, %3°)").arg(number(e.x, 1), number(e.y, 1), number(e.z, 1));
}

double rotationAngleDegrees(const glm::quat& q) {
    const double w = std::clamp(std::abs(static_cast<double>(q.w)), 0.0, 1.0);
    return 2.0 * std::acos(w) * 180.0 / 3.14159265358979323846;
}

QString jointName(const core::Skeleton& skeleton, int joint) {
    if (joint < 0 || joint >= skeleton.jointCount()) return tr("joint %1").arg(joint);
    return QString::fromStdString(skeleton.name(joint));
}

QString childList(const core::Skeleton& skeleton, int joint, bool links) {
    const std::span<const int> children = skeleton.children(joint);
    if (children.empty()) return tr("none");
    QStringList names;
    for (size_t i = 0; i < children.size() && i < kChildrenListed; ++i) {
        const QString name = jointName(skeleton, children[i]);
        names << (links ? QStringLiteral("<a href=\"%2\">%1</a> #%2")
                              .arg(name.toHtmlEscaped())
                              .arg(children[i])
                        : QStringLiteral("%1 #%2").arg(name).arg(children[i]));
    }
    QString text = names.join(QStringLiteral(", "));
    if (children.size() > kChildrenListed)
        text += tr(" and %1 more").arg(children.size() - kChildrenListed);
    return text;
}

}  // namespace ui
