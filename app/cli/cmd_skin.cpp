// skinspect-cli skin --mesh M [--anim A] [--clip NAME|INDEX] [--time T] [--backend NAME]
//                    [--once] [--nearest] [--interp local|world] [--blend CLIP2]
//                    [--blend-weight W] [--allow-partial] --out OUT.obj
// Writes the mesh deformed at clip time T (seconds from the clip's start) as OBJ with
// normals. M is a .basemesh or any file the importer reads; the clip comes from --anim, or
// from M itself (imported files), else the bind pose is used (scene_loading.h). A
// seed-formula backend (rigid, lbs-seed) refuses a clip that scales joints.

#include <cstdio>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/loaded_files.h"
#include "app/cli/scene_loading.h"
#include "app/cli/shared_options.h"
#include "app/cli/text_layout.h"
#include "core/io/obj_writer.h"
#include "core/skinning_backend.h"
#if SKIN_HAVE_RENDER
#include "app/cli/gl_session.h"
#include "render/gpu_backends.h"
#include "render/offscreen.h"
#endif

namespace cli {
namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-cli skin: %s\n", message.c_str());
    return 2;
}

}  // namespace

const core::BackendRegistry& backendRegistry() {
#if SKIN_HAVE_RENDER
    return render::allBackends();
#else
    static const core::BackendRegistry registry = [] {
        core::BackendRegistry r;
        core::registerCpuBackends(r);
        return r;
    }();
    return registry;
#endif
}

const CommandSpec& skinCommand() {
    static const CommandSpec spec{
        "skin",
        "the mesh deformed at a clip time, written as OBJ with normals",
        "skinspect-cli skin --mesh M [--anim A] [--clip NAME|INDEX] [--time T] [--backend NAME]\n"
        "                   [--once] [--nearest] [--interp local|world]\n"
        "                   [--blend CLIP2 [--blend-weight W]] [--allow-partial] --out OUT.obj",
        "",
        "",
        {kMeshOption,
         {"out", "OUT.obj", "The OBJ file to write (never one of the inputs)."},
         kAnimOption,
         kClipOption,
         kTimeOption,
         {"backend", "NAME",
          "The skinning backend (skinspect-cli backends lists them; default cpu-lbs-seed). A "
          "GPU one skins in an offscreen OpenGL context."},
         kOnceOption,
         kNearestOption,
         kInterpOption,
         kBlendOption,
         kBlendWeightOption,
         kAllowPartialOption},
        "Without a clip (no --anim, and none in the mesh file) the bind pose is written. The "
        "seed-formula backends (cpu-rigid, cpu-lbs-seed) refuse clips that scale joints."};
    return spec;
}

int runSkin(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(skinCommand(), args, o))
        return *handled;
    if (!o.value("mesh") || !o.value("out"))
        return usageError(skinCommand(), "--mesh and --out are required");
    if (!o.positional.empty())
        return usageError(skinCommand(), "unexpected argument '" + o.positional.front() + "'");
    std::vector<std::filesystem::path> inputs{*o.value("mesh")};
    for (const char* name : {"anim", "blend"})  // --blend may name a clip rather than a file
        if (const auto file = o.value(name)) inputs.push_back(*file);
    if (const std::string clash = overwritesAnInput({*o.value("out")}, inputs); !clash.empty())
        return fail(clash);
    std::string error;

    core::Report report;
    std::optional<LoadedCharacter> loaded = loadAnyCharacter(*o.value("mesh"), report);
    if (!loaded) return fail(report.text());
    const core::Character* character = &loaded->character;
    const core::BackendRegistry& registry = backendRegistry();
    const std::string backendName = o.value("backend").value_or("cpu-lbs-seed");
    const core::BackendInfo* info = registry.find(backendName);
    if (!info) {
        std::string names;
        for (const core::BackendInfo& b : registry.list()) names += " " + b.name;
        return fail("unknown backend '" + backendName + "' (available:" + names + ")");
    }
    core::Pose pose;
    std::string what;
    if (!choosePose(o, *loaded, pose, what, error, nullptr, info->module)) return fail(error);
    warnIfTimeUnused(o, what, "skin", "writing");

#if SKIN_HAVE_RENDER
    // GPU backends skin in the current OpenGL context: make one first (it must outlive the
    // backend, hence declared before it).
    std::unique_ptr<render::OffscreenContext> context;
    if (info->device == core::SkinningDevice::Gpu) {
        context = makeOffscreenContext(error);
        if (!context) return fail(error);
    }
#endif
    std::unique_ptr<core::SkinningBackend> backend = registry.create(backendName);
    if (!backend) return fail("backend " + backendName + " could not be created");
    if (!backend->prepare(*character, report)) return fail(report.text());
    const size_t count = static_cast<size_t>(character->mesh.vertexCount());
    std::vector<glm::vec3> positions(count), normals(count);
    if (!backend->skin(pose, positions, normals))
        return fail("backend " + backendName + " failed to skin");
    const std::string comment =
        "skinspect: " + character->name + ", " + what + ", backend " + backendName;
    if (!core::io::writeObjFile(*o.value("out"), character->mesh, positions, normals, comment,
                                report))
        return fail(report.text());
    std::printf("wrote %s: %zu vertices, %s, backend %s\n", o.value("out")->c_str(), count,
                what.c_str(), backendName.c_str());
    if (const std::size_t fallbacks = backend->lastFallbackCount())
        std::printf(
            "note: %zu vertices fell back to linear blend (their %s blend was degenerate)\n",
            fallbacks, backend->info().module->label);
    return 0;
}

const CommandSpec& backendsCommand() {
    static const CommandSpec spec{
        "backends",
        "the skinning backends: name, device, method and what each does",
        "skinspect-cli backends",
        "",
        "",
        {},
        "The names are what skin --backend, compare --a / --b, check --backend, bench "
        "--backends and render --backend take."};
    return spec;
}

int runBackends(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(backendsCommand(), args, o))
        return *handled;
    if (!o.positional.empty())
        return usageError(backendsCommand(), "unexpected argument '" + o.positional.front() + "'");
    TextTable table({{}, {}, {}, {}});
    for (const core::BackendInfo& info : backendRegistry().list())
        table.addRow({info.name, core::toString(info.device), core::toString(info.method()),
                      info.description});
    std::fputs(table.text().c_str(), stdout);
    return 0;
}

}  // namespace cli
