#pragma once
// A command's arguments parsed by CLI11 against its CommandSpec (options.h), and what is
// printed around that: the command's --help, and usage errors that name the closest known
// option ("did you mean").

#include <optional>
#include <string>
#include <vector>

#include "app/cli/options.h"

namespace cli {

// Parses `args` (those after the command's name) into `options`. Returns an exit code when
// the command line was dealt with here: 0 after printing the command's help on stdout
// (--help or -h anywhere), 2 after printing a usage error (usageError()): an unknown option,
// which names the closest known one; a valued option without its value, or given twice (the
// last one silently winning would hide a mistake). nullopt when the command is to run.
// Positional arguments, and any that follow "--", land in options.positional in order.
std::optional<int> parseCommandLine(const CommandSpec& spec, const std::vector<std::string>& args,
                                    Options& options);

// The arguments before the command, parsed by CLI11 up to the first positional one (the
// command's name): --help / -h, --version; `error` names an unknown option, with the
// closest known one.
struct TopLevelArgs {
    bool help = false;
    bool version = false;
    std::string command;                   // empty when none was given
    std::vector<std::string> commandArgs;  // everything after it, as given
    std::string error;
};
TopLevelArgs parseTopLevel(const std::vector<std::string>& args);

// What `skinspect-cli NAME --help` prints: the summary, the usage, the arguments and every
// option with its help, then the notes.
std::string commandHelp(const CommandSpec& spec);

// The usage lines as the help prints them: "usage: " before the first line, the others
// indented to match.
std::string usageText(const CommandSpec& spec);

// Prints "skinspect-cli NAME: MESSAGE", the usage and a pointer to --help on stderr;
// returns 2, the exit code of usage errors.
int usageError(const CommandSpec& spec, const std::string& message);

}  // namespace cli
