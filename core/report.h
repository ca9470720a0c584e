#pragma once
// Diagnostics collected while reading or validating user data.
//
// Every message names where the problem is (file and line when there is one) and what was
// expected, e.g. "body.basemesh:1042: vertex 1039, influence 2: joint index 75 outside 0..61".
// Readers return an empty optional whenever the report holds an error: an object is either
// complete and valid, or not produced at all.

#include <cstddef>
#include <string>
#include <vector>

namespace core {

// Bounds of one diagnostic's message: whatever a file or a library puts into a message (a
// 10 MB joint name, a 400 KB Assimp log) is cut there, at a UTF-8 character boundary, with
// "… (N more bytes)" or "… (N more lines)" saying what was left out.
inline constexpr std::size_t kMaxMessageBytes = 1000;
inline constexpr int kMaxMessageLines = 20;

// `message` within the bounds above (unchanged when it already is).
std::string boundedMessage(std::string message);

enum class Severity { Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;  // file name as given to the reader (may be empty)
    int line = 0;      // 1-based line number, 0 when the problem has no single line
    std::string message;

    // "file:line: message" (parts that are absent are left out).
    std::string text() const;
};

class Report {
public:
    // Both bound `message` (boundedMessage()) and `file` (to kMaxMessageBytes).
    void warning(std::string file, int line, std::string message);
    void error(std::string file, int line, std::string message);
    void append(const Report& other);

    bool hasErrors() const;
    bool hasWarnings() const;
    const std::vector<Diagnostic>& items() const { return m_items; }
    // First error's text, or an empty string when there is none.
    std::string firstError() const;
    // All diagnostics, one text() per line.
    std::string text() const;

private:
    std::vector<Diagnostic> m_items;
};

}  // namespace core
