#pragma once
// skinspect-cli subcommands. Each takes the arguments after its name and returns the
// process exit code; output goes to stdout, errors to stderr.

#include <string>
#include <vector>

#include "core/skinning_backend.h"

namespace cli {

// Every backend the CLI can run: render::allBackends() when built with render/, else the
// core's CPU backends.
const core::BackendRegistry& backendRegistry();

int runInfo(const std::vector<std::string>& args);
int runCheck(const std::vector<std::string>& args);
int runSkin(const std::vector<std::string>& args);
int runConvert(const std::vector<std::string>& args);
int runBackends(const std::vector<std::string>& args);
// Two backends' deformations of one character apart, at a time or over a clip
// (core/analysis/clip_scan.h); GPU backends too when built with render/.
int runCompare(const std::vector<std::string>& args);
// Times the skinning backends (core/benchmark_runner.h); GPU ones too when built with render/.
int runBench(const std::vector<std::string>& args);
// Built only with render/ (SKIN_HAVE_RENDER): offscreen OpenGL render to an image.
int runRender(const std::vector<std::string>& args);

}  // namespace cli
