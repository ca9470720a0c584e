#include "app/cli/bench_output.h"

#include <cstdio>

#include "app/cli/json.h"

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

void printTable(const BenchReport& report) {
    printHeader(report);
    std::printf("%-20s %-7s %9s %7s  %-28s %9s %10s %8s\n", "backend", "SIMD", "vertices",
                "threads", "ms/frame median [min-max]", "Mvert/s", "x baseline", "% bound");
    for (const core::BenchResult& r : report.results) {
        const std::string simd = r.simdTarget.empty() ? "-" : r.simdTarget;
        std::printf("%-20s %-7s %9zu %7d  ", r.backend.c_str(), simd.c_str(), r.vertices,
                    r.threads);
        if (!r.error.empty()) {
            std::printf("error: %s\n", r.error.c_str());
            continue;
        }
        const std::string ms = formatMs(r.msPerFrame) + " [" + formatMs(r.msPerFrameMin) + "-" +
                               formatMs(r.msPerFrameMax) + "]";
        const std::string rate =
            formatted(r.verticesPerSecond < 1e7 ? "%.2f" : "%.1f", r.verticesPerSecond / 1e6);
        const std::string ratio =
            r.ratioToBaseline > 0 ? formatted("%.2fx", r.ratioToBaseline) : "-";
        const std::string bound =
            r.ratioToBound > 0 ? formatted("%.1f%%", 100 * r.ratioToBound) : "-";
        std::printf("%-28s %9s %10s %8s\n", ms.c_str(), rate.c_str(), ratio.c_str(), bound.c_str());
    }
}

void writeResult(JsonWriter& j, const core::BenchResult& r) {
    j.beginObject()
        .value("backend", r.backend)
        .value("device", core::toString(r.device))
        .value("simdTarget", r.simdTarget)
        .value("vertices", static_cast<double>(r.vertices))
        .value("threads", r.threads)
        .value("normals", r.normals)
        .value("normalLength", core::toString(r.normalLength))
        .value("runs", r.runs)
        .value("frames", r.frames)
        .value("msPerFrame", r.msPerFrame)
        .value("msPerFrameMin", r.msPerFrameMin)
        .value("msPerFrameMax", r.msPerFrameMax)
        .value("verticesPerSecond", r.verticesPerSecond)
        .value("ratioToBaseline", r.ratioToBaseline)
        .value("copyBytesPerSecond", r.copyBytesPerSecond)
        .value("boundVerticesPerSecond", r.boundVerticesPerSecond)
        .value("ratioToBound", r.ratioToBound)
        .value("error", r.error)
        .endObject();
}

void printJson(const BenchReport& r) {
    JsonWriter j;
    j.beginObject();
    j.beginObject("machine")
        .value("cpuModel", r.machine.cpuModel)
        .value("hardwareThreads", r.machine.hardwareThreads)
        .value("copyBytesPerSecond", r.machine.copyBytesPerSecond)
        .value("simdTarget", r.machine.simdTarget)
        .value("simdForced", r.machine.simdForced)
        .value("loadAverageStart", r.machine.loadAverageStart)
        .value("loadAverageEnd", r.machine.loadAverageEnd);
    j.beginArray("copyBandwidths");
    for (const core::CopyBandwidth& b : r.machine.copyBandwidths)
        j.beginObject()
            .value("threads", b.threads)
            .value("bytesPerSecond", b.bytesPerSecond)
            .endObject();
    j.endArray().endObject();
    j.beginObject("character")
        .value("name", r.character->name)
        .value("vertices", r.character->mesh.vertexCount())
        .value("joints", r.character->skeleton.jointCount())
        .value("meanInfluences", meanInfluences(r.character->mesh))
        .value("clip", r.clip ? r.clip->name() : std::string())
        .value("poses", r.config.poseCount)
        .endObject();
    j.beginObject("config")
        .value("warmupFrames", r.config.warmupFrames)
        .value("runs", r.config.runs)
        .value("frames", r.config.frames)
        .value("normals", r.config.normals)
        .value("normalLength", core::toString(r.config.normalLength))
        .value("influences", r.influences);
    j.beginArray("vertexCounts");
    for (const std::size_t count : r.config.vertexCounts)
        j.value(nullptr, static_cast<double>(count));
    j.endArray().beginArray("threads");
    for (const int threads : r.threadCounts) j.value(nullptr, threads);
    j.endArray().beginArray("backends");
    for (const std::string& name : r.config.backends) j.value(nullptr, name);
    j.endArray().endObject();
    j.value("baseline", core::kBaselineBackend).value("baselineAvailable", r.baselineAvailable);
    j.value("openGl", r.glDescription);
    j.beginArray("skipped");
    for (const SkippedBackend& s : r.skipped)
        j.beginObject().value("backend", s.backend).value("reason", s.reason).endObject();
    j.endArray().beginArray("results");
    for (const core::BenchResult& result : r.results) writeResult(j, result);
    j.endArray().endObject();
    std::printf("%s\n", j.text().c_str());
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
            printJson(report);
            break;
        case BenchFormat::Csv:
            for (const std::string& note : notes(report))
                std::fprintf(stderr, "bench: %s\n", note.c_str());
            std::fputs(core::benchResultsToCsv(report.machine, report.results).c_str(), stdout);
            break;
    }
}

}  // namespace cli
