// glTF 2.0 container reading (Khronos glTF 2.0 specification: 3.6 buffers and buffer views,
// 3.6.2 accessors, 4.4 GLB). Every offset is checked against the bytes behind it before a
// byte is read: the file is untrusted (bad-inputs 4, 33).
#include "import/internal/gltf_container.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

namespace import::internal::gltf {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF data is little-endian");

// A file Assimp has just read; this bounds our own copy of it.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 32;

bool readFile(const std::filesystem::path& path, std::vector<std::uint8_t>& out,
              std::string& problem) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size > kMaxFileBytes) {
        problem = "cannot read '" + path.filename().string() + "'";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out.resize(size_t(size));
    in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size));
    if (!in) problem = "cannot read '" + path.filename().string() + "'";
    return bool(in);
}

std::uint32_t u32(const std::uint8_t* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

int base64Digit(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

// RFC 4648 base64 (padding optional); false on any other character.
bool decodeBase64(std::string_view text, std::vector<std::uint8_t>& out) {
    while (!text.empty() && text.back() == '=') text.remove_suffix(1);
    out.clear();
    out.reserve(text.size() / 4 * 3 + 3);
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        const int d = base64Digit(c);
        if (d < 0) return false;
        bits = (bits << 6) | std::uint32_t(d);
        if (++count == 4) {
            out.push_back(std::uint8_t(bits >> 16));
            out.push_back(std::uint8_t(bits >> 8));
            out.push_back(std::uint8_t(bits));
            bits = 0;
            count = 0;
        }
    }
    if (count == 1) return false;
    if (count >= 2) out.push_back(std::uint8_t(bits >> (count == 2 ? 4 : 10)));
    if (count == 3) out.push_back(std::uint8_t(bits >> 2));
    return true;
}

// "%20" and friends (URIs are percent-encoded, glTF 2.0 3.6.1).
std::string percentDecoded(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        const auto hex = [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; };
        if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) && hex(uri[i + 2])) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// The JSON chunk of a GLB (and its BIN chunk, when there is one).
bool splitGlb(const std::vector<std::uint8_t>& bytes, std::string& json,
              std::vector<std::uint8_t>& bin, bool& hasBin, std::string& problem) {
    problem = "malformed GLB container";
    if (bytes.size() < 20 || u32(bytes.data()) != 0x46546C67u || u32(bytes.data() + 4) != 2)
        return false;
    const std::uint64_t length = std::min<std::uint64_t>(u32(bytes.data() + 8), bytes.size());
    std::uint64_t at = 12;
    for (int chunk = 0; at + 8 <= length; ++chunk) {
        const std::uint64_t size = u32(bytes.data() + at), type = u32(bytes.data() + at + 4);
        if (size > length - at - 8) return false;
        const std::uint8_t* data = bytes.data() + at + 8;
        if (chunk == 0 && type != 0x4E4F534Au) return false;  // the first chunk is JSON
        if (chunk == 0) json.assign(reinterpret_cast<const char*>(data), size_t(size));
        if (chunk == 1 && type == 0x004E4942u) {
            bin.assign(data, data + size);
            hasBin = true;
        }
        at += 8 + size;
    }
    if (json.empty()) return false;
    problem.clear();
    return true;
}

int componentBytes(int type) {
    switch (type) {
        case 5120:
        case 5121:
            return 1;  // BYTE, UNSIGNED_BYTE
        case 5122:
        case 5123:
            return 2;  // SHORT, UNSIGNED_SHORT
        case 5125:
        case 5126:
            return 4;  // UNSIGNED_INT, FLOAT
        default:
            return 0;
    }
}

int componentCount(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    return 0;
}

std::string text(std::uint64_t v) {
    return std::to_string(v);
}

std::nullopt_t fail(std::string& problem, std::string why) {
    problem = std::move(why);
    return std::nullopt;
}

}  // namespace

std::optional<std::uint64_t> unsignedMember(const Json& object, const char* key) {
    if (!object.is_object()) return std::nullopt;
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned()) return std::nullopt;
    return it->get<std::uint64_t>();
}

const Json* element(const Json& root, const char* key, std::uint64_t index) {
    if (!root.is_object()) return nullptr;
    const auto it = root.find(key);
    if (it == root.end() || !it->is_array() || index >= it->size()) return nullptr;
    const Json& e = (*it)[size_t(index)];
    return e.is_object() ? &e : nullptr;
}

double Accessor::value(std::size_t e, int c) const {
    const std::uint8_t* p = data + e * stride + size_t(c) * size_t(componentBytes(componentType));
    auto read = [p](auto v) {
        std::memcpy(&v, p, sizeof v);
        return v;
    };
    switch (componentType) {
        case 5126:
            return double(read(float()));
        case 5120:
            return normalized ? std::max(read(std::int8_t()) / 127.0, -1.0) : read(std::int8_t());
        case 5121:
            return normalized ? read(std::uint8_t()) / 255.0 : read(std::uint8_t());
        case 5122:
            return normalized ? std::max(read(std::int16_t()) / 32767.0, -1.0)
                              : read(std::int16_t());
        case 5123:
            return normalized ? read(std::uint16_t()) / 65535.0 : read(std::uint16_t());
        default:
            return double(read(std::uint32_t()));
    }
}

