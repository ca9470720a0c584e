// Forcing a SIMD target by name: a thin layer over availableKernelTargets() and Highway's
// SetSupportedTargetsForTest(), which every HWY_DYNAMIC_DISPATCH consults.
#include "core/simd/kernel_target.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>

#include <hwy/targets.h>

#include "core/simd/skinning_kernels.h"

namespace core::simd {
namespace {

// The forced target's name and Highway bit ("" / 0: none).
std::string g_forcedName;
std::int64_t g_forcedBits = 0;

bool sameName(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::toupper(static_cast<unsigned char>(a[i])) !=
            std::toupper(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

// availableKernelTargets() without any forcing: the mock lifted for the query, then restored.
std::vector<KernelTarget> unforcedTargets() {
    hwy::SetSupportedTargetsForTest(0);
    std::vector<KernelTarget> targets = availableKernelTargets();
    hwy::SetSupportedTargetsForTest(g_forcedBits);
    return targets;
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
    return out;
}

}  // namespace

std::vector<std::string> supportedKernelTargetNames() {
    std::vector<std::string> names;
    for (const KernelTarget& target : unforcedTargets()) names.push_back(target.name);
    return names;
}

bool forceKernelTarget(std::string_view name, std::string* error) {
    for (const KernelTarget& target : unforcedTargets()) {
        if (!sameName(name, target.name)) continue;
        g_forcedName = target.name;
        g_forcedBits = target.bits;
        hwy::SetSupportedTargetsForTest(g_forcedBits);
        return true;
    }
    if (error)
        *error =
            "SIMD target '" + std::string(name) +
            "' is not available on this CPU (available: " + joined(supportedKernelTargetNames()) +
            ")";
    return false;
}

void resetKernelTarget() {
    g_forcedName.clear();
    g_forcedBits = 0;
    hwy::SetSupportedTargetsForTest(0);
}

std::string forcedKernelTarget() {
    return g_forcedName;
}

bool applyKernelTargetFromEnvironment(std::string* error) {
    const char* value = std::getenv(kKernelTargetVariable);
    if (!value || !*value) return true;
    std::string why;
    if (forceKernelTarget(value, &why)) return true;
    if (error) *error = std::string(kKernelTargetVariable) + ": " + why;
    return false;
}

}  // namespace core::simd
