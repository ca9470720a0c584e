#include "core/report.h"

namespace core {
namespace {

// The largest cut <= `at` that does not split a UTF-8 sequence.
std::size_t characterBoundary(const std::string& text, std::size_t at) {
    while (at > 0 && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) --at;
    return at;
}

std::string cutBytes(std::string text, std::size_t most) {
    if (text.size() <= most) return text;
    const std::size_t cut = characterBoundary(text, most);
    const std::size_t dropped = text.size() - cut;
    text.resize(cut);
    return text + "\u2026 (" + std::to_string(dropped) + " more bytes)";
}

}  // namespace

std::string boundedMessage(std::string message) {
    // The newline that ends line kMaxMessageLines, if the message goes on after it.
    std::size_t end = std::string::npos, start = 0;
    for (int lines = 0; lines < kMaxMessageLines; ++lines) {
        end = message.find('\n', start);
        if (end == std::string::npos) break;
        start = end + 1;
    }
    if (end != std::string::npos && end + 1 < message.size()) {
        std::size_t more = message.back() == '\n' ? 0 : 1;
        for (std::size_t i = end + 1; i < message.size(); ++i) more += message[i] == '\n';
        message.resize(end);
        message += "\n\u2026 (" + std::to_string(more) + " more lines)";
    }
    return cutBytes(std::move(message), kMaxMessageBytes);
}

std::string Diagnostic::text() const {
    std::string out = file;
    if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (!out.empty()) out += ": ";
    if (severity == Severity::Warning) out += "warning: ";
    return out + message;
}

void Report::warning(std::string file, int line, std::string message) {
    m_items.push_back({Severity::Warning, cutBytes(std::move(file), kMaxMessageBytes), line,
                       boundedMessage(std::move(message))});
}

void Report::error(std::string file, int line, std::string message) {
    m_items.push_back({Severity::Error, cutBytes(std::move(file), kMaxMessageBytes), line,
                       boundedMessage(std::move(message))});
}

void Report::append(const Report& other) {
    m_items.insert(m_items.end(), other.m_items.begin(), other.m_items.end());
}

bool Report::hasErrors() const {
    for (const Diagnostic& d : m_items)
        if (d.severity == Severity::Error) return true;
    return false;
}

bool Report::hasWarnings() const {
    for (const Diagnostic& d : m_items)
        if (d.severity == Severity::Warning) return true;
    return false;
}

std::string Report::firstError() const {
    for (const Diagnostic& d : m_items)
        if (d.severity == Severity::Error) return d.text();
    return {};
}

std::string Report::text() const {
    std::string out;
    for (const Diagnostic& d : m_items) out += d.text() + '\n';
    return out;
}

}  // namespace core
