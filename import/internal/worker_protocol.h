#pragma once
// What the parent and skinspect-import-worker agree on: the command line and the progress
// lines on the worker's standard output. Kept in one place so that the two cannot drift.
//
//   skinspect-import-worker [--memory-limit BYTES] [--cpu-limit SECONDS]
//       [--max-influences N] [--sample-rate R] [--ticks-per-second T]
//       [--max-clip-samples N] [--triangulate] [--y-up] IN OUT.archive
//
// Standard output: "progress F\n" lines, F in 0..1. The worker writes OUT (a scene archive,
// also when the import fails: the archive then holds the errors) and exits 0; any other
// exit is a failure of the worker itself (see isolated_import.h for the codes).

#include <cstdint>
#include <string>
#include <vector>

#include "import/import_scene.h"

namespace import::internal {

struct WorkerRequest {
    ImportOptions options;  // cancel and progress unused
    std::uint64_t memoryLimit = 0;
    double cpuLimit = 0.0;  // seconds, 0 = none
    std::string input;
    std::string output;
};

std::vector<std::string> workerArguments(const WorkerRequest& request);
// False with `error` set for an unknown option, a bad number or a missing file name.
bool parseWorkerArguments(const std::vector<std::string>& args, WorkerRequest& request,
                          std::string& error);

inline constexpr const char* kProgressPrefix = "progress ";

}  // namespace import::internal
