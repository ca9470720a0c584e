// skinspect-parse-bench: parse speed of the text readers on generated data.
//
// Builds a >= 50 MB .basemesh (a vertex grid with 4 random influences per vertex, two
// triangles per grid cell) and a ~20 MB .animation in memory, then times readBasemesh()
// and readAnimation() (best of several runs, buildMesh()/buildAnimation() included) and
// prints MB/s. The goal for the basemesh parse is >= 150 MB/s in an -O2 build.
// Usage: skinspect-parse-bench [megabytes] [runs]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "core/internal/text_scanner.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"

namespace {

using core::internal::appendField;
using core::internal::appendNumber;

std::string makeBasemesh(size_t targetBytes) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), positive(0.05f, 1.0f);
    const int side = 64;         // grid width in vertices
    const int vertexLine = 290;  // rough bytes per vertex line
    const int rows = int(targetBytes / vertexLine / side) + 2;
    const int v = side * rows, f = 2 * (side - 1) * (rows - 1);
    std::string out = "AOFF\n" + std::to_string(v) + " " + std::to_string(f) + " 0\n";
    out.reserve(targetBytes + targetBytes / 4);
    for (int i = 0; i < v; ++i) {
        appendNumber(out, float(i % side) * 0.01f);
        appendField(out, float(i / side) * 0.01f);
        appendField(out, unit(rng));
        float w[4], sum = 0.0f;
        for (float& x : w) sum += x = positive(rng);
        for (int k = 0; k < 4; ++k) {
            appendField(out, (long long)(k * 15 + i % 15));
            appendField(out, w[k] / sum);
            for (int c = 0; c < 3; ++c) appendField(out, unit(rng));
        }
        appendField(out, positive(rng));
        appendField(out, positive(rng));
        out += '\n';
    }
    for (int r = 0; r + 1 < rows; ++r)
        for (int c = 0; c + 1 < side; ++c) {
            const int a = r * side + c, b = a + 1, d = a + side, e = d + 1;
            out +=
                "3 " + std::to_string(a) + ' ' + std::to_string(b) + ' ' + std::to_string(e) + '\n';
            out +=
                "3 " + std::to_string(a) + ' ' + std::to_string(e) + ' ' + std::to_string(d) + '\n';
        }
    return out;
}

std::string makeAnimation(size_t targetBytes, int joints) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const int frames = int(targetBytes / 90 / size_t(joints)) + 1;
    std::string out = std::to_string(frames) + " " + std::to_string(joints) + "\n";
    for (int i = 0; i < frames * joints; ++i) {
        glm::quat q = glm::normalize(glm::quat(unit(rng), unit(rng), unit(rng), unit(rng)));
        appendNumber(out, unit(rng));
        for (float x : {unit(rng), unit(rng), q.x, q.y, q.z, q.w}) appendField(out, x);
        out += '\n';
    }
    return out;
}

template <class F>
double bestSeconds(int runs, F&& parse) {
    double best = 1e30;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        if (!parse()) {
            std::fprintf(stderr, "parse failed\n");
            std::exit(1);
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (s < best) best = s;
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    const size_t megabytes = argc > 1 ? size_t(std::atoi(argv[1])) : 60;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    const std::string mesh = makeBasemesh(megabytes << 20);
    const std::string anim = makeAnimation(20u << 20, 62);
    const double mb = double(mesh.size()) / 1e6, amb = double(anim.size()) / 1e6;

    const double tm = bestSeconds(runs, [&] {
        core::Report report;
        return core::io::readBasemesh(mesh, "bench.basemesh", 62, report).has_value();
    });
    std::printf("basemesh:  %.1f MB, best of %d: %.3f s, %.1f MB/s\n", mb, runs, tm, mb / tm);
    const double ta = bestSeconds(runs, [&] {
        core::Report report;
        return core::io::readAnimation(anim, "bench.animation", "bench", 62, report).has_value();
    });
    std::printf("animation: %.1f MB, best of %d: %.3f s, %.1f MB/s\n", amb, runs, ta, amb / ta);
    return 0;
}
