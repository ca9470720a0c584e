#include "app/cli/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace cli {

std::string jsonEscape(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + '"';
}

void JsonWriter::prefix(const char* key) {
    if (!m_first.empty()) {
        if (!m_first.back()) m_out += ',';
        m_first.back() = false;
    }
    if (key) m_out += jsonEscape(key) + ':';
}

JsonWriter& JsonWriter::beginObject(const char* key) {
    prefix(key);
    m_out += '{';
    m_first.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::endObject() {
    m_out += '}';
    m_first.pop_back();
    return *this;
}

JsonWriter& JsonWriter::beginArray(const char* key) {
    prefix(key);
    m_out += '[';
    m_first.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::endArray() {
    m_out += ']';
    m_first.pop_back();
    return *this;
}

JsonWriter& JsonWriter::value(const char* key, const std::string& text) {
    prefix(key);
    m_out += jsonEscape(text);
    return *this;
}

JsonWriter& JsonWriter::value(const char* key, double number) {
    prefix(key);
    if (!std::isfinite(number)) {
        m_out += "null";
        return *this;
    }
    char buf[32];
    // Whole numbers (counts, sizes) as integers: the shortest double form would write 1e+06.
    const bool whole = std::floor(number) == number && std::fabs(number) < 9.0e15;
    const auto r = whole ? std::to_chars(buf, buf + sizeof buf, static_cast<long long>(number))
                         : std::to_chars(buf, buf + sizeof buf, number);
    m_out.append(buf, r.ptr);
    return *this;
}

JsonWriter& JsonWriter::value(const char* key, bool flag) {
    prefix(key);
    m_out += flag ? "true" : "false";
    return *this;
}

}  // namespace cli
