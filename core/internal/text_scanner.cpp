#include "core/internal/text_scanner.h"

#include "core/io/atomic_file.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace core::internal {

namespace {

// Character classes: 0 = part of a token, kBlank = separator, kEnd = ends the tokens of
// a line (line break or comment). One table lookup per character keeps the hot loop short.
constexpr std::uint8_t kBlank = 1;
constexpr std::uint8_t kEnd = 2;

constexpr std::array<std::uint8_t, 256> makeClasses() {
    std::array<std::uint8_t, 256> c{};
    c[static_cast<unsigned char>(' ')] = kBlank;
    c[static_cast<unsigned char>('\t')] = kBlank;
    c[static_cast<unsigned char>('\n')] = kEnd;
    c[static_cast<unsigned char>('\r')] = kEnd;
    c[static_cast<unsigned char>('#')] = kEnd;
    return c;
}
constexpr std::array<std::uint8_t, 256> kClass = makeClasses();

inline std::uint8_t classOf(char ch) {
    return kClass[static_cast<unsigned char>(ch)];
}

// 1-based line of byte `offset` (only used on the error path).
int lineAt(std::string_view text, size_t offset) {
    int line = 1;
    for (size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n')
            ++line;
        else if (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))
            ++line;
    }
    return line;
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

}  // namespace

bool checkEncoding(std::string_view& text, const std::string& file, Report& report) {
    static constexpr std::string_view kMessage =
        "UTF-16/binary text is not supported, save as UTF-8";
    if (text.size() >= 2 &&
        ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF'))) {
        report.error(file, 1, std::string(kMessage));
        return false;
    }
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    // memchr runs at memory speed; a NUL anywhere means UTF-16 without BOM or binary data.
    if (const void* nul = std::memchr(text.data(), 0, text.size())) {
        const size_t offset = static_cast<size_t>(static_cast<const char*>(nul) - text.data());
        report.error(file, lineAt(text, offset), std::string(kMessage));
        return false;
    }
    return true;
}

bool readTextFile(const std::filesystem::path& path, std::string& out, Report& report) {
    // Only regular files: a directory opens as a stream on Linux but seeking its end gives
    // a meaningless size (std::bad_alloc on resize); FIFOs and devices never end.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        report.error(path.string(), 0,
                     std::filesystem::exists(path, ec) ? "not a regular file"
                                                       : "cannot open the file: it does not exist");
        return false;
    }
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (ec || !in) {
        report.error(path.string(), 0, "cannot open the file for reading");
        return false;
    }
    try {
        out.resize(static_cast<size_t>(size));
    } catch (const std::exception&) {  // larger than memory: an expected failure, not a crash
        report.error(path.string(), 0, "the file is too large to read");
        return false;
    }
    if (!in.read(out.data(), static_cast<std::streamsize>(out.size()))) {
        report.error(path.string(), 0, "cannot read the file");
        return false;
    }
    return true;
}

bool writeTextFile(const std::filesystem::path& path, std::string_view text, Report& report) {
    return io::writeFileAtomically(path, text, report);
}

void appendNumber(std::string& out, float value) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);  // shortest round trip
    out.append(buf, r.ptr);
}

void appendNumber(std::string& out, long long value) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr);
}

std::string quoteToken(std::string_view token) {
    constexpr size_t kMax = 40;
    if (token.size() <= kMax) return "'" + std::string(token) + "'";
    size_t cut = kMax;
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;
    return "'" + std::string(token.substr(0, cut)) + "...'";
}

std::string numberMessage(NumStatus status, std::string_view token) {
    switch (status) {
        case NumStatus::Ok:
            return {};
        case NumStatus::Missing:
            return "expected a number, got the end of the line";
        case NumStatus::NotNumber:
            return "expected a number, got " + quoteToken(token);
        case NumStatus::NotFinite:
            return "not a finite number: " + quoteToken(token);
        case NumStatus::DecimalComma:
            return "decimal commas are not allowed, write a point: " + quoteToken(token);
        case NumStatus::NotInteger:
            return "expected an integer, got " + quoteToken(token);
        case NumStatus::OutOfRange:
            return "integer out of range: " + quoteToken(token);
    }
    return {};
}

TextScanner::TextScanner(std::string_view text)
    : m_p(text.data()), m_end(text.data() + text.size()), m_lineStart(text.data()) {}

void TextScanner::skipBlanks() {
    while (m_p != m_end && classOf(*m_p) == kBlank) ++m_p;
}

// Skips to just after the next line break (LF, CRLF or lone CR), counting it.
void TextScanner::skipRestOfLine() {
    while (m_p != m_end && *m_p != '\n' && *m_p != '\r') ++m_p;
    if (m_p == m_end) return;
    if (*m_p == '\r' && m_p + 1 != m_end && m_p[1] == '\n') ++m_p;
    ++m_p;
    ++m_line;
}

bool TextScanner::nextLine() {
    if (m_inLine) skipRestOfLine();
    m_inLine = false;
    for (;;) {
        skipBlanks();
        if (m_p == m_end) return false;
        if (classOf(*m_p) != kEnd) break;
        skipRestOfLine();  // a line break, or a comment up to the break
    }
    m_inLine = true;
    m_lineStart = m_p;
    m_lastLine = m_line;
    return true;
}

bool TextScanner::atLineEnd() {
    skipBlanks();
    return m_p == m_end || classOf(*m_p) == kEnd;
}

const char* TextScanner::tokenEnd(const char* p) const {
    while (p != m_end && classOf(*p) == 0) ++p;
    return p;
}

