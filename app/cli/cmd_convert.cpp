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

#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/loaded_files.h"
#include "app/cli/options.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"
#include "core/io/character_io.h"
#include "core/io/skeleton_io.h"
#if SKIN_HAVE_IMPORT
#include "import/export_gltf.h"
#endif

namespace cli {
namespace {

bool writeCharacter(const core::Character& c, const std::filesystem::path& out, core::Report& report) {
    if (!core::io::writeBasemeshFile(out, c.mesh, report)) return false;
    if (c.skeleton.isFlat()) return true;  // nothing beside the input to carry over
    return core::io::writeSkeletonFile(core::skeletonPathFor(out), c.skeleton, &c.bindPose, report);
}

// An imported character and its clips, written as seed files.
int exportImported(const std::string& in, const std::string& out) {
    std::vector<LoadedFile> files = loadFiles({in});
    LoadedFile& f = files.front();
    if (!f.character) {
        if (f.ok()) f.report.error(in, 0, "the file holds no skinned mesh to write as a .basemesh");
        std::fprintf(stderr, "%s", f.report.text().c_str());
        return 2;
    }
    std::vector<std::filesystem::path> written;
    const bool ok = core::io::writeSeedCharacter(out, *f.character, f.clips, f.report, &written);
    std::fprintf(ok ? stdout : stderr, "%s", f.report.text().c_str());
    if (!ok) return 2;
    for (const std::filesystem::path& p : written) std::printf("wrote %s\n", p.string().c_str());
    return 0;
}

#if SKIN_HAVE_IMPORT
// A character and its clips (the file's own, then seed animations) as glTF 2.0.
int exportGltf(const std::vector<std::string>& inputs, const std::string& out) {
    if (kindOf(inputs.front()) != FileKind::Mesh && kindOf(inputs.front()) != FileKind::Imported) {
        std::fprintf(stderr, "skinspect-cli convert: %s is not a character (.basemesh or an imported scene)\n",
                     inputs.front().c_str());
        return 2;
    }
    for (size_t i = 1; i < inputs.size(); ++i)
        if (kindOf(inputs[i]) != FileKind::Animation) {
            std::fprintf(stderr, "skinspect-cli convert: %s: only seed .animation files can be added to the export\n",
                         inputs[i].c_str());
            return 2;
        }
    std::vector<LoadedFile> files = loadFiles(inputs);
    core::Report report;
    for (const LoadedFile& f : files) report.append(f.report);
    LoadedFile& first = files.front();
    bool ok = first.character.has_value();
    if (!first.character && first.ok()) report.error(inputs.front(), 0, "the file holds no skinned mesh to export");
    std::vector<core::Animation> clips = std::move(first.clips);
    for (size_t i = 1; i < files.size(); ++i) {
        ok = ok && files[i].animation;
        if (files[i].animation) clips.push_back(std::move(*files[i].animation));
    }
    ok = ok && import::exportGltf(out, *first.character, clips, report);
    std::fprintf(ok ? stdout : stderr, "%s", report.text().c_str());
    if (!ok) return 2;
    std::printf("wrote %s (%d joints, %d vertices, %zu clips)\n", out.c_str(), first.character->skeleton.jointCount(),
                first.character->mesh.vertexCount(), clips.size());
    return 0;
}
#endif

}  // namespace

int runConvert(const std::vector<std::string>& args) {
    const Options o = parseOptions(args, {}, {});
    if (o.error.empty() && o.positional.size() >= 2) {
        // Every file convert may write: OUT, the .skeleton beside a .basemesh, a .gltf's .bin.
        const std::filesystem::path out = o.positional.back();
        std::vector<std::filesystem::path> outputs{out, core::skeletonPathFor(out),
                                                   std::filesystem::path(out).replace_extension(".bin")};
        const std::vector<std::filesystem::path> inputs(o.positional.begin(), o.positional.end() - 1);
        if (const std::string clash = overwritesAnInput(outputs, inputs); !clash.empty()) {
            std::fprintf(stderr, "skinspect-cli convert: %s\n", clash.c_str());
            return 2;
        }
    }
#if SKIN_HAVE_IMPORT
    if (o.error.empty() && o.positional.size() >= 2 && import::isGltfExportPath(o.positional.back()))
        return exportGltf({o.positional.begin(), o.positional.end() - 1}, o.positional.back());
#endif
    if (!o.error.empty() || o.positional.size() != 2) {
        std::fprintf(stderr, "usage: skinspect-cli convert IN OUT\n"
                             "       skinspect-cli convert IN [ANIM.animation...] OUT.gltf|OUT.glb\n%s\n",
                     o.error.c_str());
        return 2;
    }
    const std::string& in = o.positional[0];
    const std::string& out = o.positional[1];
    if (kindOf(in) == FileKind::Imported && kindOf(out) == FileKind::Mesh) return exportImported(in, out);
    if (kindOf(in) != kindOf(out) || kindOf(out) == FileKind::Unknown) {
        std::fprintf(stderr,
                     "skinspect-cli convert: cannot convert %s to %s: both must be the same "
                     "seed format (.basemesh, .skeleton or .animation)\n",
                     in.c_str(), out.c_str());
        return 2;
    }
    std::vector<LoadedFile> files = loadFiles({in});
    LoadedFile& f = files.front();
    bool ok = f.ok();
    if (f.character) ok = writeCharacter(*f.character, out, f.report);
    if (f.skeleton) {
        const core::Pose* bind = f.skeleton->bindPose ? &*f.skeleton->bindPose : nullptr;
        ok = core::io::writeSkeletonFile(out, f.skeleton->skeleton, bind, f.report);
    }
    if (f.animation) ok = core::io::writeAnimationFile(out, *f.animation, f.report);
    std::fprintf(ok ? stdout : stderr, "%s", f.report.text().c_str());
    if (!ok) return 2;
    std::printf("wrote %s\n", out.c_str());
    return 0;
}

}  // namespace cli
