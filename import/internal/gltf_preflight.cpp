// gltfAssimpCrash(): the node / mesh / skin shapes of a glTF 2.0 document that Assimp 5.2.5's
// glTF2 importer crashes on, found by fuzz_import_gltf (docs/core.md, Fuzzing). Both are in
// the code it runs for a node that has a mesh and a skin: the skin's inverseBindMatrices
// accessor is used without a null check, and the JOINTS_n accessor of every WEIGHTS_n set
// is taken by index whether the primitive has that many JOINTS_n or not.
#include "import/internal/gltf_preflight.h"

#include <optional>
#include <string_view>

#include "core/report.h"
#include "import/internal/gltf_container.h"

namespace import::internal {
namespace {

using gltf::Json;

// " 'name'" for an object with a string name, else "".
std::string label(const Json& object) {
    const auto name = object.find("name");
    if (name == object.end() || !name->is_string()) return {};
    return " '" + core::boundedMessage(name->get<std::string>()) + "'";
}

// Attribute names Assimp counts as a set of `prefix` ("JOINTS_" takes JOINTS_0, JOINTS_1, ...;
// Assimp itself refuses sets that are not numbered 0, 1, ... in order).
size_t setCount(const Json& attributes, std::string_view prefix) {
    size_t n = 0;
    for (const auto& [key, value] : attributes.items()) n += key.starts_with(prefix) ? 1 : 0;
    return n;
}

// The first primitive of `mesh` with more WEIGHTS_n sets than (at least one) JOINTS_n.
std::string unmatchedWeights(const Json& mesh, std::uint64_t index) {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array()) return {};
    for (size_t p = 0; p < primitives->size(); ++p) {
        const Json& primitive = (*primitives)[p];
        const auto attributes =
            primitive.is_object() ? primitive.find("attributes") : primitive.end();
        if (!primitive.is_object() || attributes == primitive.end() || !attributes->is_object())
            continue;
        const size_t weights = setCount(*attributes, "WEIGHTS_");
        const size_t joints = setCount(*attributes, "JOINTS_");
        if (joints > 0 && weights > joints)
            return "mesh " + std::to_string(index) + label(mesh) + ", primitive " +
                   std::to_string(p) + " has " + std::to_string(weights) + " WEIGHTS_n sets and " +
                   std::to_string(joints) +
                   " JOINTS_n, which Assimp 5.2.5 crashes on in a skinned mesh; not imported";
    }
    return {};
}

// What of node `i` (with its mesh and skin) Assimp would crash on, or "".
std::string skinnedNodeCrash(const Json& root, const Json& node, size_t i) {
    const std::optional<std::uint64_t> skin = gltf::unsignedMember(node, "skin");
    const std::optional<std::uint64_t> mesh = gltf::unsignedMember(node, "mesh");
    const Json* s = skin ? gltf::element(root, "skins", *skin) : nullptr;
    const Json* m = mesh ? gltf::element(root, "meshes", *mesh) : nullptr;
    if (!s || !m) return {};  // no skinned mesh, or an index Assimp refuses itself
    // Any value given, even a wrong one, Assimp checks; only an absent member stays null.
    if (!s->contains("inverseBindMatrices"))
        return "node " + std::to_string(i) + label(node) + ": skin " + std::to_string(*skin) +
               " has no inverseBindMatrices, which Assimp 5.2.5 crashes on (assimp#3465); "
               "not imported";
    return unmatchedWeights(*m, *mesh);
}

}  // namespace

std::string gltfAssimpCrash(const std::filesystem::path& path) {
    std::string problem;
    const std::optional<gltf::Document> doc = gltf::Document::read(path, problem);
    // Not glTF at all: Assimp's glTF importer declines it, and Assimp then hands the file to
    // whichever other importer recognises its content; OpenGEX's parser reads past the end
    // of a 32-byte "geometrynode{..." (found by fuzz_import_gltf). A .gltf / .glb must be one.
    if (!doc) return "not a glTF 2.0 file (" + problem + "); not imported";
    const Json& root = doc->root();
    const auto nodes = root.find("nodes");
    if (nodes == root.end() || !nodes->is_array()) return {};
    for (size_t i = 0; i < nodes->size(); ++i) {
        if (!(*nodes)[i].is_object()) continue;
        if (std::string crash = skinnedNodeCrash(root, (*nodes)[i], i); !crash.empty())
            return crash;
    }
    return {};
}

}  // namespace import::internal
