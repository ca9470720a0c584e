// libFuzzer target for import::importScene() on glTF 2.0 text: the bytes are written to
// fuzz.gltf in a private folder (the importer reads glTF samplers from the file itself, so it
// needs a path) and imported with the options the app uses. The result must be all or
// nothing: a scene and no error, or nullopt and at least one error; every message within
// core::Report's bounds. An accepted scene must hold a valid character (skeleton tables,
// finite unit bind pose, finite mesh, weights summing to 1, joints in range) or a valid
// animation skeleton, and clips of the skeleton's joint count whose timing is sane and whose
// samples are finite wherever float range allows. Assimp is not instrumented; see
// docs/core.md (Fuzzing) for what it does with some inputs.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "fuzz/character_checks.h"
#include "fuzz/clip_checks.h"
#include "import/import_scene.h"

// Assimp 5.2.5's glTF importer leaks (inside its own code) when two nodes show one skinned mesh
// (fuzz/corpus/fuzz_import_gltf/matrix_scale.gltf: 2.3 KB); Assimp is not ours, so leaks are
// suppressed inside libassimp and only there (as in tests/import/tst_import_errors.cpp).
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libassimp.so\n";
}

namespace {

// Larger inputs only slow every execution down (libFuzzer's -max_len is set to the same).
constexpr std::size_t kMaxInput = 65536;
// What boundedMessage() may add to kMaxMessageBytes: "… (N more bytes)".
constexpr std::size_t kMessageSlack = 40;

// The folder the input is written to: made once per process (mkdtemp), in memory when
// /dev/shm exists, removed at exit.
const std::filesystem::path& inputPath() {
    static const std::filesystem::path path = [] {
        std::string pattern =
            std::filesystem::is_directory("/dev/shm")
                ? "/dev/shm/skinspect-fuzz-XXXXXX"
                : (std::filesystem::temp_directory_path() / "skinspect-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) {
            std::perror("fuzz_import_gltf: mkdtemp");
            std::abort();
        }
        static const std::filesystem::path dir = pattern;
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        });
        return dir / "fuzz.gltf";
    }();
    return path;
}

void writeInput(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(inputPath().c_str(), "wb");
    FUZZ_CHECK(f != nullptr, "cannot write the input file");
    FUZZ_CHECK(std::fwrite(data, 1, size, f) == size && std::fclose(f) == 0,
               "cannot write the input file");
}

// The app's options (ui/internal/import_loading.cpp), and two variants picked by the input
// length, so that the seeds stay plain glTF and one more byte of whitespace switches.
// (`::import`: clang-format 14 takes a line that starts with `import` for a C++20 import.)
::import::ImportOptions optionsFor(std::size_t size) {
    import::ImportOptions options;
    options.maxInfluences = core::kSeedInfluences;
    options.convertToYUp = true;
    if (size % 4 == 2) options.keyRate = import::kDefaultClipKeyRate;
    if (size % 4 == 3) {
        options.maxInfluences = core::kMaxInfluences;
        options.triangulate = true;
    }
    return options;
}

bool bounded(const std::string& text) {
    return text.size() <= core::kMaxMessageBytes + kMessageSlack &&
           std::count(text.begin(), text.end(), '\n') <= core::kMaxMessageLines;
}

void checkReport(const core::Report& report) {
    for (const core::Diagnostic& d : report.items())
        FUZZ_CHECK(bounded(d.message) && bounded(d.file), "a diagnostic exceeds the bounds");
}

// Sentences of the structured report are shown like messages (CLI `check`, the UI).
void checkImportReport(const import::ImportReport& r) {
    for (const std::string& s : r.approximations) FUZZ_CHECK(bounded(s), "unbounded approximation");
    for (const std::string& s : r.formatNotes) FUZZ_CHECK(bounded(s), "unbounded format note");
    FUZZ_CHECK(bounded(r.axisNote) && bounded(r.texture), "unbounded axis or texture note");
}

