#pragma once
// Printing what `skinspect-cli bench` measured: an aligned table for people, JSON and CSV
// (core::benchResultsToCsv) for scripts, with the same fields.

#include <string>
#include <vector>

#include "core/animation.h"
#include "core/benchmark_runner.h"
#include "core/character.h"

namespace cli {

enum class BenchFormat { Table, Json, Csv };

struct SkippedBackend {
    std::string backend;
    std::string reason;  // e.g. why no OpenGL context could be made
};

// Everything one bench command ran and measured.
struct BenchReport {
    core::BenchMachine machine;
    const core::Character* character = nullptr;  // as loaded (before replication)
    const core::Animation* clip = nullptr;       // the pose cycle's clip; null: bind pose
    core::BenchConfig config;                    // as run; its threads field is unused
    std::vector<int> threadCounts;               // one pass of config per entry
    int influences = 0;                          // --influences K (synthetic); 0: as loaded
    bool baselineAvailable = false;              // core::kBaselineBackend is registered
    std::string glDescription;                   // context the GPU backends ran in, or empty
    std::vector<SkippedBackend> skipped;
    std::vector<core::BenchResult> results;
};

// Milliseconds with 3 or 4 significant decimals ("0.0123", "1.234", "123.4").
std::string formatMs(double ms);

// Writes `report` to stdout in `format`. With CSV the notes (skipped backends, missing
// baseline) go to stderr so stdout stays one table.
void printBenchReport(const BenchReport& report, BenchFormat format);

}  // namespace cli
