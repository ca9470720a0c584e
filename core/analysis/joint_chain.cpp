// The matrix chain of one joint: local TRS from the clip's channels, world matrices from the
// sampled pose, inverse bind from the character's bind pose, the skinning matrix and its dual
// quaternion (L. Kavan et al., "Geometric skinning with approximate dual quaternion
// blending", ACM TOG 27(4), 2008: q = r + eps 1/2 (0, t) r).
#include "core/analysis/joint_chain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/assert.h"
#include "core/internal/clip_evaluation.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

// As sampling.cpp places a time in the clip: floor-mod into [0, period) when looping,
// clamped to [0, once duration] otherwise.
double placeTime(const Animation& clip, double t, bool looping) {
    if (!std::isfinite(t)) return 0.0;
    if (!looping) return std::clamp(t, 0.0, clip.duration(false));
    const double period = clip.duration(true);
    if (!(period > 0.0)) return 0.0;
    double r = std::fmod(t, period);
    if (r < 0.0) r += period;
    return (r < period && r >= 0.0) ? r : 0.0;
}

// The evaluation point sample() uses for `t`: the key itself for Nearest and on a key, the
// seed grid's two keys and ratio, or the placed time. Space World blends world poses
// between keys; its local channels are still read at the Local point.
internal::EvaluationPoint pointFor(const Animation& clip, double t, const SampleOptions& o) {
    const KeyInterval k = clipKeyIntervalAt(clip, t, o.looping);
    internal::EvaluationPoint at;
    at.onGrid = clip.isSeedGrid();
    if (o.interpolation == Interpolation::Nearest || k.ratio == 0.0f) {
        at.time = clip.keyTime(k.current);
        at.current = at.next = k.current;
        return at;
    }
    if (at.onGrid) {
        at.current = k.current;
        at.next = k.next;
        at.ratio = k.ratio;
    } else {
        at.time = placeTime(clip, t, o.looping);
    }
    return at;
}

// T(p) * mat4(mat3(q) * S) of joint j of `pose`, q normalised (as skinningMatrix() does).
glm::dmat4 worldMatrix(const Pose& pose, int j) {
    const glm::dquat q = glm::normalize(toDouble(pose.orientations[size_t(j)]));
    glm::dmat4 m(glm::dmat3(glm::mat3_cast(q)) * glm::dmat3(pose.scale(j)));
    m[3] = glm::dvec4(glm::dvec3(pose.positions[size_t(j)]), 1.0);
    return m;
}

// The bind pose's transform of `joint` relative to its parent joint (as blendPoses() splits
// it): rotation conj(q_p) q, translation S_p^-1 conj(q_p) (x - x_p), and the diagonal of the
// remaining scale (r^T S_p r)^-1 S_j (exact unless the bind pose carries shear).
LocalTransform bindLocal(const Character& c, int joint) {
    const Pose& b = c.bindPose;
    const int parent = c.skeleton.parent(joint);
    const glm::dquat q = toDouble(b.orientations[size_t(joint)]);
    const glm::dmat3 sj(b.scale(joint));
    glm::dmat3 s = sj;
    LocalTransform l{glm::dvec3(b.positions[size_t(joint)]), glm::normalize(q), glm::dvec3(1.0)};
    if (parent >= 0) {
        const glm::dquat qp = glm::normalize(toDouble(b.orientations[size_t(parent)]));
        const glm::dmat3 sp(b.scale(parent));
        l.rotation = glm::normalize(glm::conjugate(qp) * q);
        const glm::dmat3 r = glm::mat3_cast(l.rotation);
        s = glm::inverse(glm::transpose(r) * sp * r) * sj;
        l.translation = glm::inverse(sp) *
                        rotateDouble(glm::conjugate(qp),
                                     l.translation - glm::dvec3(b.positions[size_t(parent)]));
    }
    l.scale = glm::dvec3(s[0][0], s[1][1], s[2][2]);
    return l;
}

std::string vecText(const glm::dvec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", v.x, v.y, v.z);
    return buf;
}

std::string quatText(const glm::dquat& q) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f", q.w, q.x, q.y, q.z);
    return buf;
}

void appendMatrix(std::string& out, const char* title, const glm::dmat4& m) {
    out += title;
    out += ":\n";
    for (int r = 0; r < 4; ++r) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "  %.6f %.6f %.6f %.6f\n", m[0][r], m[1][r], m[2][r],
                      m[3][r]);
        out += buf;
    }
}

