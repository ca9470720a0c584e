// The kernel bench's summary (kernel_summary.h): a table per data set and size, then the
// targets checked against the same figures.
#include "bench/kernel_summary.h"

#include <cstdio>

namespace bench {
namespace {

using core::NormalLength;

// The figures of one data set at one size.
struct Group {
    const KernelFigures& figures;
    std::string data;
    std::size_t vertices = 0;

    double rate(const std::string& backend, bool normals, int threads,
                NormalLength length = NormalLength::Unnormalised) const {
        return find(figures.rate, {data, backend, normals, length, threads});
    }
    double bound(const KernelCase& c) const { return find(figures.boundRate, c); }
    double find(const std::map<std::string, double>& m, const KernelCase& c) const {
        const auto it = m.find(caseName(c, vertices));
        return it == m.end() ? 0.0 : it->second;
    }
};

struct Target {
    std::string label;
    double value = 0;  // 0: not measured in this run
    double goal = 0;
    bool atMost = false;   // the value must be <= goal (else >=)
    bool percent = false;  // value and goal shown as percentages
    bool applies = true;   // false: shown for information (outside the target's scope)
    std::string scope;     // where the target is defined, when not everywhere
};

double ratio(double a, double b) {
    return a > 0 && b > 0 ? a / b : 0.0;
}

// "%8.2f" of `value`, or "-" when it is 0 (not measured).
std::string column(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%8.2f", value);
    return value > 0 ? text : "       -";
}

std::string machineText(const core::BenchMachine& m) {
    std::string bandwidths;
    for (const core::CopyBandwidth& b : m.copyBandwidths) {
        char text[64];
        std::snprintf(text, sizeof text, "%.1f GB/s on %d thread%s", b.bytesPerSecond / 1e9,
                      b.threads, b.threads == 1 ? "" : "s");
        bandwidths += (bandwidths.empty() ? "" : ", ") + std::string(text);
    }
    return m.cpuModel + ", " + std::to_string(m.hardwareThreads) + " hardware threads; SIMD " +
           m.simdTarget + (m.simdForced ? " (forced)" : " (best)") + "; memcpy " + bandwidths +
           " (read + written)";
}

void printRows(const Group& g, const std::vector<KernelCase>& cases) {
    std::printf("%-42s %9s %8s %8s %8s\n", "case", "Mvert/s", "x base", "x bound", "x 1thr");
    for (const KernelCase& c : cases) {
        if (c.data != g.data) continue;
        const double v = g.find(g.figures.rate, c);
        if (v == 0) continue;
        // The baseline with the same outputs (its unit-normals case runs only in the
        // baseline-vs-native comparison).
        const double base = g.rate(core::kBaselineBackend, c.normals, 1, c.length);
        const double one = g.find(g.figures.rate, {c.data, c.backend, c.normals, c.length, 1});
        const std::string name = caseName(c, g.vertices);
        const std::string shortName =
            name.substr(c.data.size() + 1, name.rfind('/') - c.data.size() - 1);
        std::printf("%-42s %9.1f %s %s %s\n", shortName.c_str(), v / 1e6,
                    column(ratio(v, base)).c_str(), column(ratio(v, g.bound(c))).c_str(),
                    column(c.threads > 1 ? ratio(v, one) : 0).c_str());
    }
}

std::vector<Target> targetsOf(const Group& g) {
    const char* palette = "cpu-lbs-palette";
    const char* base = core::kBaselineBackend;
    const std::string scope1M = "target: 4inf, 1M", from100k = "target: from 100k";
    const bool large = g.vertices >= 100'000, huge = g.vertices >= 4'000'000;
    const double p1 = g.rate(palette, false, 1), n1 = g.rate(palette, true, 1);
    const double p2 = g.rate(palette, false, 2), n2 = g.rate(palette, true, 2);
    const KernelCase p2Case{g.data, palette, false, NormalLength::Unnormalised, 2};
    // label, value, goal, atMost, percent, applies, scope
    std::vector<Target> t = {
        {"palette / baseline, positions", ratio(p1, g.rate(base, false, 1)), 2.6, false, false,
         true, scope1M},
        {"palette / baseline, normals unnormalised", ratio(n1, g.rate(base, true, 1)), 2.3, false,
         false, true, scope1M},
    };
    if (g.data == kBodyData)
        t.push_back({"palette / palette-4slot, normals", ratio(n1, g.rate(kPalette4Slot, true, 1)),
                     1.8, false, false, true, "target: body"});
    t.push_back({"palette 2 threads / 1 thread, positions", ratio(p2, p1), 1.8, false, false, large,
                 from100k});
    t.push_back({"palette 2 threads / 1 thread, normals", ratio(n2, n1), 1.8, false, false, large,
                 from100k});
    t.push_back({"palette positions 2 threads / 2-thread copy bound", ratio(p2, g.bound(p2Case)),
                 0.6, false, true, huge, "target: 4M"});
    for (const bool normals : {false, true})
        t.push_back(
            {normals ? "seed SIMD / seed scalar, normals" : "seed SIMD / seed scalar, positions",
             ratio(g.rate("cpu-lbs-seed", normals, 1), g.rate("cpu-lbs-seed-scalar", normals, 1)),
             2.0, false, false, true, ""});
    // Cost is time per vertex: 1 / rate.
    t.push_back(
        {"palette P+N unnormalised cost / P cost", ratio(p1, n1), 1.3, true, false, true, ""});
    return t;
}

void printTargets(const Group& g) {
    std::printf("targets (1 thread unless said):\n");
    for (const Target& t : targetsOf(g)) {
        if (t.value == 0) continue;
        const double scale = t.percent ? 100.0 : 1.0;
        const char* unit = t.percent ? "%" : "x";
        const bool met = t.atMost ? t.value <= t.goal : t.value >= t.goal;
        const std::string verdict = !t.applies ? "info (" + t.scope + ")"
                                    : met      ? std::string("met")
                                               : std::string("NOT met");
        std::printf("  %-50s %7.2f%s  %s %5.2f%s  %s%s\n", t.label.c_str(), t.value * scale, unit,
                    t.atMost ? "<=" : ">=", t.goal * scale, unit, verdict.c_str(),
                    t.applies && !t.scope.empty() ? ("  (" + t.scope + ")").c_str() : "");
    }
}

}  // namespace

void printKernelSummary(const KernelFigures& figures, const std::vector<KernelCase>& cases,
                        const std::vector<std::string>& dataSets,
                        const std::vector<std::size_t>& sizes, const core::BenchMachine& machine) {
    std::printf("\nmachine: %s\n", machineText(machine).c_str());
    std::printf("load (/proc/loadavg): %s at the start, %s at the end\n",
                machine.loadAverageStart.c_str(), machine.loadAverageEnd.c_str());
    for (const std::string& data : dataSets) {
        for (const std::size_t n : sizes) {
            const Group group{figures, data, n};
            std::printf("\n== %s, %zu vertices ==\n", data.c_str(), n);
            printRows(group, cases);
            printTargets(group);
        }
    }
}

}  // namespace bench
