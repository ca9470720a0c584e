// One vertex's skinned position term by term, in double, written after each method's
// reference() so the sums agree with it (same operations in the same order):
//  - rigid and the seed formula (seed_form.cpp, reference_skinning.cpp);
//  - the matrix palette (lbs_palette.cpp);
//  - dual quaternion skinning (dqs.cpp; L. Kavan, S. Collins, J. Zara, C. O'Sullivan,
//    "Geometric skinning with approximate dual quaternion blending", ACM TOG 27(4), 2008).
#include "core/analysis/vertex_derivation.h"

#include <cmath>
#include <cstring>

#include "core/assert.h"
#include "core/skinning/dqs.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"
#include "core/skinning/skinning_math.h"

namespace core {
namespace {

enum class Form { Rigid, Seed, Palette, Dqs };

Form formOf(const MethodModule& m) {
    if (std::strcmp(m.id, kRigidMethod.id) == 0) return Form::Rigid;
    if (std::strcmp(m.id, kLbsSeedMethod.id) == 0) return Form::Seed;
    if (std::strcmp(m.id, kLbsPaletteMethod.id) == 0) return Form::Palette;
    if (std::strcmp(m.id, kDqsMethod.id) == 0) return Form::Dqs;
    switch (m.family) {  // a module this file does not know: its family's general form
        case SkinningMethod::Rigid:
            return Form::Rigid;
        case SkinningMethod::DualQuaternion:
            return Form::Dqs;
        case SkinningMethod::LinearBlend:
            break;
    }
    return Form::Palette;
}

InfluenceTerm termOf(const Influence& in, int slot) {
    InfluenceTerm t;
    t.slot = slot;
    t.joint = int(in.joint);
    t.weight = double(in.weight);
    t.local = glm::dvec3(in.local);
    return t;
}

// p_j + q_j x, q normalised (the seed formula's per-influence transform).
glm::dvec3 seedTransform(const Pose& pose, const Influence& in) {
    const glm::dquat q = glm::normalize(toDouble(pose.orientations[in.joint]));
    return glm::dvec3(pose.positions[in.joint]) + rotateDouble(q, glm::dvec3(in.local));
}

void deriveRigid(const Character& c, const Pose& pose, int vertex, VertexDerivation& d) {
    const int slot = c.mesh.dominantSlot(vertex);
    const Influence& in = c.mesh.influences(vertex)[size_t(slot)];
    InfluenceTerm t = termOf(in, slot);
    t.contribution = seedTransform(pose, in);  // weight taken as 1
    d.position = t.contribution;
    d.terms.push_back(t);
}

void deriveLinear(const Character& c, const Pose& pose, int vertex, bool palette,
                  VertexDerivation& d) {
    const auto slots = c.mesh.influences(vertex);
    for (size_t k = 0; k < slots.size(); ++k) {
        const Influence& in = slots[k];
        if (in.weight == 0.0f) continue;
        InfluenceTerm t = termOf(in, int(k));
        const glm::dvec3 y = palette
                                 ? skinningMatrix(c.bindPose, pose, in.joint).apply(d.bindPosition)
                                 : seedTransform(pose, in);
        t.contribution = t.weight * y;
        d.position += t.contribution;
        d.terms.push_back(t);
    }
}

// The weight-normalised blend of the slots' bind-space stretches (dqs.h), identity for none.
AffineTransform blendedStretch(const Character& c, const Pose& pose, int vertex) {
    AffineTransform a{glm::dmat3(0.0), glm::dvec3(0.0)};
    double weightSum = 0.0;
    for (const Influence& in : c.mesh.influences(vertex)) {
        const AffineTransform s = bindSpaceStretch(c.bindPose, pose, in.joint);
        a.linear += double(in.weight) * s.linear;
        a.translation += double(in.weight) * s.translation;
        weightSum += double(in.weight);
    }
    if (!(weightSum > 0.0)) return AffineTransform{};
    a.linear /= weightSum;
    a.translation /= weightSum;
    return a;
}

// The unit dual quaternion (r, 1/2 (0, t) r) of joint j's rigid skinning transform.
void jointDual(const Pose& bind, const Pose& pose, std::uint32_t j, InfluenceTerm& t) {
    const RigidTransform s = rigidSkinningTransform(bind, pose, j);
    t.dualReal = s.rotation;
    t.dualDual =
        0.5 * (glm::dquat(0.0, s.translation.x, s.translation.y, s.translation.z) * s.rotation);
}

glm::dvec3 translationOf(const glm::dquat& real, const glm::dquat& dual) {
    const glm::dquat t = 2.0 * (dual * glm::conjugate(real));
    return {t.x, t.y, t.z};
}

void deriveDqs(const Character& c, const Pose& pose, int vertex, VertexDerivation& d) {
    const glm::dvec3 b = blendedStretch(c, pose, vertex).apply(d.bindPosition);
    const auto slots = c.mesh.influences(vertex);
    InfluenceTerm pivot;
    jointDual(c.bindPose, pose, slots[size_t(c.mesh.dominantSlot(vertex))].joint, pivot);
    d.blendReal = d.blendDual = glm::dquat(0.0, 0.0, 0.0, 0.0);
    for (size_t k = 0; k < slots.size(); ++k) {
        if (slots[k].weight == 0.0f) continue;
        InfluenceTerm t = termOf(slots[k], int(k));
        jointDual(c.bindPose, pose, slots[k].joint, t);
        t.flipped = glm::dot(t.dualReal, pivot.dualReal) < 0.0;
        const double w = t.flipped ? -t.weight : t.weight;
        d.blendReal += w * t.dualReal;
        d.blendDual += w * t.dualDual;
        d.terms.push_back(t);
    }
    const double norm2 = glm::dot(d.blendReal, d.blendReal);
    if (norm2 < double(kDqsDegenerateNorm2)) {  // linear blend of the joints' transforms
        d.fallback = true;
        for (const InfluenceTerm& t : d.terms)
            d.position +=
                t.weight * (rotateDouble(t.dualReal, b) + translationOf(t.dualReal, t.dualDual));
        return;
    }
    const double inv = 1.0 / std::sqrt(norm2);
    d.normalizedReal = d.blendReal * inv;
    d.normalizedDual = d.blendDual * inv;
    d.position =
        rotateDouble(d.normalizedReal, b) + translationOf(d.normalizedReal, d.normalizedDual);
}

}  // namespace

VertexDerivation deriveVertex(const Character& character, const Pose& pose,
                              const MethodModule& method, int vertex) {
    SKIN_ASSERT(vertex >= 0 && vertex < character.mesh.vertexCount(),
                "core::deriveVertex(): vertex out of range");
    SKIN_ASSERT(pose.jointCount() == character.skeleton.jointCount() &&
                    character.bindPose.jointCount() == pose.jointCount(),
                "core::deriveVertex(): pose size");
    VertexDerivation d;
    d.vertex = vertex;
    d.family = method.family;
    d.methodId = method.id;
    d.bindPosition = glm::dvec3(character.mesh.positions()[size_t(vertex)]);
    switch (formOf(method)) {
        case Form::Rigid:
            deriveRigid(character, pose, vertex, d);
            break;
        case Form::Seed:
            deriveLinear(character, pose, vertex, false, d);
            break;
        case Form::Palette:
            deriveLinear(character, pose, vertex, true, d);
            break;
        case Form::Dqs:
            deriveDqs(character, pose, vertex, d);
            break;
    }
    return d;
}

}  // namespace core
