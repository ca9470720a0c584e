#pragma once
// Minimal command-line parsing for skinspect-cli: `--name value` options, `--flag`
// switches and positional arguments, with errors reported instead of thrown.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cli {

// The error when the command writes `outputs` and one of them is one of `inputs` (the same
// file, also through a link); for a .basemesh input the .skeleton beside it counts too.
// Empty when none is.
std::string overwritesAnInput(const std::vector<std::filesystem::path>& outputs,
                              const std::vector<std::filesystem::path>& inputs);

struct Options {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values;  // --name value
    std::set<std::string> flags;                // --flag
    std::string error;                          // non-empty when parsing failed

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

// Parses args; `valued` lists the options that take a value, `switches` the flags.
// Unknown options, missing values and a valued option given twice set Options::error.
Options parseOptions(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& switches);

}  // namespace cli
