// skinspect-cli skin --mesh M --anim A --time T [--backend NAME] [--once] [--nearest]
//                    --out OUT.obj
// Writes the mesh deformed at clip time T (seconds from the clip's start) as OBJ with
// normals. Without --anim the bind pose is used.

#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/loaded_files.h"
#include "app/cli/options.h"
#include "core/io/animation_io.h"
#include "core/io/obj_writer.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"
#if SKIN_HAVE_RENDER
#include "app/cli/gl_session.h"
#include "render/gpu_backends.h"
#include "render/offscreen.h"
#endif

namespace cli {
namespace {

constexpr const char* kUsage =
    "usage: skinspect-cli skin --mesh M [--anim A] [--time T] [--backend NAME] [--once] "
    "[--nearest] --out OUT.obj\n";

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-cli skin: %s\n", message.c_str());
    return 2;
}

// The CPU backends, plus the GPU ones when the CLI is built with render/.
core::BackendRegistry backendRegistry() {
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
#if SKIN_HAVE_RENDER
    render::registerGpuBackends(registry);
#endif
    return registry;
}

}  // namespace

int runSkin(const std::vector<std::string>& args) {
    const Options o = parseOptions(args, {"mesh", "anim", "time", "backend", "out"}, {"once", "nearest"});
    if (!o.error.empty()) return fail(o.error + "\n" + kUsage);
    if (!o.value("mesh") || !o.value("out")) return fail(std::string("--mesh and --out are required\n") + kUsage);
    std::string error;
    const double time = o.number("time", error).value_or(0.0);
    if (!error.empty()) return fail(error);

    core::Report report;
    std::optional<core::Character> character = core::loadCharacter(*o.value("mesh"), report);
    if (!character) return fail(report.text());

    core::Pose pose = character->bindPose;
    std::string what = "bind pose";
    if (const auto animPath = o.value("anim")) {
        std::optional<core::Animation> anim =
            core::io::readAnimationFile(*animPath, character->skeleton.jointCount(), report);
        if (!anim || !core::checkAnimationFits(*character, *anim, *animPath, report))
            return fail(report.text());
        core::SampleOptions options;
        options.looping = !o.has("once");
        options.interpolation = o.has("nearest") ? core::Interpolation::Nearest : core::Interpolation::Slerp;
        core::sample(*anim, time, options, pose);
        what = "'" + anim->name() + "' at " + std::to_string(time) + " s";
    }

    const core::BackendRegistry registry = backendRegistry();
    const std::string backendName = o.value("backend").value_or("cpu-lbs-seed");
#if SKIN_HAVE_RENDER
    // GPU backends skin in the current OpenGL context: make one first (it must outlive the
    // backend, hence declared before it).
    std::unique_ptr<render::OffscreenContext> context;
    if (const core::BackendInfo* info = registry.find(backendName);
        info && info->device == core::SkinningDevice::Gpu) {
        context = makeOffscreenContext(error);
        if (!context) return fail(error);
    }
#endif
    std::unique_ptr<core::SkinningBackend> backend = registry.create(backendName);
    if (!backend) {
        std::string names;
        for (const core::BackendInfo& info : registry.list()) names += " " + info.name;
        return fail("unknown backend '" + backendName + "' (available:" + names + ")");
    }
    if (!backend->prepare(*character, report)) return fail(report.text());
    const size_t count = static_cast<size_t>(character->mesh.vertexCount());
    std::vector<glm::vec3> positions(count), normals(count);
    if (!backend->skin(pose, positions, normals)) return fail("backend " + backendName + " failed to skin");
    const std::string comment = "skinspect: " + character->name + ", " + what + ", backend " + backendName;
    if (!core::io::writeObjFile(*o.value("out"), character->mesh, positions, normals, comment, report))
        return fail(report.text());
    std::printf("wrote %s: %zu vertices, %s, backend %s\n", o.value("out")->c_str(), count,
                what.c_str(), backendName.c_str());
    return 0;
}

int runBackends(const std::vector<std::string>&) {
    const core::BackendRegistry registry = backendRegistry();
    for (const core::BackendInfo& info : registry.list())
        std::printf("%-16s %-4s %-16s %s\n", info.name.c_str(), core::toString(info.device),
                    core::toString(info.method), info.description.c_str());
    return 0;
}

}  // namespace cli
