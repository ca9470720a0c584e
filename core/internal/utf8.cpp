// UTF-8 well-formedness (RFC 3629, Unicode 15 table 3-7 "Well-Formed UTF-8 Byte Sequences").
#include "core/internal/utf8.h"

namespace core::internal {

namespace {

// Lead bytes of well-formed sequences with their length and the allowed range of the second
// byte (Unicode table 3-7): E0 and F0 exclude overlong forms, ED the surrogates, F4 what lies
// above U+10FFFF.
struct Lead {
    unsigned char first, last;
    std::size_t length;
    unsigned char lo, hi;
};
constexpr Lead kLeads[] = {{0xC2, 0xDF, 2, 0x80, 0xBF}, {0xE0, 0xE0, 3, 0xA0, 0xBF},
                           {0xE1, 0xEC, 3, 0x80, 0xBF}, {0xED, 0xED, 3, 0x80, 0x9F},
                           {0xEE, 0xEF, 3, 0x80, 0xBF}, {0xF0, 0xF0, 4, 0x90, 0xBF},
                           {0xF1, 0xF3, 4, 0x80, 0xBF}, {0xF4, 0xF4, 4, 0x80, 0x8F}};

// Length of the well-formed sequence starting at text[i], or 0 when it is ill-formed. For
// an ill-formed one, `bad` receives the length of its maximal subpart (at least 1).
std::size_t sequenceAt(std::string_view text, std::size_t i, std::size_t& bad) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b0 = byte(i);
    bad = 1;
    if (b0 < 0x80) return 1;
    const Lead* lead = nullptr;
    for (const Lead& l : kLeads)
        if (b0 >= l.first && b0 <= l.last) lead = &l;
    if (!lead) return 0;
    for (std::size_t k = 1; k < lead->length; ++k) {
        if (i + k >= text.size()) return 0;
        const unsigned char b = byte(i + k);
        const bool ok = k == 1 ? (b >= lead->lo && b <= lead->hi) : (b >= 0x80 && b <= 0xBF);
        if (!ok) return 0;
        bad = k + 1;  // the subpart so far is a valid prefix
    }
    return lead->length;
}

}  // namespace

std::size_t firstInvalidUtf8(std::string_view text) {
    std::size_t bad = 0;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = sequenceAt(text, i, bad);
        if (n == 0) return i;
        i += n;
    }
    return std::string_view::npos;
}

std::string replaceInvalidUtf8(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = sequenceAt(text, i, bad);
        if (n > 0) {
            out.append(text.substr(i, n));
            i += n;
        } else {
            out.append("\xEF\xBF\xBD");  // U+FFFD REPLACEMENT CHARACTER
            i += bad;
        }
    }
    return out;
}

bool sanitizeName(std::string& name, const std::string& what, Report& report,
                  const std::string& file) {
    const std::size_t at = firstInvalidUtf8(name);
    if (at == std::string_view::npos) return true;
    name = replaceInvalidUtf8(name);
    report.warning(file, 0,
                   what + ": the name is not valid UTF-8 (first bad byte at offset " +
                       std::to_string(at) + "); invalid bytes were replaced with U+FFFD");
    return false;
}

}  // namespace core::internal
