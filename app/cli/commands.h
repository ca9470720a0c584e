#pragma once
// skinspect-cli subcommands. Each takes the arguments after its name and returns the
// process exit code; output goes to stdout, errors to stderr. Each has its command line
// (options.h: what it accepts, what its --help prints) beside it.

#include <string>
#include <vector>

#include "app/cli/options.h"
#include "core/skinning_backend.h"

namespace cli {

// Every backend the CLI can run: render::allBackends() when built with render/, else the
// core's CPU backends.
const core::BackendRegistry& backendRegistry();

const CommandSpec& infoCommand();
int runInfo(const std::vector<std::string>& args);
const CommandSpec& checkCommand();
int runCheck(const std::vector<std::string>& args);
const CommandSpec& skinCommand();
int runSkin(const std::vector<std::string>& args);
const CommandSpec& convertCommand();
int runConvert(const std::vector<std::string>& args);
const CommandSpec& backendsCommand();
int runBackends(const std::vector<std::string>& args);
// Two backends' deformations of one character apart, at a time or over a clip
// (core/analysis/clip_scan.h); GPU backends too when built with render/.
const CommandSpec& compareCommand();
int runCompare(const std::vector<std::string>& args);
// Times the skinning backends (core/benchmark_runner.h); GPU ones too when built with render/.
const CommandSpec& benchCommand();
int runBench(const std::vector<std::string>& args);
// Built only with render/ (SKIN_HAVE_RENDER): offscreen OpenGL render to an image.
const CommandSpec& renderCommand();
int runRender(const std::vector<std::string>& args);

// One command: its command line and what runs it.
struct Command {
    const CommandSpec& (*spec)();
    int (*run)(const std::vector<std::string>& args);
};

// Every command of this build, in the order the top-level help lists them.
const std::vector<Command>& allCommands();

}  // namespace cli
