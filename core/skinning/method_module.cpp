#include "core/skinning/method_module.h"

#include <string>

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
    report.error(character.name, 0,
                 std::string(method) + ": the bind pose has " +
                     std::to_string(character.bindPose.jointCount()) + " joints, the skeleton " +
                     std::to_string(character.skeleton.jointCount()));
    return false;
}

}  // namespace core
