#include "render/shader_program.h"

#include <QFile>
#include <QOpenGLShaderProgram>
#include <QRegularExpression>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "render/internal/gl.h"

namespace render {
namespace {

QString variantLabel(const ShaderSource& source, const QStringList& defines) {
    return defines.isEmpty() ? source.name
                             : source.name + QStringLiteral(" [") + defines.join(", ") + ']';
}

// Adds one stage; on failure fills *error with the file, variant and compiler log.
bool addStage(QOpenGLShaderProgram& program, QOpenGLShader::ShaderType type,
              const ShaderSource& source, const QStringList& defines, int version, QString* error) {
    if (program.addShaderFromSourceCode(type, composeShaderText(source, defines, version)))
        return true;
    if (error) {
        // Mesa writes "0:12(3): error ...", NVIDIA "0(12) : error ...": name the file instead
        // of source string 0 so the message points at shaders/<file>:<line>.
        QString log = program.log().trimmed();
        static const QRegularExpression stringZero(QStringLiteral("^0[:(](\\d+)\\)?"),
                                                   QRegularExpression::MultilineOption);
        log.replace(stringZero, source.name + QStringLiteral(":\\1"));
        *error = variantLabel(source, defines) + QStringLiteral(": compile failed:\n") + log;
    }
    return false;
}

}  // namespace

bool loadShaderFile(const QString& file, ShaderSource& out, QString* error) {
    QString path = QStringLiteral(":/shaders/") + file;
#ifndef NDEBUG
    const QByteArray dir = qgetenv("SKINSPECT_SHADER_DIR");
    if (!dir.isEmpty()) path = QString::fromLocal8Bit(dir) + '/' + file;
#endif
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (error) *error = QStringLiteral("shaders/%1: cannot read %2").arg(file, path);
        return false;
    }
    out.name = QStringLiteral("shaders/") + file;
    out.text = f.readAll();
    return true;
}

QByteArray composeShaderText(const ShaderSource& source, const QStringList& defines, int version) {
    QByteArray text = "#version " + QByteArray::number(version) + " core\n";
    for (const QString& d : defines) text += "#define " + d.toUtf8() + '\n';
    text += "#line 1\n";  // messages then use the file's own line numbers
    return text + source.text;
}

ShaderProgram::ShaderProgram() = default;
ShaderProgram::~ShaderProgram() = default;
ShaderProgram::ShaderProgram(ShaderProgram&&) noexcept = default;
ShaderProgram& ShaderProgram::operator=(ShaderProgram&&) noexcept = default;

bool ShaderProgram::build(const ProgramDesc& desc, QString* error) {
    if (!internal::hasCurrentContext()) {
        if (error) *error = desc.vertex.name + QStringLiteral(": no current OpenGL 3.3 context");
        return false;
    }
    auto program = std::make_unique<QOpenGLShaderProgram>();
    const int version = desc.version;
    if (desc.compute) {
        if (!addStage(*program, QOpenGLShader::Compute, *desc.compute, desc.defines, version,
                      error))
            return false;
    } else {
        if (!addStage(*program, QOpenGLShader::Vertex, desc.vertex, desc.defines, version, error))
            return false;
        if (desc.geometry && !addStage(*program, QOpenGLShader::Geometry, *desc.geometry,
                                       desc.defines, version, error))
            return false;
        if (!addStage(*program, QOpenGLShader::Fragment, desc.fragment, desc.defines, version,
                      error))
            return false;
    }
    if (!desc.feedbackVaryings.isEmpty()) {
        // Must be declared before linking; the program object exists once a stage is added.
        std::vector<const char*> names;
        for (const QByteArray& v : desc.feedbackVaryings) names.push_back(v.constData());
        internal::gl()->glTransformFeedbackVaryings(program->programId(),
                                                    static_cast<GLsizei>(names.size()),
                                                    names.data(), GL_INTERLEAVED_ATTRIBS);
    }
    if (!program->link()) {
        if (error)
            *error = (desc.compute
                          ? variantLabel(*desc.compute, desc.defines)
                          : variantLabel(desc.vertex, desc.defines) + " + " + desc.fragment.name) +
                     QStringLiteral(": link failed:\n") + program->log().trimmed();
        return false;
    }
    m_program = std::move(program);
    return true;
}

void ShaderProgram::release() {
    m_program.reset();
}

unsigned ShaderProgram::programId() const {
    return m_program ? m_program->programId() : 0;
}

void ShaderProgram::bind() const {
    if (m_program) m_program->bind();
}

void ShaderProgram::setUniform(const char* name, int value) const {
    m_program->setUniformValue(name, value);
}
void ShaderProgram::setUniform(const char* name, float value) const {
    m_program->setUniformValue(name, value);
}
void ShaderProgram::setUniform(const char* name, const glm::vec2& v) const {
    m_program->setUniformValue(name, v.x, v.y);
}
void ShaderProgram::setUniform(const char* name, const glm::vec3& v) const {
    m_program->setUniformValue(name, v.x, v.y, v.z);
}
void ShaderProgram::setUniform(const char* name, const glm::vec4& v) const {
    m_program->setUniformValue(name, v.x, v.y, v.z, v.w);
}
void ShaderProgram::setUniform(const char* name, std::span<const glm::vec3> values) const {
    const int location = m_program->uniformLocation(name);
    if (location >= 0 && !values.empty())
        internal::gl()->glUniform3fv(location, static_cast<GLsizei>(values.size()),
                                     glm::value_ptr(values.front()));
}
void ShaderProgram::setUniform(const char* name, const glm::mat4& m) const {
    const int location = m_program->uniformLocation(name);
    if (location >= 0) internal::gl()->glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(m));
}

int ShaderProgram::uniformLocation(const char* name) const {
    return m_program ? m_program->uniformLocation(name) : -1;
}

bool ShaderProgram::bindUniformBlock(const char* block, unsigned binding) const {
    auto* f = internal::gl();
    const GLuint index = f->glGetUniformBlockIndex(m_program->programId(), block);
    if (index == GL_INVALID_INDEX) return false;
    f->glUniformBlockBinding(m_program->programId(), index, binding);
    return true;
}

}  // namespace render
