#pragma once
// A small streaming JSON writer for `--json` output (objects, arrays, strings, numbers).

#include <string>
#include <vector>

namespace cli {

class JsonWriter {
public:
    JsonWriter& beginObject(const char* key = nullptr);
    JsonWriter& endObject();
    JsonWriter& beginArray(const char* key = nullptr);
    JsonWriter& endArray();
    JsonWriter& value(const char* key, const std::string& text);
    JsonWriter& value(const char* key, const char* text) { return value(key, std::string(text)); }
    JsonWriter& value(const char* key, double number);
    JsonWriter& value(const char* key, int number) {
        return value(key, static_cast<double>(number));
    }
    JsonWriter& value(const char* key, bool flag);
    const std::string& text() const { return m_out; }

private:
    void prefix(const char* key);
    std::string m_out;
    std::vector<bool> m_first;  // per open container: no element written yet
};

std::string jsonEscape(const std::string& text);

}  // namespace cli
