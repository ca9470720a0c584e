#pragma once
// importScene() in a child process, so that a hostile or broken file cannot take the
// program down: Assimp 5.2.5 can exhaust memory before it rejects a file
// (invalid/OutOfMemory.off, 309 bytes, asks for ~16 GB) and, like any parser of untrusted
// input, may crash. The child (`skinspect-import-worker`, app/import_worker_main.cpp)
// runs with an address-space limit, a CPU-time limit and no core dumps, reports its
// progress on a pipe and writes the result as a scene archive (scene_archive.h), which is
// read back here. A crash, an exhausted limit or a timeout becomes one error naming the
// file ("the importer ran out of memory (limit 8 GiB) reading OutOfMemory.off"); a cancel
// kills the child at once, even inside Assimp's parse.
//
// POSIX only (Linux): elsewhere, or when the worker executable is missing, the import runs
// in this process, with a warning saying so.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/report.h"
#include "import/import_scene.h"

namespace import {

struct WorkerOptions {
    // The worker executable; empty: findImportWorker().
    std::filesystem::path worker;
    // Address space the child may map beyond what it has at start-up, in bytes; 0:
    // defaultMemoryLimit().
    std::uint64_t memoryLimit = 0;
    // Wall-clock seconds before the child is killed (its CPU time is limited to the same).
    double timeLimit = 300.0;
};

// min(8 GiB, half of the physical memory): far more than real models need (the worker
// peaks at 23 MB resident on the largest test model, BVH/01_01.bvh), small enough that the
// machine stays usable.
std::uint64_t defaultMemoryLimit();

// The environment variable SKINSPECT_IMPORT_WORKER when it names a file, else
// skinspect-import-worker beside the running executable; empty when neither exists.
std::filesystem::path findImportWorker();

// importScene(path, options, report) run by the worker. Same result and diagnostics as
// importScene() (the archive carries them), plus, on failure of the child itself, one
// error starting with the file name. `options.cancel` and `options.progress` work as for
// importScene(), checked every 20 ms; cancelling kills the child ("import cancelled").
std::optional<ImportedScene> importSceneIsolated(const std::filesystem::path& path,
                                                 const ImportOptions& options, core::Report& report,
                                                 const WorkerOptions& worker = {});

// Exit status of the worker when operator new fails under its memory limit.
inline constexpr int kWorkerExitOutOfMemory = 3;
// Exit status of the worker for bad arguments or an archive it cannot write.
inline constexpr int kWorkerExitUsage = 2;

}  // namespace import
