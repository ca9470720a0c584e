// skinspect-import-worker: imports one file in a process of its own, under limits, for
// import::importSceneIsolated() (import/isolated_import.h; the command line is in
// import/internal/worker_protocol.h). Not meant to be run by hand.
//
// Limits: RLIMIT_AS (address space beyond what is mapped at start: a file that makes
// Assimp allocate without bound fails fast instead of swapping the machine), RLIMIT_CPU (SIGXCPU
// after the time limit), no core dumps (a crash of a multi-GiB process would otherwise write them).
// A failed operator new exits at once with kWorkerExitOutOfMemory rather than throwing into Assimp,
// which catches std::exception and might go on in a bad state.

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "import/import_scene.h"
#include "import/internal/worker_protocol.h"
#include "import/isolated_import.h"
#include "import/scene_archive.h"

namespace {

[[noreturn]] void outOfMemory() {
    static const char text[] = "operator new failed: out of memory\n";
    (void)!write(STDERR_FILENO, text, sizeof text - 1);
    _exit(import::kWorkerExitOutOfMemory);
}

// Bytes of address space mapped now (/proc/self/statm), 0 when unknown. Small for a normal
// build (the executable and its libraries); terabytes under AddressSanitizer, which
// reserves its shadow memory at start-up.
std::uint64_t mappedBytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    const bool ok = f && std::fscanf(f, "%llu", &pages) == 1;
    if (f) std::fclose(f);
    const long pageSize = sysconf(_SC_PAGESIZE);
    return ok && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize) : 0;
}

void applyLimits(const import::internal::WorkerRequest& request) {
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore);
    if (request.memoryLimit > 0) {  // the limit is on what the import maps beyond start-up
        const rlim_t bytes = rlim_t(mappedBytes() + request.memoryLimit);
        const rlimit as{bytes, bytes};
        setrlimit(RLIMIT_AS, &as);
    }
    if (request.cpuLimit > 0) {
        const rlim_t seconds = rlim_t(std::ceil(request.cpuLimit));
        const rlimit cpu{seconds, seconds + 5};  // SIGXCPU at the soft limit, SIGKILL later
        setrlimit(RLIMIT_CPU, &cpu);
    }
}

}  // namespace

int main(int argc, char** argv) {
    import::internal::WorkerRequest request;
    std::string error;
    if (!import::internal::parseWorkerArguments(std::vector<std::string>(argv + 1, argv + argc),
                                                request, error)) {
        std::fprintf(stderr, "skinspect-import-worker: %s\n", error.c_str());
        return import::kWorkerExitUsage;
    }
    std::set_new_handler(outOfMemory);
    applyLimits(request);
    request.options.progress = [](float fraction) {
        std::printf("%s%.4f\n", import::internal::kProgressPrefix, double(fraction));
        std::fflush(stdout);
        return true;
    };
    core::Report report;
    std::optional<import::ImportedScene> scene =
        import::importScene(request.input, request.options, report);
    if (!import::writeSceneArchive(request.output, scene ? &*scene : nullptr, report)) {
        std::fprintf(stderr, "skinspect-import-worker: %s\n", report.firstError().c_str());
        return import::kWorkerExitUsage;
    }
    return 0;
}
