// skinspect-cli convert IN OUT: reads IN with full validation and writes it normalised
// (weights renormalised, quaternions unit, shortest float form) in the format OUT's
// extension names. The seed formats map one to one: a .basemesh is written as .basemesh
// (with its .skeleton beside OUT when IN had one), a .skeleton as .skeleton, an
// .animation as .animation. An imported file (glTF, FBX, ...) with OUT a .basemesh is
// exported whole: the mesh, its .skeleton with the bind pose, and one .animation per clip
// beside OUT (core/io/character_io.h).

#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/loaded_files.h"
#include "app/cli/options.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"
#include "core/io/character_io.h"
#include "core/io/skeleton_io.h"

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

}  // namespace

int runConvert(const std::vector<std::string>& args) {
    const Options o = parseOptions(args, {}, {});
    if (!o.error.empty() || o.positional.size() != 2) {
        std::fprintf(stderr, "usage: skinspect-cli convert IN OUT\n%s\n", o.error.c_str());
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
