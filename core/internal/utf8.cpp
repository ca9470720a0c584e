// UTF-8 well-formedness (RFC 3629, Unicode 15 table 3-7 "Well-Formed UTF-8 Byte Sequences").
#include "core/internal/utf8.h"

namespace core::internal {

namespace {

// Length of the well-formed sequence starting at text[i], or 0 when it is ill-formed. For
// an ill-formed one, `bad` receives the length of its maximal subpart (at least 1).
std::size_t sequenceAt(std::string_view text, std::size_t i, std::size_t& bad) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b0 = byte(i);
    bad = 1;
    if (b0 < 0x80) return 1;
    std::size_t length = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
    if (b0 >= 0xC2 && b0 <= 0xDF) length = 2;
    else if (b0 == 0xE0) { length = 3; lo = 0xA0; }
    else if (b0 >= 0xE1 && b0 <= 0xEC) length = 3;
    else if (b0 == 0xED) { length = 3; hi = 0x9F; }  // no surrogates
    else if (b0 >= 0xEE && b0 <= 0xEF) length = 3;
    else if (b0 == 0xF0) { length = 4; lo = 0x90; }
    else if (b0 >= 0xF1 && b0 <= 0xF3) length = 4;
    else if (b0 == 0xF4) { length = 4; hi = 0x8F; }  // nothing above U+10FFFF
    else return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if (i + k >= text.size()) return 0;
        const unsigned char b = byte(i + k);
        const bool ok = k == 1 ? (b >= lo && b <= hi) : (b >= 0x80 && b <= 0xBF);
        if (!ok) return 0;
        bad = k + 1;  // the subpart so far is a valid prefix
    }
    return length;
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
