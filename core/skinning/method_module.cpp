#include "core/skinning/method_module.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/animation.h"
#include "core/skinning/skinning_math.h"

namespace core {

const char* toString(SkinningMethod method) {
    switch (method) {
        case SkinningMethod::Rigid:
            return "rigid";
        case SkinningMethod::LinearBlend:
            return "linear-blend";
        case SkinningMethod::DualQuaternion:
            return "dual-quaternion";
    }
    return "unknown";
}

bool bindPoseFitsSkeleton(const Character& character, const char* method, Report& report) {
    if (character.bindPose.jointCount() == character.skeleton.jointCount()) return true;
    report.error(character.messageLabel(), 0,
                 std::string(method) + ": the bind pose has " +
                     std::to_string(character.bindPose.jointCount()) + " joints, the skeleton " +
                     std::to_string(character.skeleton.jointCount()));
    return false;
}

std::optional<ScaledJoint> findScaledJoint(const Character& character, const Animation& clip) {
    const Pose& bind = character.bindPose;
    if (clip.jointCount() != bind.jointCount()) return std::nullopt;
    if (!clip.hasScale() && !bind.hasScale()) return std::nullopt;
    Pose pose;
    for (int k = 0; k < clip.frameCount(); ++k) {
        pose = clip.key(k);
        for (int j = 0; j < pose.jointCount(); ++j) {
            const glm::dmat3 q = relativeScale(bind, pose, size_t(j));
            if (!isStretched(q, 1e-6)) continue;
            double largest = 0.0;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    largest = std::max(largest, std::abs(q[c][r] - (c == r ? 1.0 : 0.0)));
            return ScaledJoint{j, k, clip.keyTime(k), largest};
        }
    }
    return std::nullopt;
}

bool acceptsClip(const MethodModule& module, const Character& character, const Animation& clip,
                 Report& report) {
    if (!module.rigidJointsOnly) return true;
    const std::optional<ScaledJoint> s = findScaledJoint(character, clip);
    if (!s) return true;
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "at %.4g s (key %d) by up to %.3g", s->time, s->key,
                  s->largest);
    report.error(character.messageLabel(), 0,
                 std::string(module.label) + " assumes rigid joints, but clip '" + clip.name() +
                     "' scales joint '" + character.skeleton.name(s->joint) +
                     "' relative to its bind pose " + numbers +
                     "; use a matrix palette or dual quaternion backend");
    return false;
}

}  // namespace core
