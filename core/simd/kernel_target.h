#pragma once
// Choosing the SIMD target the kernels dispatch to by name, for the whole process: what
// `skinspect-cli bench --simd`, skinspect-kernel-bench --simd= and the SKINSPECT_SIMD
// environment variable (read by skinspect, skinspect-cli and skinspect-kernel-bench at
// start-up) use, so one machine can measure what other CPUs would run (AVX2 on an AVX-512
// machine, ...). Built on availableKernelTargets() and Highway's target mock
// (skinning_kernels.h); ScopedKernelTarget is the scoped form for tests.
//
// Not thread-safe against kernels running concurrently: call before any skinning starts.

#include <string>
#include <string_view>
#include <vector>

namespace core::simd {

// The environment variable applyKernelTargetFromEnvironment() reads.
inline constexpr const char* kKernelTargetVariable = "SKINSPECT_SIMD";

// Names of the targets this CPU supports and the kernels were compiled for, best first
// ("AVX3", "AVX2", "SSE4", "SSSE3", "SCALAR"), whatever is forced now.
std::vector<std::string> supportedKernelTargetNames();

// Makes every kernel dispatch to the target `name` (Highway's spelling, case-insensitive:
// "avx2" = "AVX2") until the next call. False with `error` (when not null) saying so and
// listing supportedKernelTargetNames() when the name is unknown or this CPU lacks it; the
// target in force is then unchanged.
bool forceKernelTarget(std::string_view name, std::string* error);

// Back to the best target the CPU supports (undoes forceKernelTarget()).
void resetKernelTarget();

// The name forceKernelTarget() put in force, or "" when the kernels run the best target.
std::string forcedKernelTarget();

// forceKernelTarget() with SKINSPECT_SIMD when it is set and not empty; true when it is not
// set. False with `error` (naming the variable) on a bad name: the best target stays.
bool applyKernelTargetFromEnvironment(std::string* error);

}  // namespace core::simd
