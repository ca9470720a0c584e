#pragma once
// render::JointLabels: joint names painted with QPainter beside their projected joints,
// readable over any background: a small font, light text with a dark halo; the selected
// joint's name last, bold, in the skeleton's highlight colour. Each name is rendered once
// into a cached image (QPainter's OpenGL engine then draws one texture per name each frame,
// not glyph outlines). Joints behind the camera are skipped (the painter clips what falls off the
// target); where names overlap the later one wins. No OpenGL of its own: it paints on a
// QOpenGLWidget's painter as on a QImage's.

#include <QColor>
#include <QFont>
#include <QImage>
#include <QString>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

class QPainter;

namespace render {

class JointLabels {
public:
    JointLabels();

    // One name per joint; an empty one shows as "#index". Drops the cached images.
    void setNames(std::vector<QString> names);
    int count() const { return static_cast<int>(m_names.size()); }
    // The font names are drawn in (default: 11 pixels); drops the cached images.
    void setFont(const QFont& font);

    // Paints the name of each joint whose position is given: `positions` in the painter's
    // coordinates (x right, y down) with z the depth in [0, 1], as OrbitCamera::project()
    // gives it divided by the device pixel ratio (a z outside [0, 1]: behind the eye, skipped);
    // at most count() are used. selected: a joint index or -1. dpr: the painter's device's
    // pixel ratio (the cached images are made at it).
    void paint(QPainter& painter, std::span<const glm::vec3> positions, int selected, qreal dpr);

    // The image name `joint` is drawn with (for tests); null for an index out of range.
    QImage label(int joint, bool selected, qreal dpr);

private:
    struct Cached {
        QImage normal;
        QImage bold;
    };
    QImage render(const QString& text, bool selected, qreal dpr) const;

    std::vector<QString> m_names;
    std::vector<Cached> m_cache;
    QFont m_font;
    qreal m_dpr = 0.0;  // the cache's
};

}  // namespace render
