#include "render/gpu_deformer.h"

#include "core/skinning_job.h"
#include "render/gpu_backends.h"
#include "render/internal/gl.h"
#include "render/mesh_buffers.h"  // kGpuInfluences

namespace render {

std::optional<GpuMethod> gpuMethodOf(std::string_view backendName) {
    for (GpuMethod m : {GpuMethod::Seed, GpuMethod::Palette, GpuMethod::Compute})
        if (backendName == backendNameOf(m)) return m;
    return std::nullopt;
}

const char* backendNameOf(GpuMethod method) {
    switch (method) {
        case GpuMethod::Seed: return kGpuLbsSeed;
        case GpuMethod::Palette: return kGpuLbsPalette;
        case GpuMethod::Compute: return kGpuLbsCompute;
    }
    return kGpuLbsSeed;
}

float maxPaletteResidual(const core::Character& character) { return 1e-6f * character.mesh.size(); }

bool checkGpuMethod(GpuMethod method, const core::Character& character, QString* error,
                    std::optional<float> residual) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!internal::hasCurrentContext())
        return fail(QStringLiteral("needs a current OpenGL 3.3 context (none is current)"));
    if (character.mesh.influencesPerVertex() > kGpuInfluences)
        return fail(QStringLiteral("supports up to %1 influences per vertex, the mesh has %2")
                        .arg(kGpuInfluences).arg(character.mesh.influencesPerVertex()));
    if (method == GpuMethod::Compute && !internal::gl43())
        return fail(QStringLiteral("needs OpenGL 4.3 compute shaders; this context is %1")
                        .arg(internal::currentVersionText()));
    if (method == GpuMethod::Seed) return true;
    const float r = residual ? *residual : core::bindResidual(character);
    if (r > maxPaletteResidual(character))
        return fail(QStringLiteral("needs local positions that agree with the bind pose (bind residual "
                                   "%1 m, at most %2 m for this %3 m character): skinning matrices "
                                   "pose * inverse(bind) would deform another mesh; use gpu-lbs-seed")
                        .arg(r, 0, 'g', 3).arg(maxPaletteResidual(character), 0, 'g', 3)
                        .arg(character.mesh.size(), 0, 'g', 3));
    return true;
}

bool GpuDeformer::create(GpuMethod method, const core::Character& character, QString* error) {
    release();
    if (!checkGpuMethod(method, character, error)) return false;
    const int joints = character.skeleton.jointCount();
    bool ok = false;
    switch (method) {
        case GpuMethod::Seed: ok = m_joints.create(joints, error); break;
        case GpuMethod::Palette: ok = m_palette.create(character.bindPose, error); break;
        case GpuMethod::Compute:
            ok = m_palette.create(character.bindPose, error) &&
                 m_compute.create(character.mesh, m_palette.capacity(), error);
            break;
    }
    if (!ok) {
        release();
        return false;
    }
    m_method = method;
    m_jointCount = joints;
    m_bindOrientations = character.bindPose.orientations;
    m_normalRotations.assign(m_bindOrientations.size(), glm::quat(1, 0, 0, 0));
    return true;
}

void GpuDeformer::release() {
    m_joints.release();
    m_palette.release();
    m_compute.release();
    m_jointCount = 0;
}

ShaderSkinning GpuDeformer::skinnerSkinning() const {
    switch (m_method) {
        case GpuMethod::Seed: return ShaderSkinning::Seed;
        case GpuMethod::Palette: return ShaderSkinning::Palette;
        case GpuMethod::Compute: return ShaderSkinning::Streamed;
    }
    return ShaderSkinning::Seed;
}

int GpuDeformer::maxJoints() const { return m_method == GpuMethod::Seed ? m_joints.capacity() : m_palette.capacity(); }

bool GpuDeformer::update(const core::Pose& pose) {
    if (!isCreated() || pose.jointCount() != m_jointCount) return false;
    if (m_method == GpuMethod::Seed) {
        core::computeNormalRotations(pose.orientations, m_bindOrientations, m_normalRotations);
        m_joints.update(pose, m_normalRotations);
    } else {
        m_palette.update(pose);
    }
    return true;
}

void GpuDeformer::bindBlocks() const {
    if (m_method == GpuMethod::Seed)
        m_joints.bind();
    else
        m_palette.bind();
}

bool GpuDeformer::dispatch(const Buffer& output, bool withNormals, GLbitfield barriers) const {
    if (m_method != GpuMethod::Compute) return true;
    m_palette.bind();
    return m_compute.dispatch(output, withNormals, barriers);
}

}  // namespace render
