// skinspect-cli convert IN OUT: reads IN with full validation and writes it normalised
// (weights renormalised, quaternions unit, shortest float form) in the format OUT's
// extension names. The seed formats map one to one: a .basemesh is written as .basemesh
// (with its .skeleton beside OUT when IN had one), a .skeleton as .skeleton, an
// .animation as .animation. An imported file (glTF, FBX, ...) with OUT a .basemesh is
// exported whole: the mesh, its .skeleton with the bind pose, and one .animation per clip
// beside OUT (core/io/character_io.h).
//
// skinspect-cli convert IN [ANIM.animation...] OUT.gltf|OUT.glb: a character (a seed
// .basemesh or an imported file) with its clips (an imported file's own, then the seed
// animations named) written as glTF 2.0 through Assimp's exporter (import/export_gltf.h).
//
// --rate R (key frames per second, > 0): every clip written as .animation holds the clip's
// world poses sampled every 1 / R seconds over its played-once duration, the last key
// included (core::resampleToWorldKeys, local interpolation). Without it a seed clip is
// written as it is and any other clip (an imported one: its channels keep their own key
// times) is sampled at its keyRate().

#include <algorithm>
#include <cstdio>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/loaded_files.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"
#include "core/io/character_io.h"
#include "core/io/skeleton_io.h"
#include "core/sampling.h"
#if SKIN_HAVE_IMPORT
#include "import/export_gltf.h"
#endif