void checkCharacter(const core::Character& c) {
    fuzz::checkHierarchy(c.skeleton);
    FUZZ_CHECK(c.bindPoseSource == core::BindPoseSource::Imported, "bind pose source");
    FUZZ_CHECK(c.bindPose.jointCount() == c.skeleton.jointCount(), "bind pose size");
    FUZZ_CHECK(!c.bindPose.hasScale() || int(c.bindPose.scales.size()) == c.skeleton.jointCount(),
               "bind pose scale table size");
    FUZZ_CHECK(fuzz::finitePose(c.bindPose) && fuzz::unitOrientations(c.bindPose),
               "bind pose not finite and unit");
    fuzz::checkMesh(c.mesh);
    FUZZ_CHECK(c.mesh.jointCountUsed() <= c.skeleton.jointCount(), "mesh uses absent joints");
    for (const core::Influence& in : c.mesh.influences())
        FUZZ_CHECK(in.weight == 0.0f || int(in.joint) < c.skeleton.jointCount(),
                   "influence joint out of range");
}

// Whether float range alone guarantees finite samples: every translation and scale (rest,
// keys, tangents times the clip's length) below B, and B to the power of the hierarchy's
// depth (what forward kinematics multiplies) well inside float.
bool withinFloatRange(const core::Animation& clip) {
    double largest = 1.0;
    auto take = [&](const glm::dvec3& v) {
        for (int i = 0; i < 3; ++i) largest = std::max(largest, std::abs(v[i]));
    };
    const auto nodes = clip.nodes();
    std::vector<int> depth(nodes.size(), 1);
    bool cubic = false;
    for (size_t i = 0; i < nodes.size(); ++i) {
        const core::ClipNode& n = nodes[i];
        if (n.parent >= 0 && size_t(n.parent) < i) depth[i] = depth[size_t(n.parent)] + 1;
        take(n.rest.translation);
        take(n.rest.scale);
        for (const glm::dvec3& v : n.translation.values) take(v);
        for (const glm::dvec3& v : n.scale.values) take(v);
        for (const auto* interp :
             {&n.translation.interpolation, &n.scale.interpolation, &n.rotation.interpolation})
            cubic = cubic || *interp == core::ChannelInterpolation::CubicSpline;
    }
    if (!std::isfinite(largest)) return false;
    if (cubic) largest *= std::max(1.0, clip.duration(true));
    const int deepest = nodes.empty() ? 1 : *std::max_element(depth.begin(), depth.end());
    return double(deepest) * std::log10(largest) + std::log10(double(deepest)) < 30.0;
}

void checkClips(const import::ImportedScene& scene) {
    FUZZ_CHECK(scene.clips.size() == scene.report.clips.size(), "one clip report per clip");
    std::set<std::string> names;
    for (size_t i = 0; i < scene.clips.size(); ++i) {
        const core::Animation& clip = scene.clips[i];
        FUZZ_CHECK(clip.jointCount() == scene.skeleton().jointCount(),
                   "a clip of another joint count");
        FUZZ_CHECK(names.insert(clip.name()).second, "clip names are not unique");
        FUZZ_CHECK(scene.report.clips[i].keyCount == clip.frameCount(), "clip report key count");
        fuzz::checkClipTiming(clip);
        fuzz::sampleEverywhere(clip, withinFloatRange(clip));
    }
}

void checkTexture(const import::ImportedTexture& t) {
    const int parts = int(!t.file.empty()) + int(!t.encoded.empty()) + int(!t.rgba.empty());
    FUZZ_CHECK(parts == 1, "a texture is not exactly one of file, encoded and rgba");
    if (!t.rgba.empty())
        FUZZ_CHECK(
            t.width > 0 && t.height > 0 && t.rgba.size() == size_t(t.width) * size_t(t.height) * 4,
            "rgba texture size");
}

void checkScene(const import::ImportedScene& scene) {
    checkImportReport(scene.report);
    if (scene.character) {
        checkCharacter(*scene.character);
        FUZZ_CHECK(scene.animationSkeleton.jointCount() == 0, "both a character and a skeleton");
    } else {
        fuzz::checkHierarchy(scene.animationSkeleton);
        FUZZ_CHECK(scene.animationRestPose.jointCount() == scene.animationSkeleton.jointCount(),
                   "rest pose size");
        FUZZ_CHECK(fuzz::finitePose(scene.animationRestPose), "non-finite rest pose");
        FUZZ_CHECK(!scene.clips.empty(), "neither a character nor a clip");
    }
    checkClips(scene);
    if (scene.texture) checkTexture(*scene.texture);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > kMaxInput) return 0;
    writeInput(data, size);
    core::Report report;
    const auto scene = import::importScene(inputPath(), optionsFor(size), report);
    FUZZ_CHECK(scene.has_value() != report.hasErrors(), "result and report disagree");
    checkReport(report);
    if (scene) checkScene(*scene);
    return 0;
}