std::string_view TextScanner::peekToken() {
    skipBlanks();
    return {m_p, static_cast<size_t>(tokenEnd(m_p) - m_p)};
}

std::string_view TextScanner::readToken() {
    const std::string_view token = peekToken();
    m_p += token.size();
    return token;
}

int TextScanner::lineTokenCount() const {
    int count = 0;
    const char* p = m_lineStart;
    for (;;) {
        while (p != m_end && classOf(*p) == kBlank) ++p;
        if (p == m_end || classOf(*p) == kEnd) return count;
        p = tokenEnd(p);
        ++count;
    }
}

NumStatus TextScanner::readFloat(float& out) {
    skipBlanks();
    if (m_p == m_end || classOf(*m_p) == kEnd) return NumStatus::Missing;
    const char* start = m_p;
    if (*start == '+') {
        ++start;  // from_chars rejects '+'; accept it, but not '+-1' or '++1'
        if (start != m_end && (*start == '+' || *start == '-')) return NumStatus::NotNumber;
    }
    const auto [ptr, ec] = std::from_chars(start, m_end, out);
    if (ec == std::errc() && (ptr == m_end || classOf(*ptr) != 0)) {
        if (!std::isfinite(out)) return NumStatus::NotFinite;
        m_p = ptr;
        return NumStatus::Ok;
    }
    return classifyFloatFailure(start, out);
}

// True when the decimal number `token` (from_chars float syntax, already known to be out of
// range) is below 1 in magnitude, so it underflowed: the power of ten of its first non-zero
// digit plus its exponent is negative. Counts digits rather than parsing, so any number of
// zeros ("0." then 1000 zeros then "1") and any exponent are decided alike.
static bool belowOne(std::string_view token) {
    const size_t begin = !token.empty() && (token[0] == '-' || token[0] == '+') ? 1 : 0;
    const size_t mantissaEnd = std::min(token.find_first_of("eE"), token.size());
    const size_t point = std::min(token.find('.', begin), mantissaEnd);
    const size_t first = token.find_first_not_of("0.", begin);  // first non-zero digit
    if (first >= mantissaEnd) return true;                      // zero
    const long long power = first < point ? static_cast<long long>(point - first) - 1
                                          : -static_cast<long long>(first - point);
    long long exponent = 0;
    if (mantissaEnd < token.size()) {
        const char* from = token.data() + mantissaEnd + 1;
        const char* to = token.data() + token.size();
        const bool negative = from != to && *from == '-';
        if (from != to && *from == '+') ++from;
        if (std::from_chars(from, to, exponent).ec == std::errc::result_out_of_range)
            exponent = negative ? -LLONG_MAX / 4 : LLONG_MAX / 4;  // saturated; sums stay exact
    }
    return power + exponent < 0;
}

// The slow path: work out what kind of bad token this is (or accept an underflow).
NumStatus TextScanner::classifyFloatFailure(const char* start, float& out) {
    const char* end = tokenEnd(m_p);
    const std::string_view token(start, static_cast<size_t>(end - start));
    float f = 0.0f;
    const auto [ptr, ec] = std::from_chars(start, end, f);
    if (ec == std::errc::result_out_of_range && ptr == end) {
        // Overflow (1e999) is an error; underflow (1e-50) is a finite number that rounds
        // to (signed) zero or a denormal, so it is accepted. Decide with a double parse.
        double d = 0.0;
        const auto [dptr, dec] = std::from_chars(start, end, d);
        if (dptr != end) return NumStatus::NotFinite;
        if (dec == std::errc()) {
            if (!(std::fabs(d) <= FLT_MAX)) return NumStatus::NotFinite;
            out = static_cast<float>(d);  // the correctly rounded denormal or zero
        } else {  // beyond double's range as well: the digits tell which way
            if (!belowOne(token)) return NumStatus::NotFinite;
            out = token.front() == '-' ? -0.0f : 0.0f;
        }
        m_p = end;
        return NumStatus::Ok;
    }
    const size_t comma = token.find(',');
    if (comma != token.npos) {
        bool numeric = true;  // digits, signs and separators only: a decimal comma
        for (char c : token) numeric &= isDigit(c) || c == ',' || c == '.' || c == '-';
        if (numeric && comma + 1 < token.size() && isDigit(token[comma + 1]))
            return NumStatus::DecimalComma;
    }
    return NumStatus::NotNumber;
}

NumStatus TextScanner::readInt(std::int64_t& out) {
    skipBlanks();
    if (m_p == m_end || classOf(*m_p) == kEnd) return NumStatus::Missing;
    const char* start = m_p;
    if (*start == '+') {
        ++start;
        if (start != m_end && (*start == '+' || *start == '-')) return NumStatus::NotNumber;
    }
    const auto [ptr, ec] = std::from_chars(start, m_end, out);
    if (ec == std::errc() && (ptr == m_end || classOf(*ptr) != 0)) {
        m_p = ptr;
        return NumStatus::Ok;
    }
    if (ec == std::errc::result_out_of_range) return NumStatus::OutOfRange;
    // Not an integer: tell floats ('1.0', 'nan') apart from junk.
    const char* saved = m_p;
    float f = 0.0f;
    const NumStatus asFloat = readFloat(f);
    m_p = saved;
    if (asFloat == NumStatus::Ok || asFloat == NumStatus::NotFinite) return NumStatus::NotInteger;
    return asFloat;
}

}  // namespace core::internal
