#include "core/clip_names.h"

#include <algorithm>

namespace core {

namespace {

bool isTaken(std::span<const std::string> existing, const std::string& name) {
    return std::find(existing.begin(), existing.end(), name) != existing.end();
}

// `name` without a trailing " (N)" (N a positive number without leading zero), so that a
// taken "Motion (2)" continues the count of "Motion" instead of becoming "Motion (2) (2)".
std::string baseOf(const std::string& name) {
    if (name.size() < 4 || name.back() != ')') return name;
    const size_t open = name.rfind(" (");
    if (open == std::string::npos || open + 3 >= name.size()) return name;
    const std::string digits = name.substr(open + 2, name.size() - open - 3);
    const bool number =
        !digits.empty() && digits.size() < 10 && digits.front() != '0' &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    return number && open > 0 ? name.substr(0, open) : name;
}

}  // namespace

std::string uniqueClipName(std::span<const std::string> existing, const std::string& name) {
    const std::string wanted = name.empty() ? std::string("clip") : name;
    if (!isTaken(existing, wanted)) return wanted;
    const std::string base = baseOf(wanted);
    // At most existing.size() + 1 candidates: one of them is free.
    for (size_t n = 2;; ++n) {
        std::string candidate = base + " (" + std::to_string(n) + ")";
        if (!isTaken(existing, candidate)) return candidate;
    }
}

}  // namespace core
