#include "app/cli/options.h"

#include <charconv>
#include <cmath>

namespace cli {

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

Options parseOptions(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& switches) {
    Options o;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() < 3 || a.rfind("--", 0) != 0) {
            o.positional.push_back(a);
            continue;
        }
        const std::string name = a.substr(2);
        if (switches.count(name)) {
            o.flags.insert(name);
        } else if (valued.count(name)) {
            if (i + 1 >= args.size()) {
                o.error = "option " + a + " needs a value";
                return o;
            }
            o.values[name] = args[++i];
        } else {
            o.error = "unknown option " + a;
            return o;
        }
    }
    return o;
}

}  // namespace cli