namespace cli {
namespace {

// The most joint poses (keys x joints) a converted clip may hold: 2.8 GB of poses.
constexpr double kMaxConvertedPoses = 1e8;

bool writeCharacter(const core::Character& c, const std::filesystem::path& out,
                    core::Report& report) {
    if (!core::io::writeBasemeshFile(out, c.mesh, report)) return false;
    if (c.skeleton.isFlat()) return true;  // nothing beside the input to carry over
    return core::io::writeSkeletonFile(core::skeletonPathFor(out), c.skeleton, &c.bindPose, report);
}

// `clip` as a seed .animation holds it: unchanged when it is a seed clip at that rate (or
// no rate is asked for), else its world poses every 1 / rate s (rate 0: its keyRate()).
std::optional<core::Animation> seedClip(core::Animation clip, float rate,
                                        std::span<const int> parents, core::Report& report,
                                        const std::string& file) {
    if (clip.isSeedGrid() && (rate == 0.0f || rate == clip.keyRate())) return clip;
    const float every = rate > 0.0f ? rate : clip.keyRate();
    // The key count comes from the file's duration and rate (and --rate): checked in double,
    // before it becomes an integer or an allocation.
    const double keys = core::resampledKeyCount(clip, every);
    const double poses = keys * std::max(1, clip.jointCount());
    if (!(poses <= kMaxConvertedPoses)) {
        char numbers[160];
        std::snprintf(numbers, sizeof numbers,
                      "lasts %.4g s: at %.4g keys/s that is %.4g keys of %d joints, more than "
                      "%.3g joint poses",
                      clip.duration(false), double(every), keys, clip.jointCount(),
                      kMaxConvertedPoses);
        report.error(file, 0,
                     "clip '" + clip.name() + "' " + numbers + "; convert it with a lower --rate");
        return std::nullopt;
    }
    core::RawAnimation raw = core::resampleToWorldKeys(clip, every);
    return core::buildAnimation(std::move(raw), parents, report, file);
}

// An imported character and its clips, written as seed files.
int exportImported(const std::string& in, const std::string& out, float rate) {
    std::vector<LoadedFile> files = loadFiles({in});
    LoadedFile& f = files.front();
    if (!f.character) {
        if (f.ok()) f.report.error(in, 0, "the file holds no skinned mesh to write as a .basemesh");
        std::fprintf(stderr, "%s", f.report.text().c_str());
        return 2;
    }
    std::vector<core::Animation> clips;
    for (core::Animation& clip : f.clips) {
        std::optional<core::Animation> seed =
            seedClip(std::move(clip), rate, f.character->skeleton.parents(), f.report, in);
        if (!seed) {
            std::fprintf(stderr, "%s", f.report.text().c_str());
            return 2;
        }
        clips.push_back(std::move(*seed));
    }
    std::vector<std::filesystem::path> written;
    const bool ok = core::io::writeSeedCharacter(out, *f.character, clips, f.report, &written);
    std::fprintf(ok ? stdout : stderr, "%s", f.report.text().c_str());
    if (!ok) return 2;
    for (const std::filesystem::path& p : written) std::printf("wrote %s\n", p.string().c_str());
    return 0;
}

#if SKIN_HAVE_IMPORT
// A character and its clips (the file's own, then seed animations) as glTF 2.0.
int exportGltf(const std::vector<std::string>& inputs, const std::string& out) {
    if (kindOf(inputs.front()) != FileKind::Mesh && kindOf(inputs.front()) != FileKind::Imported) {
        std::fprintf(
            stderr,
            "skinspect-cli convert: %s is not a character (.basemesh or an imported scene)\n",
            inputs.front().c_str());
        return 2;
    }
    for (size_t i = 1; i < inputs.size(); ++i)
        if (kindOf(inputs[i]) != FileKind::Animation) {
            std::fprintf(stderr,
                         "skinspect-cli convert: %s: only seed .animation files can be added to "
                         "the export\n",
                         inputs[i].c_str());
            return 2;
        }
    std::vector<LoadedFile> files = loadFiles(inputs);
    core::Report report;
    for (const LoadedFile& f : files) report.append(f.report);
    LoadedFile& first = files.front();
    bool ok = first.character.has_value();
    if (!first.character && first.ok())
        report.error(inputs.front(), 0, "the file holds no skinned mesh to export");
    std::vector<core::Animation> clips = std::move(first.clips);
    for (size_t i = 1; i < files.size(); ++i) {
        ok = ok && files[i].animation;
        if (files[i].animation) clips.push_back(std::move(*files[i].animation));
    }
    ok = ok && import::exportGltf(out, *first.character, clips, report);
    std::fprintf(ok ? stdout : stderr, "%s", report.text().c_str());
    if (!ok) return 2;
    std::printf("wrote %s (%d joints, %d vertices, %zu clips)\n", out.c_str(),
                first.character->skeleton.jointCount(), first.character->mesh.vertexCount(),
                clips.size());
    return 0;
}
#endif

}  // namespace

namespace {

// --rate: a finite number > 0, or 0 when not given. False with `error` set.
bool readRate(const Options& o, float& rate, std::string& error) {
    const std::optional<double> value = o.number("rate", error);
    rate = 0.0f;
    if (!error.empty()) return false;
    if (!value) return true;
    if (!(*value > 0.0 && *value <= 1e6)) {
        error =
            "--rate: expected key frames per second, > 0 and at most 1e6, got " + *o.value("rate");
        return false;
    }
    rate = static_cast<float>(*value);
    return true;
}

// OUT's files must not be any of the inputs. Empty when none is.
std::string outputClash(const Options& o) {
    // Every file convert may write: OUT, the .skeleton beside a .basemesh, a .gltf's .bin.
    const std::filesystem::path out = o.positional.back();
    std::vector<std::filesystem::path> outputs{
        out, core::skeletonPathFor(out), std::filesystem::path(out).replace_extension(".bin")};
    const std::vector<std::filesystem::path> inputs(o.positional.begin(), o.positional.end() - 1);
    return overwritesAnInput(outputs, inputs);
}

// IN and OUT of one seed format, normalised; an .animation resampled when `rate` > 0.
int convertSeedFile(const std::string& in, const std::string& out, float rate) {
    std::vector<LoadedFile> files = loadFiles({in});
    LoadedFile& f = files.front();
    bool ok = f.ok();
    if (f.character) ok = writeCharacter(*f.character, out, f.report);
    if (f.skeleton) {
        const core::Pose* bind = f.skeleton->bindPose ? &*f.skeleton->bindPose : nullptr;
        ok = core::io::writeSkeletonFile(out, f.skeleton->skeleton, bind, f.report);
    }
    if (f.animation) {
        std::optional<core::Animation> seed =
            seedClip(std::move(*f.animation), rate, {}, f.report, in);
        ok = seed && core::io::writeAnimationFile(out, *seed, f.report);
    }
    std::fprintf(ok ? stdout : stderr, "%s", f.report.text().c_str());
    if (!ok) return 2;
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-cli convert: %s\n", message.c_str());
    return 2;
}

}  // namespace

const CommandSpec& convertCommand() {
    static const CommandSpec spec {
        "convert",
            "rewrite a seed file normalised, or export a character with its clips to the seed "
            "formats"
#if SKIN_HAVE_IMPORT
            " or to glTF 2.0"
#endif
            ,
            "skinspect-cli convert [--rate R] IN OUT"
#if SKIN_HAVE_IMPORT
            "\nskinspect-cli convert IN [ANIM.animation...] OUT.gltf|OUT.glb"
#endif
            ,
            "FILE",
            "IN, then OUT. IN and OUT of one seed format (.basemesh, .skeleton, .animation): IN "
            "read with full validation and written normalised (weights renormalised, quaternions "
            "unit, shortest float form). An imported IN with OUT.basemesh: the mesh, its .skeleton "
            "and one .animation per clip beside OUT."
#if SKIN_HAVE_IMPORT
            " OUT.gltf or OUT.glb: the character (a .basemesh or an imported model) with its own "
            "clips and the ANIM files as glTF 2.0."
#endif
            ,
            {{"rate", "R",
              "Clips written as .animation hold their world poses every 1/R s (R key frames per "
              "second, > 0). Default: a seed clip as it is, another at its own key rate."}},
            "OUT is never one of the inputs (nor the .skeleton beside a .basemesh input)."
    };
    return spec;
}

int runConvert(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(convertCommand(), args, o))
        return *handled;
    if (o.positional.size() < 2) return usageError(convertCommand(), "expected IN and OUT");
    if (const std::string clash = outputClash(o); !clash.empty()) return fail(clash);
    float rate = 0.0f;
    std::string error;
    if (!readRate(o, rate, error)) return fail(error);
    const std::string& in = o.positional.front();
    const std::string& out = o.positional.back();
    // A .animation is written only from an .animation, or beside an imported character's mesh.
    const bool writesClips = kindOf(out) == FileKind::Animation ||
                             (kindOf(in) == FileKind::Imported && kindOf(out) == FileKind::Mesh);
#if SKIN_HAVE_IMPORT
    if (import::isGltfExportPath(out)) {
        if (rate > 0.0f)
            return fail(
                "--rate: glTF keeps each clip's own key times; it applies to .animation output");
        return exportGltf({o.positional.begin(), o.positional.end() - 1}, out);
    }
#endif
    if (o.positional.size() != 2) return usageError(convertCommand(), "expected IN and OUT");
    if (rate > 0.0f && !writesClips)
        return fail("--rate: only clips written as .animation are resampled; " + out +
                    " holds none");
    if (kindOf(in) == FileKind::Imported && kindOf(out) == FileKind::Mesh)
        return exportImported(in, out, rate);
    if (kindOf(in) != kindOf(out) || kindOf(out) == FileKind::Unknown)
        return fail("cannot convert " + in + " to " + out +
                    ": both must be the same seed format (.basemesh, .skeleton or .animation)");
    return convertSeedFile(in, out, rate);
}

}  // namespace cli
