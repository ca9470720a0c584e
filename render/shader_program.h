#pragma once
// render::ShaderProgram: a linked GLSL program built from shaders/ files plus #define
// variants (conventions item 9), move-only RAII around QOpenGLShaderProgram.
//
// Sources carry no #version line: build() prepends "#version 330 core" (ProgramDesc::version;
// 430 for compute shaders), one "#define" line per entry of ProgramDesc::defines and
// "#line 1", so compiler messages keep the file's own line numbers. Failure returns false with an
// error naming the file, the variant and the driver's log; the previously linked program (if any)
// is kept, so a hot reload that does not compile leaves the last good shader running.

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringList>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <span>

class QOpenGLShaderProgram;

namespace render {

struct ShaderSource {
    QString name;     // for messages, e.g. "shaders/skinner.vert"
    QByteArray text;  // GLSL without #version
};

struct ProgramDesc {
    ShaderSource vertex;
    ShaderSource fragment;
    std::optional<ShaderSource> geometry;
    // A compute program: only this stage is compiled (vertex / fragment are ignored). Needs
    // an OpenGL 4.3 context and version >= 430.
    std::optional<ShaderSource> compute;
    int version = 330;                   // the #version line, always "core"
    QStringList defines;                 // "MODE_WEIGHTS", "MAX_JOINTS 64", ...
    QList<QByteArray> feedbackVaryings;  // captured interleaved when non-empty
};

// Reads shader `file` ("skinner.vert") from the resources compiled into the binary
// (":/shaders/skinner.vert"). Debug builds read $SKINSPECT_SHADER_DIR/<file> instead when
// that variable is set (hot reload from the source tree). False with an error naming the
// file when it does not exist.
bool loadShaderFile(const QString& file, ShaderSource& out, QString* error);

// The text actually compiled for `source` with `defines` (exposed for tests and logs).
QByteArray composeShaderText(const ShaderSource& source, const QStringList& defines,
                             int version = 330);

class ShaderProgram {
public:
    ShaderProgram();
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ShaderProgram(ShaderProgram&&) noexcept;
    ShaderProgram& operator=(ShaderProgram&&) noexcept;

    // Compiles and links (context current). On failure returns false, sets *error (when
    // non-null) to "<file> [defines]: compile failed:\n<log>" or "...: link failed:\n<log>",
    // and keeps the program linked before, if any.
    bool build(const ProgramDesc& desc, QString* error);
    void release();
    bool isLinked() const { return m_program != nullptr; }
    unsigned programId() const;

    void bind() const;
    // Uniform setters by name (a missing uniform, optimised out, is silently ignored).
    void setUniform(const char* name, int value) const;
    void setUniform(const char* name, float value) const;
    void setUniform(const char* name, const glm::vec2& value) const;
    void setUniform(const char* name, const glm::vec3& value) const;
    void setUniform(const char* name, const glm::vec4& value) const;
    void setUniform(const char* name, const glm::mat4& value) const;
    // A vec3[] uniform from its first element on; nothing when the program has no `name`.
    void setUniform(const char* name, std::span<const glm::vec3> values) const;
    // Binds uniform block `block` to binding point `binding` (GLSL 330 has no
    // layout(binding)). Returns false when the program has no such block.
    bool bindUniformBlock(const char* block, unsigned binding) const;
    // Location of uniform `name`, -1 when it does not exist (for per-frame setters that
    // should not look names up every call).
    int uniformLocation(const char* name) const;

private:
    std::unique_ptr<QOpenGLShaderProgram> m_program;
};

}  // namespace render
