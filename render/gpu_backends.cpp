#include "render/gpu_backends.h"

#include <QOpenGLContext>
#include <QPointer>
#include <vector>

#include "core/skinning_job.h"
#include "render/feedback_readback.h"
#include "render/internal/gl.h"
#include "render/joint_block.h"
#include "render/mesh_buffers.h"
#include "render/skinner_program.h"

namespace render {
namespace {

const core::BackendInfo kGpuLbsSeedInfo{
    kGpuLbsSeed, "GPU linear blend (seed shader)", core::SkinningMethod::LinearBlend,
    core::SkinningDevice::Gpu,
    "The lab's vertex shader shaders/skinner.vert: y = sum w_k (p_jk + q_jk x_k) and normals "
    "on the GPU; read back by transform feedback (needs an OpenGL 3.3 context)."};

class GpuLbsSeedBackend final : public core::SkinningBackend {
public:
    const core::BackendInfo& info() const override { return kGpuLbsSeedInfo; }

    bool prepare(const core::Character& character, core::Report& report) override {
        QString error;
        if (!prepareGl(character, &error)) {
            report.error(character.name, 0, std::string(kGpuLbsSeed) + ": " + error.toStdString());
            releaseGl();
            return false;
        }
        m_bindOrientations = character.bindPose.orientations;
        m_normalRotations.assign(m_bindOrientations.size(), glm::quat(1, 0, 0, 0));
        return true;
    }

    bool skin(const core::Pose& pose, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) override {
        if (!contextUsable() || pose.jointCount() != static_cast<int>(m_bindOrientations.size()))
            return false;
        core::computeNormalRotations(pose.orientations, m_bindOrientations, m_normalRotations);
        m_joints.update(pose, m_normalRotations);
        m_program.bind();
        m_joints.bind();
        const bool ok = m_readback.capture(m_mesh, positions, normals);
        VertexArray::unbind();
        return ok;
    }

    bool deformInPlace(const core::Pose& pose, bool withNormals) override {
        (void)withNormals;  // the shader always deforms both
        if (!contextUsable() || pose.jointCount() != static_cast<int>(m_bindOrientations.size()))
            return false;
        core::computeNormalRotations(pose.orientations, m_bindOrientations, m_normalRotations);
        m_joints.update(pose, m_normalRotations);
        m_program.bind();
        m_joints.bind();
        const bool ok = m_readback.run(m_mesh);
        VertexArray::unbind();
        return ok;
    }
    std::string simdTarget() const override { return ""; }

    ~GpuLbsSeedBackend() override {
        if (contextUsable()) releaseGl();
    }

private:
    bool prepareGl(const core::Character& character, QString* error) {
        if (!internal::hasCurrentContext()) {
            *error = QStringLiteral("needs a current OpenGL 3.3 context (none is current)");
            return false;
        }
        if (character.mesh.influencesPerVertex() > kGpuInfluences) {
            *error = QStringLiteral("supports up to %1 influences per vertex, the mesh has %2")
                         .arg(kGpuInfluences).arg(character.mesh.influencesPerVertex());
            return false;
        }
        m_context = QOpenGLContext::currentContext();
        const int joints = character.skeleton.jointCount();
        if (!m_joints.create(joints, error) || !m_mesh.create(character.mesh, error)) return false;
        SkinnerVariant variant;
        variant.feedback = true;
        variant.maxJoints = m_joints.capacity();
        if (!buildSkinnerProgram(variant, m_program, error)) return false;
        return m_readback.create(character.mesh.vertexCount());
    }

    // GL names are only valid in the context (share group) that created them.
    bool contextUsable() const {
        QOpenGLContext* current = QOpenGLContext::currentContext();
        return m_context && current && internal::hasCurrentContext() &&
               QOpenGLContext::areSharing(current, m_context.data()) && m_readback.isCreated();
    }

    void releaseGl() {
        m_readback.release();
        m_program.release();
        m_mesh.release();
        m_joints.release();
    }

    QPointer<QOpenGLContext> m_context;
    MeshBuffers m_mesh;
    JointBlock m_joints;
    ShaderProgram m_program;
    FeedbackReadback m_readback;
    std::vector<glm::quat> m_bindOrientations;
    std::vector<glm::quat> m_normalRotations;  // per frame, sized at prepare()
};

}  // namespace

std::unique_ptr<core::SkinningBackend> makeGpuLbsSeedBackend() {
    return std::make_unique<GpuLbsSeedBackend>();
}

void registerGpuBackends(core::BackendRegistry& registry) {
    registry.add(kGpuLbsSeedInfo, makeGpuLbsSeedBackend);
}

core::BackendRegistry allBackends() {
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    registerGpuBackends(registry);
    return registry;
}

}  // namespace render