std::optional<Document> Document::read(const std::filesystem::path& path, std::string& problem) {
    std::vector<std::uint8_t> bytes;
    if (!readFile(path, bytes, problem)) return std::nullopt;
    Document d;
    d.m_dir = path.parent_path();
    std::string json;
    if (bytes.size() >= 4 && u32(bytes.data()) == 0x46546C67u) {  // "glTF"
        if (!splitGlb(bytes, json, d.m_glbBin, d.m_hasGlbBin, problem)) return std::nullopt;
    } else {
        json.assign(bytes.begin(), bytes.end());
    }
    d.m_root = Json::parse(json, nullptr, /*allow_exceptions=*/false);
    // Assimp's JSON parser (RapidJSON) does not check UTF-8 and nlohmann's does, so a byte
    // that is not UTF-8 in a string would hide from us a document Assimp reads: read it
    // again with every non-ASCII byte as '?' (JSON structure is ASCII; names, URIs change).
    if (d.m_root.is_discarded()) {
        std::replace_if(
            json.begin(), json.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; },
            '?');
        d.m_root = Json::parse(json, nullptr, /*allow_exceptions=*/false);
    }
    if (d.m_root.is_discarded() || !d.m_root.is_object()) {
        problem = "the JSON cannot be parsed";
        return std::nullopt;
    }
    return d;
}

const std::vector<std::uint8_t>* Document::buffer(std::uint64_t index, std::string& problem) {
    const Json* b = element(m_root, "buffers", index);
    const std::string at = "buffer " + text(index);
    const bool hasLength = b && unsignedMember(*b, "byteLength");
    const std::uint64_t length = hasLength ? *unsignedMember(*b, "byteLength") : 0;
    if (!hasLength) {
        problem = at + " is missing or has no byteLength";
        return nullptr;
    }
    if (m_buffers.size() <= index) m_buffers.resize(size_t(index) + 1);
    std::optional<std::vector<std::uint8_t>>& slot = m_buffers[size_t(index)];
    if (slot) return &*slot;
    std::vector<std::uint8_t> data;
    std::string why;
    const auto uri = b->find("uri");
    if (uri == b->end()) {  // the GLB BIN chunk (glTF 2.0 4.4.3.3)
        if (index != 0 || !m_hasGlbBin)
            why = at + " has no uri and there is no GLB BIN chunk";
        else
            data = m_glbBin;
    } else if (!uri->is_string()) {
        why = at + ": uri is not a string";
    } else if (const std::string u = uri->get<std::string>(); u.rfind("data:", 0) == 0) {
        const size_t comma = u.find(',');
        if (comma == std::string::npos || u.substr(0, comma).find(";base64") == std::string::npos ||
            !decodeBase64(std::string_view(u).substr(comma + 1), data))
            why = at + ": data URI is not base64";
    } else if (u.find("://") != std::string::npos) {
        why = at + ": URI scheme not read";
    } else {
        // As written first (Assimp 5.2.5 opens it so), else percent-decoded (glTF 2.0 3.6.1).
        std::error_code ec;
        const std::filesystem::path literal = m_dir / u;
        readFile(std::filesystem::exists(literal, ec) ? literal : m_dir / percentDecoded(u), data,
                 why);
    }
    if (why.empty() && data.size() < length)
        why = at + " holds " + text(data.size()) + " bytes, its byteLength is " + text(length);
    if (!why.empty()) {
        problem = why;
        return nullptr;
    }
    data.resize(size_t(length));
    slot = std::move(data);
    return &*slot;
}

std::optional<Accessor> Document::accessor(std::uint64_t index, std::string& problem) {
    const std::string at = "accessor " + text(index) + ": ";
    const Json* a = element(m_root, "accessors", index);
    if (!a) return fail(problem, at + "missing");
    const auto view = unsignedMember(*a, "bufferView");
    const auto count = unsignedMember(*a, "count");
    const auto type = unsignedMember(*a, "componentType");
    const auto kind = a->find("type");
    if (a->contains("sparse") || !view)
        return fail(problem, at + "sparse or without buffer view (not read)");
    if (!count || *count == 0 || !type || *type > 5126 || componentBytes(int(*type)) == 0 ||
        kind == a->end() || !kind->is_string() || componentCount(kind->get<std::string>()) == 0)
        return fail(problem, at + "count, componentType or type missing or invalid");
    const Json* v = element(m_root, "bufferViews", *view);
    const auto buf = v ? unsignedMember(*v, "buffer") : std::nullopt;
    const auto viewLength = v ? unsignedMember(*v, "byteLength") : std::nullopt;
    if (!buf || !viewLength)
        return fail(problem, at + "buffer view " + text(*view) + " is invalid");
    const std::vector<std::uint8_t>* data = buffer(*buf, problem);
    if (!data) return std::nullopt;
    const std::uint64_t viewOffset = unsignedMember(*v, "byteOffset").value_or(0);
    const std::uint64_t offset = unsignedMember(*a, "byteOffset").value_or(0);
    Accessor out;
    out.componentType = int(*type);
    out.components = componentCount(kind->get<std::string>());
    const std::uint64_t elementBytes =
        std::uint64_t(out.components) * std::uint64_t(componentBytes(out.componentType));
    const std::uint64_t stride = unsignedMember(*v, "byteStride").value_or(elementBytes);
    // Overflow-free: every term is checked against what is left before it is added.
    const bool fits = viewOffset <= data->size() && *viewLength <= data->size() - viewOffset &&
                      stride >= elementBytes && stride <= 256 && offset <= *viewLength &&
                      elementBytes <= *viewLength - offset &&
                      *count - 1 <= (*viewLength - offset - elementBytes) / stride;
    if (!fits)
        return fail(problem,
                    at + text(*count) + " elements do not fit in buffer view " + text(*view));
    out.data = data->data() + viewOffset + offset;
    out.count = size_t(*count);
    out.stride = size_t(stride);
    const auto normalized = a->find("normalized");
    out.normalized = normalized != a->end() && normalized->is_boolean() && normalized->get<bool>();
    return out;
}

}  // namespace import::internal::gltf
