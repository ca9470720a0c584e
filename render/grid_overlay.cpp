#include "render/grid_overlay.h"

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/common.hpp>

#include "render/internal/gl.h"

namespace render {

GridSpacing gridSpacing(float size) {
    const double s = std::isfinite(size) && size > 0.0f ? double(size) : 1.0;
    double major = std::pow(10.0, std::floor(std::log10(s)));
    // log10 of an exact power of ten can land a hair below it: 10 m must give 10 m lines.
    if (major * 10.0 <= s) major *= 10.0;
    if (major > s) major /= 10.0;
    GridSpacing out;
    out.major = static_cast<float>(major);
    out.minor = static_cast<float>(major / 10.0);
    // (The size came as a float: 2 x 0.003 is 6.00000005 cells, which is 6.)
    out.halfExtent = static_cast<float>(major * std::ceil(2.0 * s / major - 1e-5));
    return out;
}

bool GridOverlay::create(const GridSpacing& spacing, QString* error) {
    if (!m_program.isLinked()) {
        ProgramDesc desc;
        if (!loadShaderFile(QStringLiteral("grid.vert"), desc.vertex, error) ||
            !loadShaderFile(QStringLiteral("grid.frag"), desc.fragment, error) ||
            !m_program.build(desc, error))
            return false;
    }
    if (isCreated() && spacing == m_spacing) return true;
    m_spacing = spacing;
    // The lines cover the fade disc wherever its centre lies within half a major cell of
    // the grid origin (draw() snaps the origin to whole major cells), with a cell to spare.
    const int half =
        static_cast<int>(std::lround((spacing.halfExtent + spacing.major) / spacing.minor));
    const float reach = static_cast<float>(half) * spacing.minor;
    const int perMajor = static_cast<int>(std::lround(spacing.major / spacing.minor));
    std::vector<Vertex> vertices;
    vertices.reserve(static_cast<size_t>(2 * half + 1) * 4);
    for (int i = -half; i <= half; ++i) {
        const float c = static_cast<float>(i) * spacing.minor;
        const float major = i % perMajor == 0 ? 1.0f : 0.0f;
        vertices.push_back({{-reach, c}, 0.0f, major});
        vertices.push_back({{reach, c}, 0.0f, major});
        vertices.push_back({{c, -reach}, 1.0f, major});
        vertices.push_back({{c, reach}, 1.0f, major});
    }
    m_vertexCount = static_cast<int>(vertices.size());
    m_buffer.create(GL_ARRAY_BUFFER);
    m_buffer.allocate(vertices.data(), vertices.size() * sizeof(Vertex), GL_STATIC_DRAW);
    m_vao.create();
    m_vao.bind();
    m_buffer.bind();
    VertexArray::floatAttribute(0, 2, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, local));
    VertexArray::floatAttribute(1, 1, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, along));
    VertexArray::floatAttribute(2, 1, GL_FLOAT, sizeof(Vertex), offsetof(Vertex, major));
    VertexArray::unbind();
    internal::checkGlError("render::GridOverlay::create()");
    return true;
}

void GridOverlay::release() {
    m_vao.release();
    m_buffer.release();
    m_program.release();
    m_vertexCount = 0;
}

void GridOverlay::draw(const glm::mat4& viewProj, const glm::vec3& eye, const glm::vec2& centre,
                       float pixelsPerUnit) const {
    auto* f = internal::gl();
    if (!f || !isCreated()) return;
    const glm::vec2 origin = glm::round(centre / m_spacing.major) * m_spacing.major;
    m_program.bind();
    m_program.setUniform("u_viewProj", viewProj);
    m_program.setUniform("u_origin", origin);
    m_program.setUniform("u_minor", m_spacing.minor);
    m_program.setUniform("u_eye", eye);
    m_program.setUniform("u_fadeCentre", centre);
    m_program.setUniform("u_fadeRadius", m_spacing.halfExtent);
    m_program.setUniform("u_pixelsPerUnit", pixelsPerUnit);
    f->glEnable(GL_BLEND);
    // Colour blends, destination alpha stays opaque (see GhostWireframe::draw()).
    f->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    f->glDepthMask(GL_FALSE);  // a floor must not hide the feet that sink into it
    m_vao.bind();
    f->glDrawArrays(GL_LINES, 0, m_vertexCount);
    VertexArray::unbind();
    f->glDepthMask(GL_TRUE);
    f->glDisable(GL_BLEND);
    internal::checkGlError("render::GridOverlay::draw()");
}

}  // namespace render