// Scale, shear and mirroring of the chain's world matrix and skinning determinant.
void classify(JointChain& c) {
    const glm::dmat3 w(c.world);
    c.worldScale = {glm::length(w[0]), glm::length(w[1]), glm::length(w[2])};
    for (int i = 0; i < 3; ++i)
        if (std::abs(c.worldScale[i] - 1.0) > kChainScaleTolerance) c.scaled = true;
    double worstCos = 0.0;
    for (int i = 0; i < 3; ++i) {
        const int k = (i + 1) % 3;
        const double len = c.worldScale[i] * c.worldScale[k];
        if (len > 1e-300) worstCos = std::max(worstCos, std::abs(glm::dot(w[i], w[k])) / len);
    }
    c.sheared = worstCos > kChainScaleTolerance;
    c.mirrored = c.determinant < 0.0;
    char buf[200];
    if (c.scaled) {
        std::snprintf(buf, sizeof buf, "world scale (%s) differs from 1",
                      vecText(c.worldScale).c_str());
        c.warnings.emplace_back(buf);
    }
    if (c.sheared) {
        std::snprintf(buf, sizeof buf,
                      "world axes are not orthogonal (shear; largest |cos| between axes %.6f)",
                      worstCos);
        c.warnings.emplace_back(buf);
    }
    if (c.mirrored) {
        std::snprintf(buf, sizeof buf,
                      "skinning matrix determinant %.6f < 0: the joint mirrors its vertices "
                      "(triangles turn inside out)",
                      c.determinant);
        c.warnings.emplace_back(buf);
    }
}

}  // namespace

JointChain jointChain(const Character& character, const Animation* clip, double time,
                      const SampleOptions& options, int joint) {
    const int joints = character.skeleton.jointCount();
    SKIN_ASSERT(joint >= 0 && joint < joints, "core::jointChain(): joint out of range");
    SKIN_ASSERT(character.bindPose.jointCount() == joints,
                "core::jointChain(): bind pose does not match the skeleton");
    SKIN_ASSERT(!clip || clip->jointCount() == joints,
                "core::jointChain(): clip does not match the skeleton");
    JointChain c;
    c.joint = joint;
    c.time = time;
    Pose pose;
    if (clip) {
        sample(*clip, time, options, pose);
        c.local = internal::evaluateNodeLocal(*clip, pointFor(*clip, time, options),
                                              clip->jointNodes()[size_t(joint)]);
        c.localFromClip = true;
    } else {
        pose = character.bindPose;
        c.local = bindLocal(character, joint);
    }
    const int parent = character.skeleton.parent(joint);
    if (parent >= 0) c.parentWorld = worldMatrix(pose, parent);
    c.world = worldMatrix(pose, joint);
    c.inverseBind = glm::inverse(worldMatrix(character.bindPose, joint));
    c.skinning = c.world * c.inverseBind;
    c.determinant = glm::determinant(glm::dmat3(c.skinning));
    classify(c);
    // The rigid part D of the skinning transform, exactly as computeDqsJointData() builds it.
    const RigidTransform d = rigidSkinningTransform(character.bindPose, pose, size_t(joint));
    c.dualReal = d.rotation;
    c.dualDual =
        0.5 * (glm::dquat(0.0, d.translation.x, d.translation.y, d.translation.z) * d.rotation);
    return c;
}

std::string formatJointChain(const Character& character, const JointChain& chain,
                             bool withDualQuaternion) {
    const Skeleton& s = character.skeleton;
    const int parent = s.parent(chain.joint);
    std::string out = "joint " + std::to_string(chain.joint) + " " + s.name(chain.joint);
    out += parent >= 0 ? " (parent " + std::to_string(parent) + " " + s.name(parent) + ")"
                       : std::string(" (root)");
    char buf[200];
    std::snprintf(buf, sizeof buf, " at %.6f s\n", chain.time);
    out += buf;
    out += chain.localFromClip ? "local (clip):\n" : "local (bind pose):\n";
    out += "  translation " + vecText(chain.local.translation) + "\n";
    out += "  rotation    " + quatText(chain.local.rotation) + " (w x y z)\n";
    out += "  scale       " + vecText(chain.local.scale) + "\n";
    appendMatrix(out, "parent world", chain.parentWorld);
    appendMatrix(out, "world", chain.world);
    appendMatrix(out, "inverse bind", chain.inverseBind);
    appendMatrix(out, "skinning = world * inverse bind", chain.skinning);
    std::snprintf(buf, sizeof buf, "determinant %.6f\n", chain.determinant);
    out += buf;
    out += "world scale " + vecText(chain.worldScale) + "\n";
    out += "flags:";
    if (chain.scaled) out += " scaled";
    if (chain.sheared) out += " sheared";
    if (chain.mirrored) out += " mirrored";
    if (!chain.scaled && !chain.sheared && !chain.mirrored) out += " none";
    out += "\n";
    if (withDualQuaternion) {
        out += "dual quaternion (w x y z):\n";
        out += "  real " + quatText(chain.dualReal) + "\n";
        out += "  dual " + quatText(chain.dualDual) + "\n";
    }
    out += "warnings:";
    out += chain.warnings.empty() ? " none\n" : "\n";
    for (const std::string& w : chain.warnings) out += "  - " + w + "\n";
    return out;
}

}  // namespace core
