#pragma once
// Line and token scanner shared by the text readers (.basemesh, .skeleton, .animation).
//
// The whole file is held in one string; the scanner walks it with pointers and never
// allocates. Conventions it implements (docs/formats.md, "Common rules"): lines end in LF,
// CRLF or a lone CR; tokens are separated by runs of spaces and tabs; '#' starts a comment
// that runs to the end of the line; blank and comment-only lines are skipped. Numbers are
// parsed with std::from_chars (locale independent) and a leading '+' is accepted.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/report.h"

namespace core::internal {

// Outcome of reading one number token.
enum class NumStatus : std::uint8_t {
    Ok,
    Missing,       // the line ended (or a comment started) before the token
    NotNumber,     // junk such as 'x', '\', '1.5e', '+-1'
    NotFinite,     // nan, inf, or a float out of range (1e999)
    DecimalComma,  // '0,5'
    NotInteger,    // a float where an integer is expected ('1.0')
    OutOfRange,    // an integer that does not fit 64 bits
};

// Strips a leading UTF-8 BOM from `text`. Reports an error (file, line) and returns false
// for UTF-16 BOMs or NUL bytes, which mean the file is not UTF-8 text.
bool checkEncoding(std::string_view& text, const std::string& file, Report& report);

// Reads a whole file into `out` (binary, no newline translation). False with an error
// naming the path when it cannot be opened or read.
bool readTextFile(const std::filesystem::path& path, std::string& out, Report& report);
// Replaces `path` with `text` through a temporary file (io/atomic_file.h): on failure the
// old file is untouched and the error names the path and the OS reason.
bool writeTextFile(const std::filesystem::path& path, std::string_view text, Report& report);

// Appends the shortest round-trip form of a number (std::to_chars).
void appendNumber(std::string& out, float value);
void appendNumber(std::string& out, long long value);
// A blank, then the number: the writers' field separator.
inline void appendField(std::string& out, float value) {
    out += ' ';
    appendNumber(out, value);
}
inline void appendField(std::string& out, long long value) {
    out += ' ';
    appendNumber(out, value);
}

// "expected a number, got 'x'" and friends; the token is quoted, shortened when long.
std::string numberMessage(NumStatus status, std::string_view token);

// `token` shortened to at most 40 bytes (on a UTF-8 boundary) for use in messages.
std::string quoteToken(std::string_view token);

class TextScanner {
public:
    explicit TextScanner(std::string_view text);

    // Moves to the first token of the next significant line, skipping what is left of the
    // current one. False at the end of the text.
    bool nextLine();
    // 1-based physical line number of the current line (after nextLine() returned true);
    // at the end of the text, the number of the last significant line (1 when none).
    int line() const { return m_line; }
    int lastSignificantLine() const { return m_lastLine; }

    // True when only blanks, a comment or the line break remain on the current line.
    bool atLineEnd();
    // Reads one number token. On anything but Ok the position stays at the token, so
    // peekToken() returns it for the message.
    NumStatus readFloat(float& out);
    NumStatus readInt(std::int64_t& out);
    // The next token without consuming it (empty at the end of the line).
    std::string_view peekToken();
    // The next token, consumed (empty at the end of the line).
    std::string_view readToken();
    // Number of tokens on the whole current line (for "expected 25 numbers, got 26").
    int lineTokenCount() const;

private:
    void skipBlanks();
    void skipRestOfLine();
    const char* tokenEnd(const char* p) const;
    NumStatus classifyFloatFailure(const char* start, float& out);

    const char* m_p;
    const char* m_end;
    const char* m_lineStart;
    int m_line = 1;
    int m_lastLine = 1;
    bool m_inLine = false;
};

}  // namespace core::internal
