#include "import/internal/texture_source.h"

#include <assimp/material.h>
#include <assimp/texture.h>

#include <algorithm>
#include <string>
#include <vector>

namespace import::internal {
namespace {

// The colour texture a material names, or "".
std::string colourTexture(const aiMaterial* material) {
    if (!material) return {};
    for (aiTextureType type : {aiTextureType_DIFFUSE, aiTextureType_BASE_COLOR}) {
        aiString path;
        if (material->GetTextureCount(type) > 0 &&
            material->GetTexture(type, 0, &path) == aiReturn_SUCCESS && path.length > 0)
            return path.C_Str();
    }
    return {};
}

// Texture references in the order the character's meshes use them, without repeats.
std::vector<std::string> references(const aiScene& scene, const NodeTable& nodes) {
    std::vector<std::string> out;
    for (const aiNode* node : nodes.nodes)
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] >= scene.mNumMeshes || !scene.mMeshes[node->mMeshes[i]]) continue;
            const unsigned material = scene.mMeshes[node->mMeshes[i]]->mMaterialIndex;
            if (material >= scene.mNumMaterials) continue;
            const std::string ref = colourTexture(scene.mMaterials[material]);
            if (!ref.empty() && std::find(out.begin(), out.end(), ref) == out.end())
                out.push_back(ref);
        }
    return out;
}

std::optional<ImportedTexture> embedded(const aiTexture& t, const std::string& reference,
                                        std::string& what) {
    ImportedTexture out;
    out.reference = reference;
    if (!t.pcData) return std::nullopt;
    if (t.mHeight == 0) {  // compressed: mWidth bytes of an image file
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(t.pcData);
        out.encoded.assign(bytes, bytes + t.mWidth);
        out.formatHint = t.achFormatHint;
        std::transform(out.formatHint.begin(), out.formatHint.end(), out.formatHint.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        what = "embedded '" + reference + "' (" + (out.formatHint.empty() ? "?" : out.formatHint) +
               ", " + std::to_string(t.mWidth) + " bytes)";
        return out;
    }
    out.width = int(t.mWidth);
    out.height = int(t.mHeight);
    out.rgba.resize(size_t(t.mWidth) * t.mHeight * 4);
    for (size_t i = 0; i < size_t(t.mWidth) * t.mHeight; ++i) {
        const aiTexel& x = t.pcData[i];
        out.rgba[4 * i + 0] = x.r, out.rgba[4 * i + 1] = x.g, out.rgba[4 * i + 2] = x.b,
                         out.rgba[4 * i + 3] = x.a;
    }
    what = "embedded '" + reference + "' (" + std::to_string(t.mWidth) + "x" +
           std::to_string(t.mHeight) + " texels)";
    return out;
}

// An existing file for `reference`, or empty.
std::filesystem::path external(std::string reference, const std::filesystem::path& modelPath) {
    std::replace(reference.begin(), reference.end(), '\\', '/');
    if (reference.rfind("file://", 0) == 0) reference.erase(0, 7);
    const std::filesystem::path ref(reference), dir = modelPath.parent_path();
    std::error_code ec;
    for (const std::filesystem::path& candidate :
         {ref.is_absolute() ? ref : dir / ref, dir / ref.filename()})
        if (!candidate.filename().empty() && std::filesystem::is_regular_file(candidate, ec))
            return std::filesystem::absolute(candidate, ec).lexically_normal();
    return {};
}

}  // namespace

std::optional<ImportedTexture> findTexture(const aiScene& scene, const NodeTable& nodes,
                                           const std::filesystem::path& modelPath,
                                           ImportReport& out, core::Report& report) {
    const std::vector<std::string> refs = references(scene, nodes);
    if (refs.empty()) return std::nullopt;
    const std::string file = modelPath.filename().string();
    if (refs.size() > 1)
        report.warning(file, 0,
                       "the meshes use " + std::to_string(refs.size()) +
                           " textures; one texture per character: '" + refs.front() +
                           "' is shown on all of them");
    const std::string& ref = refs.front();
    std::optional<ImportedTexture> texture;
    if (const aiTexture* t = scene.GetEmbeddedTexture(ref.c_str())) {
        texture = embedded(*t, ref, out.texture);
    } else if (ref[0] != '*') {
        const std::filesystem::path found = external(ref, modelPath);
        if (!found.empty()) {
            texture = ImportedTexture{};
            texture->reference = ref;
            texture->file = found;
            out.texture = "'" + ref + "' at " + found.string();
        }
    }
    if (!texture) {
        out.texture = "'" + ref + "' not found: the checker is shown";
        report.warning(file, 0,
                       "texture '" + ref + "' not found beside the file: the checker is shown");
    }
    if (refs.size() > 1)
        out.texture += " (" + std::to_string(refs.size() - 1) + " further textures not shown)";
    return texture;
}

}  // namespace import::internal
