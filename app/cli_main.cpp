// skinspect-cli: inspect, validate, deform and convert skinned characters from a shell. The
// commands are app/cli/cmd_*.cpp (commands.h); each parses its own arguments and has its own
// --help (command_line.h). This file dispatches to them and prints the overview.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/suggest.h"
#include "app/cli/text_layout.h"
#include "core/io/atomic_file.h"
#include "core/simd/kernel_target.h"
#if SKIN_HAVE_IMPORT
#include "import/import_scene.h"
#endif

namespace {

constexpr std::size_t kHelpWidth = 80;
constexpr std::size_t kCommandColumn = 12;  // where the commands' summaries start

// `text` wrapped to the help's width from `column` on, its lines after the first indented
// to that column.
std::string hanging(const std::string& text, std::size_t column) {
    std::string out;
    for (const char c : cli::wrapText(text, kHelpWidth - column))
        out += c == '\n' ? "\n" + std::string(column, ' ') : std::string(1, c);
    return out;
}

std::string commandList() {
    std::string text = "Commands:\n";
    for (const cli::Command& command : cli::allCommands()) {
        const cli::CommandSpec& spec = command.spec();
        std::string name = "  " + spec.name;
        name.resize(std::max(name.size() + 1, kCommandColumn), ' ');
        text += name + hanging(spec.summary, kCommandColumn) + "\n";
    }
    return text;
}

#if SKIN_HAVE_IMPORT
// The formats worth naming, each with its extensions, as far as this build's Assimp reads
// them; then every extension it reads.
std::string importedFormats() {
    struct Named {
        const char* name;
        std::vector<std::string> extensions;
    };
    const std::vector<Named> named{{"glTF 2.0", {"gltf", "glb"}},
                                   {"FBX", {"fbx"}},
                                   {"COLLADA", {"dae"}},
                                   {"DirectX", {"x"}},
                                   {"MD5", {"md5mesh", "md5anim"}},
                                   {"SMD", {"smd"}},
                                   {"BVH", {"bvh"}},
                                   {"Half-Life MDL", {"mdl"}}};
    const std::vector<std::string> all = import::supportedExtensions();
    auto reads = [&](const std::string& ext) {
        return std::binary_search(all.begin(), all.end(), ext);
    };
    std::string text;
    for (const Named& format : named) {
        std::string extensions;
        for (const std::string& ext : format.extensions)
            if (reads(ext)) extensions += (extensions.empty() ? "." : ", .") + ext;
        if (!extensions.empty())
            text += (text.empty() ? "" : ", ") + std::string(format.name) + " (" + extensions + ")";
    }
    text +=
        "; static meshes (OBJ, 3DS, ...) follow their nodes rigidly. Every extension this build "
        "reads: ";
    for (std::size_t i = 0; i < all.size(); ++i) text += (i ? ", ." : ".") + all[i];
    return text + ".";
}
#endif

std::string formatList() {
    std::string text =
        "Files (FILE, --mesh, --anim, IN):\n"
        "  seed      " +
        hanging(".basemesh (the .skeleton beside it is read too), .skeleton, .animation",
                kCommandColumn) +
        "\n";
#if SKIN_HAVE_IMPORT
    text += "  imported  " + hanging(importedFormats(), kCommandColumn) + "\n";
    text += "  written   " +
            hanging(
                "convert: the seed formats, and glTF 2.0 (.gltf, .glb); skin: .obj"
#if SKIN_HAVE_RENDER
                "; render: .png"
#endif
                ,
                kCommandColumn) +
            "\n";
#else
    text += "  (this build imports no other format: it was built without Assimp)\n";
#endif
    return text;
}

std::string topLevelHelp() {
    return "skinspect-cli " SKIN_VERSION
           ": inspect skinned characters and their animations.\n"
           "\n"
           "usage: skinspect-cli COMMAND [ARGS]\n"
           "       skinspect-cli COMMAND --help      the command's usage and options (also: "
           "help COMMAND)\n"
           "       skinspect-cli --version\n"
           "\n" +
           commandList() + "\n" + formatList() +
           "\n"
           "Environment: SKINSPECT_SIMD=TARGET runs the CPU kernels on that SIMD target (AVX2\n"
           "on an AVX-512 machine, ...) for every command; a name this CPU lacks is a warning\n"
           "(the best target runs), for bench an error. bench --simd overrides it.\n";
}

const cli::Command* findCommand(const std::string& name) {
    for (const cli::Command& command : cli::allCommands())
        if (command.spec().name == name) return &command;
    return nullptr;
}

int unknownCommand(const std::string& name) {
    std::vector<std::string> names;
    for (const cli::Command& command : cli::allCommands()) names.push_back(command.spec().name);
    std::fprintf(stderr,
                 "skinspect-cli: unknown command '%s'%s\n"
                 "usage: skinspect-cli COMMAND [ARGS] (skinspect-cli --help lists the commands)\n",
                 name.c_str(), cli::didYouMean(name, names).c_str());
    return 2;
}

// `skinspect-cli help [COMMAND]`.
int help(const std::vector<std::string>& args) {
    if (args.empty()) {
        std::fputs(topLevelHelp().c_str(), stdout);
        return 0;
    }
    const cli::Command* command = findCommand(args.front());
    if (!command) return unknownCommand(args.front());
    std::fputs(cli::commandHelp(command->spec()).c_str(), stdout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    core::io::ignoreFileSizeSignal();  // past `ulimit -f` a write fails with EFBIG, and is reported
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::fputs(topLevelHelp().c_str(), stderr);
        return 2;
    }
    const cli::TopLevelArgs top = cli::parseTopLevel(args);
    if (!top.error.empty()) {
        std::fprintf(stderr, "skinspect-cli: %s\n(skinspect-cli --help lists the commands)\n",
                     top.error.c_str());
        return 2;
    }
    if (top.version) {
        std::printf("skinspect-cli %s\n", SKIN_VERSION);
        return 0;
    }
    if (top.help) return help({});
    if (top.command.empty()) {  // only "--"
        std::fputs(topLevelHelp().c_str(), stderr);
        return 2;
    }
    if (top.command == "help") return help(top.commandArgs);
    const cli::Command* command = findCommand(top.command);
    if (!command) return unknownCommand(top.command);
    // bench's figures depend on the target, so it refuses a bad name; elsewhere it only
    // changes speed, so the command runs on the best target.
    const bool bench = top.command == "bench";
    if (std::string error; !core::simd::applyKernelTargetFromEnvironment(&error)) {
        std::fprintf(stderr, "skinspect-cli: %s%s\n", error.c_str(),
                     bench ? "" : "; running the best target");
        if (bench) return 2;
    }
    return command->run(top.commandArgs);
}
