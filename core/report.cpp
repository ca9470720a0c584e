#include "core/report.h"

namespace core {

std::string Diagnostic::text() const {
    std::string out = file;
    if (line > 0) out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (!out.empty()) out += ": ";
    if (severity == Severity::Warning) out += "warning: ";
    return out + message;
}

void Report::warning(std::string file, int line, std::string message) {
    m_items.push_back({Severity::Warning, std::move(file), line, std::move(message)});
}

void Report::error(std::string file, int line, std::string message) {
    m_items.push_back({Severity::Error, std::move(file), line, std::move(message)});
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
