#pragma once
// The glTF 2.0 container and its binary data: the JSON document, buffers (data: URIs,
// files beside the model, the GLB BIN chunk) and accessors, every offset and count checked
// against the bytes there are. Internal to gltf_animation.cpp.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace import::internal::gltf {

using Json = nlohmann::json;

// A non-negative integer member of `object`, or nullopt when absent or of another type.
std::optional<std::uint64_t> unsignedMember(const Json& object, const char* key);
// The `index`-th object of the top-level array `key`, or null.
const Json* element(const Json& root, const char* key, std::uint64_t index);

// One accessor's elements, checked to lie inside its buffer view and buffer.
struct Accessor {
    const std::uint8_t* data = nullptr;  // first element
    std::size_t count = 0;
    std::size_t stride = 0;  // bytes between elements
    int componentType = 0;   // 5120 BYTE .. 5126 FLOAT
    int components = 0;      // 1 SCALAR, 3 VEC3, 4 VEC4
    bool normalized = false;
    // Component c of element e as a number: floats as they are, normalised integers as
    // glTF 2.0 (3.11) maps them to [-1, 1] or [0, 1], other integers as integers.
    double value(std::size_t e, int c) const;
};

class Document {
public:
    // Reads the JSON (a .gltf file, or the JSON chunk of a .glb). nullopt with `problem` set
    // when the container or its JSON is malformed. JSON that is not UTF-8 is read as Assimp
    // reads it, with its non-ASCII bytes as '?'.
    static std::optional<Document> read(const std::filesystem::path& path, std::string& problem);

    const Json& root() const { return m_root; }
    // Accessor `index` (types SCALAR, VEC2..4; any component type). nullopt with `problem`
    // set on any inconsistency; sparse accessors and accessors without a buffer view are not
    // read. The data stays valid as long as the document.
    std::optional<Accessor> accessor(std::uint64_t index, std::string& problem);

private:
    const std::vector<std::uint8_t>* buffer(std::uint64_t index, std::string& problem);

    Json m_root;
    std::filesystem::path m_dir;
    std::vector<std::uint8_t> m_glbBin;
    bool m_hasGlbBin = false;
    std::vector<std::optional<std::vector<std::uint8_t>>> m_buffers;  // loaded on first use
};

}  // namespace import::internal::gltf
