#include "app/cli/options.h"

#include "core/character.h"
#include "core/io/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace cli {

std::string overwritesAnInput(const std::vector<std::filesystem::path>& outputs,
                              const std::vector<std::filesystem::path>& inputs) {
    std::vector<std::filesystem::path> all = inputs;
    for (const std::filesystem::path& in : inputs)
        if (in.extension() == ".basemesh") all.push_back(core::skeletonPathFor(in));
    for (const std::filesystem::path& out : outputs)
        if (core::io::isSameFile(out, all))
            return out.string() +
                   " is one of the input files: refusing to overwrite it (nothing was written)";
    return {};
}

std::optional<std::string> Options::value(const std::string& name) const {
    const auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

std::optional<double> Options::number(const std::string& name, std::string& err) const {
    const auto text = value(name);
    if (!text) return std::nullopt;
    double result = 0.0;
    const char* end = text->data() + text->size();
    const auto [ptr, ec] = std::from_chars(text->data(), end, result);
    if (ec != std::errc() || ptr != end || !std::isfinite(result)) {
        err = "--" + name + ": expected a number, got '" + *text + "'";
        return std::nullopt;
    }
    return result;
}

std::optional<double> Options::number(const std::string& name, double lo, double hi,
                                      std::string& err) const {
    const std::optional<double> result = number(name, err);
    if (!result || (*result >= lo && *result <= hi)) return result;
    char range[64];
    std::snprintf(range, sizeof range, "%g to %g", lo, hi);
    err = "--" + name + ": expected a number from " + range + ", got '" + *value(name) + "'";
    return std::nullopt;
}

std::optional<int> Options::integer(const std::string& name, int lo, int hi,
                                    std::string& err) const {
    const auto text = value(name);
    if (!text) return std::nullopt;
    int result = 0;
    const char* end = text->data() + text->size();
    const auto [ptr, ec] = std::from_chars(text->data(), end, result);
    if (ec != std::errc() || ptr != end || result < lo || result > hi) {
        err = "--" + name + ": expected a whole number from " + std::to_string(lo) + " to " +
              std::to_string(hi) + ", got '" + *text + "'";
        return std::nullopt;
    }
    return result;
}

}  // namespace cli
