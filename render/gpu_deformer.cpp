#include "render/gpu_deformer.h"

#include "render/internal/gl.h"
#include "render/mesh_buffers.h"  // kGpuInfluences

namespace render {

bool checkGpuMethod(const GpuMethodRow& row, const core::Character& character, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!internal::hasCurrentContext())
        return fail(QStringLiteral("needs a current OpenGL 3.3 context (none is current)"));
    if (row.glVersion >= 43 && !internal::gl43())
        return fail(QStringLiteral("needs OpenGL 4.3 compute shaders; this context is %1")
                        .arg(internal::currentVersionText()));
    if (character.mesh.influencesPerVertex() > kGpuInfluences)
        return fail(QStringLiteral("supports up to %1 influences per vertex, the mesh has %2")
                        .arg(kGpuInfluences)
                        .arg(character.mesh.influencesPerVertex()));
    core::Report report;
    if (!row.info.module->accepts(character, report))
        return fail(QString::fromStdString(report.text()));
    return true;
}

bool GpuDeformer::create(const GpuMethodRow& row, const core::Character& character,
                         QString* error) {
    release();
    if (!checkGpuMethod(row, character, error)) return false;
    const core::MethodModule& module = *row.info.module;
    bool ok = m_block.create(character.skeleton.jointCount(), module.floatsPerJoint, error);
    if (ok && row.stage == GpuStage::Compute)
        ok = m_compute.create(character.mesh,
                              QStringList{QString::fromLatin1(row.define)} << m_block.defines(),
                              error);
    if (!ok) {
        release();
        return false;
    }
    m_row = &row;
    m_bindPose = character.bindPose;
    m_jointData.assign(core::jointDataFloats(module, m_bindPose.jointCount()), 0.0f);
    return true;
}

void GpuDeformer::release() {
    m_block.release();
    m_compute.release();
    m_row = nullptr;
    m_bindPose = {};
}

QStringList GpuDeformer::shaderDefines() const {
    if (!m_row || m_row->stage == GpuStage::Compute) return {};
    return QStringList{QString::fromLatin1(m_row->define)} << m_block.defines();
}

bool GpuDeformer::update(const core::Pose& pose) {
    if (!isCreated() || !m_row->info.module->computeJointData(m_bindPose, pose, m_jointData))
        return false;
    return m_block.update(m_jointData);
}

void GpuDeformer::bindBlocks() const {
    m_block.bind();
}

bool GpuDeformer::dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const {
    if (!m_row || m_row->stage != GpuStage::Compute) return true;
    m_block.bind();
    return m_compute.dispatch(output, withNormals, barriers);
}

}  // namespace render
