#pragma once
// What skinspect-cli's commands take on their command line (OptionSpec, CommandSpec: CLI11
// parses against them and prints them as the command's --help, command_line.h) and what
// a parse gives the command (Options: the values as given, read through range-checked
// accessors).

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cli {

// One option of a command: `--name VALUE` when valueName is set, else a switch `--name`.
struct OptionSpec {
    const char* name;       // without the dashes: "time"
    const char* valueName;  // how --help shows the value ("T", "local|world"); null: a switch
    const char* help;       // one or more sentences; --help wraps them
};

// A command's command line, once: what it is parsed against and what its --help prints.
struct CommandSpec {
    std::string name;        // "info"
    std::string summary;     // one line, also in the top-level help
    std::string usage;       // the usage lines, each "skinspect-cli NAME ...": how options combine
    std::string positional;  // what --help calls the positional arguments ("FILE"); empty: none
    std::string positionalHelp;
    std::vector<OptionSpec> options;
    std::string notes;  // printed after the options (details, exit codes); may be empty
};

// The error when the command writes `outputs` and one of them is one of `inputs` (the same
// file, also through a link); for a .basemesh input the .skeleton beside it counts too.
// Empty when none is.
std::string overwritesAnInput(const std::vector<std::filesystem::path>& outputs,
                              const std::vector<std::filesystem::path>& inputs);

// A parsed command line. The values stay text as given: what a number must be (its range,
// whole or not) depends on the command, and the accessors below check it with messages
// that name the option and the value.
struct Options {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values;  // --name value
    std::set<std::string> flags;                // --flag

    bool has(const std::string& flag) const { return flags.count(flag) != 0; }
    std::optional<std::string> value(const std::string& name) const;
    // The value of --name parsed as a finite double; error set when malformed.
    std::optional<double> number(const std::string& name, std::string& error) const;
    // The same, also refused (error set, naming the range) outside lo..hi: a number that
    // goes on to a float or an integer must fit it (a float-to-integer conversion out of
    // range is undefined behaviour, not a large value).
    std::optional<double> number(const std::string& name, double lo, double hi,
                                 std::string& error) const;
    // The value of --name as a whole number in lo..hi ("2.5", "1e30" and "x" are errors).
    std::optional<int> integer(const std::string& name, int lo, int hi, std::string& error) const;
};

}  // namespace cli
