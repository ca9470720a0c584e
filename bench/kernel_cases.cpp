#include "bench/kernel_cases.h"

#include "core/benchmark_runner.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"

namespace bench {
namespace {

using core::NormalLength;

// Whether `name` really splits over threads (asked of a fresh instance, as benchPasses()).
bool usesThreads(const std::string& name) {
    const std::unique_ptr<core::SkinningBackend> backend = makeKernelBackend(name);
    if (!backend) return false;
    backend->setThreadCount(2);
    return backend->threadCount() > 1;
}

// Positions and (unnormalised) normals on 1 thread, and on 2 where `name` uses threads.
void addPositionsAndNormals(const std::string& data, const std::string& name, bool twoThreads,
                            std::vector<KernelCase>& out) {
    for (const int threads : {1, 2}) {
        if (threads == 2 && !(twoThreads && usesThreads(name))) continue;
        out.push_back({data, name, false, NormalLength::Unnormalised, threads});
        out.push_back({data, name, true, NormalLength::Unnormalised, threads});
    }
}

}  // namespace

std::string caseName(const KernelCase& c, std::size_t vertices) {
    const char* what = !c.normals                               ? "/positions"
                       : c.length == NormalLength::Unnormalised ? "/normals"
                                                                : "/unit-normals";
    return c.data + "/" + c.backend + what + "/threads:" + std::to_string(c.threads) + "/" +
           std::to_string(vertices);
}

std::unique_ptr<core::SkinningBackend> makeKernelBackend(const std::string& name) {
    if (name == kPalette4Slot) return core::makeCpuLbsPaletteBackend(false);
    if (name == kSeed4Slot) return core::makeCpuLbsSeedBackend(false);
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    return registry.create(name);
}

std::vector<KernelCase> kernelCases(const std::vector<std::string>& dataSets) {
    std::vector<KernelCase> out;
    for (const std::string& data : dataSets) {
        addPositionsAndNormals(data, core::kBaselineBackend, false, out);
        for (const int threads : {1, 2}) {
            out.push_back({data, "cpu-lbs-palette", false, NormalLength::Unnormalised, threads});
            out.push_back({data, "cpu-lbs-palette", true, NormalLength::Unnormalised, threads});
            out.push_back({data, "cpu-lbs-palette", true, NormalLength::Unit, threads});
        }
        addPositionsAndNormals(data, kPalette4Slot, false, out);
        for (const char* seed : {"cpu-lbs-seed-scalar", "cpu-lbs-seed", kSeed4Slot})
            addPositionsAndNormals(data, seed, true, out);
        addPositionsAndNormals(data, "cpu-dqs", true, out);
    }
    return out;
}

}  // namespace bench
