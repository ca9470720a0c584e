#pragma once
// The summary skinspect-kernel-bench prints after Google Benchmark's own table: the machine
// (CPU, SIMD target, copy bandwidth per thread count, /proc/loadavg at the start and the
// end), then per data set and size every case's M vertices/s with its ratios to the
// baseline, to the bandwidth bound and to its 1-thread run, and the targets
// computed from those figures, each "met" or "NOT met" (the list: kernel_bench.cpp).

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "bench/kernel_cases.h"
#include "core/benchmark_runner.h"

namespace bench {

// What the runs measured, by caseName(): vertices per second, and the bandwidth bound in
// vertices per second (the copy bandwidth of the case's thread count / bytesPerVertex()).
// A case missing from `rate` (filtered out, failed) is left out, and so are the checks
// that need it.
struct KernelFigures {
    std::map<std::string, double> rate;
    std::map<std::string, double> boundRate;
};

void printKernelSummary(const KernelFigures& figures, const std::vector<KernelCase>& cases,
                        const std::vector<std::string>& dataSets,
                        const std::vector<std::size_t>& sizes, const core::BenchMachine& machine);

}  // namespace bench
