#include "app/cli/bench_output.h"

#include <cstdio>

#include "app/cli/json.h"
#include "app/cli/text_layout.h"

namespace cli {
namespace {

std::string formatted(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

std::string plural(long long count, const char* noun) {
    return std::to_string(count) + " " + noun + (count == 1 ? "" : "s");
}

std::string clipDescription(const BenchReport& report) {
    const std::string poses = plural(report.config.poseCount, "pose");
    return report.clip ? poses + " evenly over '" + report.clip->name() + "'"
                       : poses + " (bind pose, no clip)";
}

// Sentences about what was left out or cannot be compared.
std::vector<std::string> notes(const BenchReport& report) {
    std::vector<std::string> out;
    for (const SkippedBackend& s : report.skipped)
        out.push_back("skipped " + s.backend + ": " + s.reason);
    if (!report.baselineAvailable)
        out.push_back(std::string("the baseline ") + core::kBaselineBackend +
                      " is not available in this build: no ratio to the baseline");
    return out;
}

// "38.5 GB/s on 1 thread, 51.2 GB/s on 2 threads".
std::string bandwidthText(const core::BenchMachine& m) {
    std::string text;
    for (const core::CopyBandwidth& b : m.copyBandwidths)
        text += (text.empty() ? "" : ", ") + formatted("%.1f GB/s", b.bytesPerSecond / 1e9) +
                " on " + plural(b.threads, "thread");
    return text.empty() ? formatted("%.1f GB/s", m.copyBytesPerSecond / 1e9) + " on 1 thread"
                        : text;
}

std::string simdText(const core::BenchMachine& m) {
    return m.simdTarget.empty() ? "-" : m.simdTarget + (m.simdForced ? " (forced)" : " (best)");
}

std::string normalsText(const core::BenchConfig& config) {
    if (!config.normals) return "positions only";
    return config.normalLength == core::NormalLength::Unit
               ? "positions and unit normals"
               : "positions and normals (unnormalised, as drawn)";
}

// Mean non-zero influences per vertex.
double meanInfluences(const core::SkinnedMesh& mesh) {
    std::size_t nonZero = 0;
    for (const core::Influence& in : mesh.influences()) nonZero += in.weight > 0 ? 1 : 0;
    return mesh.vertexCount() ? static_cast<double>(nonZero) / mesh.vertexCount() : 0.0;
}

std::string influencesText(const BenchReport& r) {
    if (r.influences > 0)
        return "exactly " + std::to_string(r.influences) + " influences per vertex (--influences)";
    return formatted("%.2f non-zero influences per vertex", meanInfluences(r.character->mesh));
}

void printHeader(const BenchReport& r) {
    const core::Character& c = *r.character;
    std::printf("machine    %s, %s, SIMD %s\n", r.machine.cpuModel.c_str(),
                plural(r.machine.hardwareThreads, "hardware thread").c_str(),
                simdText(r.machine).c_str());
    std::printf("memory     memory copy %s (bytes read + written by memcpy)\n",
                bandwidthText(r.machine).c_str());
    std::printf("load       /proc/loadavg %s at the start, %s at the end\n",
                r.machine.loadAverageStart.empty() ? "?" : r.machine.loadAverageStart.c_str(),
                r.machine.loadAverageEnd.empty() ? "?" : r.machine.loadAverageEnd.c_str());
    std::printf("character  %s: %d vertices, %d joints, %s; pose cycle of %s\n", c.name.c_str(),
                c.mesh.vertexCount(), c.skeleton.jointCount(), influencesText(r).c_str(),
                clipDescription(r).c_str());
    std::printf("timing     %d warm-up frames, then the median of %d runs of %d frames; %s\n",
                r.config.warmupFrames, r.config.runs, r.config.frames,
                normalsText(r.config).c_str());
    if (!r.glDescription.empty()) std::printf("OpenGL     %s\n", r.glDescription.c_str());
    for (const std::string& note : notes(r)) std::printf("note       %s\n", note.c_str());
    std::printf("\n");
}

// One row of the table: the case, then its figures or its error.
std::vector<std::string> tableRow(const core::BenchResult& r) {
    std::vector<std::string> row{r.backend, r.simdTarget.empty() ? "-" : r.simdTarget,
                                 std::to_string(r.vertices), std::to_string(r.threads)};
    if (!r.error.empty()) {
        row.push_back("error: " + r.error);  // runs on past the figures' columns
        return row;
    }
    row.push_back(formatMs(r.msPerFrame) + " [" + formatMs(r.msPerFrameMin) + "-" +
                  formatMs(r.msPerFrameMax) + "]");
    row.push_back(
        formatted(r.verticesPerSecond < 1e7 ? "%.2f" : "%.1f", r.verticesPerSecond / 1e6));
    row.push_back(r.ratioToBaseline > 0 ? formatted("%.2fx", r.ratioToBaseline) : "-");
    row.push_back(r.ratioToBound > 0 ? formatted("%.1f%%", 100 * r.ratioToBound) : "-");
    return row;
}

void printTable(const BenchReport& report) {
    printHeader(report);
    using Align = TextTable::Align;
    TextTable table({{Align::Left},
                     {Align::Left},
                     {Align::Right},
                     {Align::Right},
                     {Align::Left, 2},
                     {Align::Right, 2},
                     {Align::Right},
                     {Align::Right}});
    table.addRow({"backend", "SIMD", "vertices", "threads", "ms/frame median [min-max]", "Mvert/s",
                  "x baseline", "% bound"});
    for (const core::BenchResult& r : report.results) table.addRow(tableRow(r));
    std::fputs(table.text().c_str(), stdout);
}

Json resultJson(const core::BenchResult& r) {
    Json j;
    j["backend"] = r.backend;
    j["device"] = core::toString(r.device);
    j["simdTarget"] = r.simdTarget;
    j["vertices"] = r.vertices;
    j["threads"] = r.threads;
    j["normals"] = r.normals;
    j["normalLength"] = core::toString(r.normalLength);
    j["runs"] = r.runs;
    j["frames"] = r.frames;
    j["msPerFrame"] = r.msPerFrame;
    j["msPerFrameMin"] = r.msPerFrameMin;
    j["msPerFrameMax"] = r.msPerFrameMax;
    j["verticesPerSecond"] = r.verticesPerSecond;
    j["ratioToBaseline"] = r.ratioToBaseline;
    j["copyBytesPerSecond"] = r.copyBytesPerSecond;
    j["boundVerticesPerSecond"] = r.boundVerticesPerSecond;
    j["ratioToBound"] = r.ratioToBound;
    j["error"] = r.error;
    return j;
}

Json machineJson(const core::BenchMachine& m) {
    Json j;
    j["cpuModel"] = m.cpuModel;
    j["hardwareThreads"] = m.hardwareThreads;
    j["copyBytesPerSecond"] = m.copyBytesPerSecond;
    j["simdTarget"] = m.simdTarget;
    j["simdForced"] = m.simdForced;
    j["loadAverageStart"] = m.loadAverageStart;
    j["loadAverageEnd"] = m.loadAverageEnd;
    j["copyBandwidths"] = Json::array();
    for (const core::CopyBandwidth& b : m.copyBandwidths) {
        Json bandwidth;
        bandwidth["threads"] = b.threads;
        bandwidth["bytesPerSecond"] = b.bytesPerSecond;
        j["copyBandwidths"].push_back(std::move(bandwidth));
    }
    return j;
}

Json characterJson(const BenchReport& r) {
    Json j;
    j["name"] = r.character->name;
    j["vertices"] = r.character->mesh.vertexCount();
    j["joints"] = r.character->skeleton.jointCount();
    j["meanInfluences"] = meanInfluences(r.character->mesh);
    j["clip"] = r.clip ? r.clip->name() : std::string();
    j["poses"] = r.config.poseCount;
    return j;
}

Json configJson(const BenchReport& r) {
    Json j;
    j["warmupFrames"] = r.config.warmupFrames;
    j["runs"] = r.config.runs;
    j["frames"] = r.config.frames;
    j["normals"] = r.config.normals;
    j["normalLength"] = core::toString(r.config.normalLength);
    j["influences"] = r.influences;
    j["vertexCounts"] = r.config.vertexCounts;
    j["threads"] = r.threadCounts;
    j["backends"] = r.config.backends;
    return j;
}

void printReportJson(const BenchReport& r) {
    Json j;
    j["machine"] = machineJson(r.machine);
    j["character"] = characterJson(r);
    j["config"] = configJson(r);
    j["baseline"] = core::kBaselineBackend;
    j["baselineAvailable"] = r.baselineAvailable;
    j["openGl"] = r.glDescription;
    j["skipped"] = Json::array();
    for (const SkippedBackend& s : r.skipped) {
        Json skipped;
        skipped["backend"] = s.backend;
        skipped["reason"] = s.reason;
        j["skipped"].push_back(std::move(skipped));
    }
    j["results"] = Json::array();
    for (const core::BenchResult& result : r.results) j["results"].push_back(resultJson(result));
    printJson(j);
}

}  // namespace

std::string formatMs(double ms) {
    return formatted(ms < 1 ? "%.4f" : ms < 100 ? "%.3f" : "%.1f", ms);
}

void printBenchReport(const BenchReport& report, BenchFormat format) {
    switch (format) {
        case BenchFormat::Table:
            printTable(report);
            break;
        case BenchFormat::Json:
            printReportJson(report);
            break;
        case BenchFormat::Csv:
            for (const std::string& note : notes(report))
                std::fprintf(stderr, "bench: %s\n", note.c_str());
            std::fputs(core::benchResultsToCsv(report.machine, report.results).c_str(), stdout);
            break;
    }
}

}  // namespace cli
