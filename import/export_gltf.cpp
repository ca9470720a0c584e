// exportGltf(): core character + clips -> aiScene -> Assimp::Exporter ("gltf2" / "glb2").
// The aiScene owns what it points to (its destructor delete[]s arrays and children), so
// everything is allocated with new as Assimp expects.
#include "import/export_gltf.h"

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/assert.h"
#include "core/io/atomic_file.h"

namespace import {
namespace {

aiVector3D toAi(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
aiQuaternion toAi(const glm::quat& q) {
    return {q.w, q.x, q.y, q.z};
}

// A rigid transform (position, orientation) as an Assimp matrix.
aiMatrix4x4 matrixOf(const glm::vec3& p, const glm::quat& q) {
    return aiMatrix4x4(aiVector3D(1.0f), toAi(glm::normalize(q)), toAi(p));
}

// The local (parent-relative) transform of each joint of a world pose.
void localOf(const core::Skeleton& skeleton, const core::Pose& world, int joint, glm::vec3& p,
             glm::quat& q) {
    const int parent = skeleton.parent(joint);
    const glm::vec3 wp = world.positions[size_t(joint)];
    const glm::quat wq = glm::normalize(world.orientations[size_t(joint)]);
    if (parent < 0) {
        p = wp;
        q = wq;
        return;
    }
    const glm::quat pq = glm::normalize(world.orientations[size_t(parent)]);
    p = glm::conjugate(pq) * (wp - world.positions[size_t(parent)]);
    q = glm::normalize(glm::conjugate(pq) * wq);
}

// Node tree: the scene root holds the mesh node and the skeleton's roots.
aiNode* buildNodes(const core::Character& c) {
    const core::Skeleton& s = c.skeleton;
    auto* root = new aiNode("Scene");
    std::vector<aiNode*> nodes(static_cast<size_t>(s.jointCount()), nullptr);
    for (int j = 0; j < s.jointCount(); ++j) {
        nodes[size_t(j)] = new aiNode(s.name(j));
        glm::vec3 p;
        glm::quat q;
        localOf(s, c.bindPose, j, p, q);
        nodes[size_t(j)]->mTransformation = matrixOf(p, q);
    }
    auto attach = [](aiNode* parent, std::vector<aiNode*> children) {
        if (children.empty()) return;
        parent->mNumChildren = unsigned(children.size());
        parent->mChildren = new aiNode*[children.size()];
        for (size_t i = 0; i < children.size(); ++i) {
            parent->mChildren[i] = children[i];
            children[i]->mParent = parent;
        }
    };
    auto* meshNode = new aiNode(c.name.empty() ? "mesh" : c.name + "_mesh");
    meshNode->mNumMeshes = 1;
    meshNode->mMeshes = new unsigned[1]{0};
    std::vector<aiNode*> top = {meshNode};
    for (int r : s.roots()) top.push_back(nodes[size_t(r)]);
    attach(root, top);
    for (int j = 0; j < s.jointCount(); ++j) {
        std::vector<aiNode*> children;
        for (int child : s.children(j)) children.push_back(nodes[size_t(child)]);
        attach(nodes[size_t(j)], children);
    }
    return root;
}

// Assimp 5.2.5's glTF exporter writes only JOINTS_0/WEIGHTS_0: of more than 4 influences
// it keeps the first 4 in bone order, not renormalised. So keep the 4 largest here,
// renormalised, and say how much that changed.
constexpr int kGltfInfluences = 4;

struct Truncation {
    int vertices = 0;
    float largestDropped = 0.0f;
};

// Bones: one per joint (so that the joint set survives even for joints without weight),
// offset = inverse of the bind transform; weights from the influence slots.
void buildBones(const core::Character& c, aiMesh& mesh, Truncation& truncation) {
    const int joints = c.skeleton.jointCount();
    std::vector<std::vector<aiVertexWeight>> weights(static_cast<size_t>(joints));
    const core::SkinnedMesh& m = c.mesh;
    std::vector<core::Influence> kept;
    for (int v = 0; v < m.vertexCount(); ++v) {
        kept.clear();
        for (const core::Influence& in : m.influences(v))
            if (in.weight > 0.0f) kept.push_back(in);
        std::stable_sort(
            kept.begin(), kept.end(),
            [](const core::Influence& a, const core::Influence& b) { return a.weight > b.weight; });
        float sum = 0.0f;
        if (kept.size() > size_t(kGltfInfluences)) {
            ++truncation.vertices;
            truncation.largestDropped =
                std::max(truncation.largestDropped, kept[kGltfInfluences].weight);
            kept.resize(kGltfInfluences);
            for (const core::Influence& in : kept) sum += in.weight;
        }
        for (const core::Influence& in : kept)
            weights[in.joint].push_back(
                aiVertexWeight(unsigned(v), sum > 0.0f ? in.weight / sum : in.weight));
    }
    mesh.mNumBones = unsigned(joints);
    mesh.mBones = new aiBone*[size_t(joints)];
    for (int j = 0; j < joints; ++j) {
        auto* bone = new aiBone;
        bone->mName = aiString(c.skeleton.name(j));
        bone->mOffsetMatrix =
            matrixOf(c.bindPose.positions[size_t(j)], c.bindPose.orientations[size_t(j)]).Inverse();
        const std::vector<aiVertexWeight>& w = weights[size_t(j)];
        bone->mNumWeights = unsigned(w.size());
        bone->mWeights = w.empty() ? nullptr : new aiVertexWeight[w.size()];
        std::copy(w.begin(), w.end(), bone->mWeights);
        mesh.mBones[j] = bone;
    }
}

aiMesh* buildMesh(const core::Character& c, Truncation& truncation) {
    const core::SkinnedMesh& m = c.mesh;
    auto* mesh = new aiMesh;
    mesh->mName = aiString(c.name);
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = 0;
    const unsigned n = unsigned(m.vertexCount());
    mesh->mNumVertices = n;
    mesh->mVertices = new aiVector3D[n];
    mesh->mNormals = new aiVector3D[n];
    for (unsigned v = 0; v < n; ++v) {
        mesh->mVertices[v] = toAi(m.positions()[v]);
        mesh->mNormals[v] = toAi(m.normals()[v]);
    }
    if (!m.uvs().empty()) {
        mesh->mNumUVComponents[0] = 2;
        mesh->mTextureCoords[0] = new aiVector3D[n];
        for (unsigned v = 0; v < n; ++v)
            mesh->mTextureCoords[0][v] = aiVector3D(m.uvs()[v].x, m.uvs()[v].y, 0.0f);
    }
    const std::span<const std::uint32_t> tris = m.triangles();
    mesh->mNumFaces = unsigned(tris.size() / 3);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        mesh->mFaces[f].mNumIndices = 3;
        mesh->mFaces[f].mIndices = new unsigned[3]{tris[3 * f], tris[3 * f + 1], tris[3 * f + 2]};
    }
    buildBones(c, *mesh, truncation);
    return mesh;
}

// A clip as node channels: its world poses at its key rate (Animation::toRaw(): a seed
// clip's own keys, a file's channels sampled on the grid), then per joint one translation
// and one rotation key per frame.
aiAnimation* buildAnimation(const core::Skeleton& s, const core::Animation& clip,
                            const std::string& name) {
    const core::RawAnimation keys = clip.toRaw();
    auto* anim = new aiAnimation;
    anim->mName = aiString(name);
    anim->mTicksPerSecond = double(keys.keyRate);
    anim->mDuration = double(keys.keys.size() - 1);
    const unsigned joints = unsigned(s.jointCount()), frames = unsigned(keys.keys.size());
    anim->mNumChannels = joints;
    anim->mChannels = new aiNodeAnim*[joints];
    for (unsigned j = 0; j < joints; ++j) {
        auto* ch = new aiNodeAnim;
        ch->mNodeName = aiString(s.name(int(j)));
        ch->mNumPositionKeys = ch->mNumRotationKeys = frames;
        ch->mPositionKeys = new aiVectorKey[frames];
        ch->mRotationKeys = new aiQuatKey[frames];
        for (unsigned k = 0; k < frames; ++k) {
            glm::vec3 p;
            glm::quat q;
            localOf(s, keys.keys[k], int(j), p, q);
            ch->mPositionKeys[k] = aiVectorKey(double(k), toAi(p));
            ch->mRotationKeys[k] = aiQuatKey(double(k), toAi(q));
        }
        anim->mChannels[j] = ch;
    }
    return anim;
}

// Assimp 5.2.5's glTF exporter uses an animation's name as its object id, unchecked: a clip
// named like a node, or like another clip plus "_N" ("arms_up" then "arms_up_2": the first
// clip's channel ids are "arms_up_0", ...), makes it fail with an empty error. Clips are
// exported under placeholder names that cannot collide ('#' is in no joint name) and
// renamed in the written file.
std::string placeholderName(size_t clip) {
    return "#skinspect-clip-" + std::to_string(clip) + "#";
}

std::unique_ptr<aiScene> buildScene(const core::Character& c,
                                    std::span<const core::Animation* const> clips,
                                    Truncation& truncation) {
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = buildNodes(c);
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh* [1] { buildMesh(c, truncation) };
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial* [1] { new aiMaterial };
    const aiString materialName("skin");
    scene->mMaterials[0]->AddProperty(&materialName, AI_MATKEY_NAME);
    if (!clips.empty()) {
        scene->mNumAnimations = unsigned(clips.size());
        scene->mAnimations = new aiAnimation*[clips.size()];
        for (size_t i = 0; i < clips.size(); ++i)
            scene->mAnimations[i] = buildAnimation(c.skeleton, *clips[i], placeholderName(i));
    }
    return scene;
}

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    return ext;
}

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (const char ch : text) {
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (static_cast<unsigned char>(ch) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x",
                          unsigned(static_cast<unsigned char>(ch)));
            out += escaped;
        } else {
            out += ch;
        }
    }
    return out + '"';
}

// Every "placeholder" string of `json` replaced by the clip's real name.
bool renameClips(std::string& json, std::span<const core::Animation* const> clips) {
    for (size_t i = 0; i < clips.size(); ++i) {
        const std::string from = '"' + placeholderName(i) + '"', to = jsonString(clips[i]->name());
        const size_t at = json.find(from);
        if (at == std::string::npos) return false;
        json.replace(at, from.size(), to);
    }
    return true;
}

std::uint32_t readU32(const std::string& bytes, size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}
void writeU32(std::string& bytes, size_t at, std::uint32_t v) {
    std::memcpy(bytes.data() + at, &v, 4);
}

// The clip names put into the exported bytes: the JSON itself (.gltf) or the JSON chunk of
// a .glb (header 12 bytes, then chunk length, type, data padded with spaces to 4 bytes).
bool renameClipsInBytes(std::string& bytes, bool binary,
                        std::span<const core::Animation* const> clips) {
    if (!binary) return renameClips(bytes, clips);
    if (bytes.size() < 20 || readU32(bytes, 0) != 0x46546C67u) return false;  // "glTF"
    const std::uint32_t jsonLength = readU32(bytes, 12);
    if (20 + size_t(jsonLength) > bytes.size()) return false;
    std::string json = bytes.substr(20, jsonLength);
    if (!renameClips(json, clips)) return false;
    json.resize((json.size() + 3) / 4 * 4, ' ');
    bytes.replace(20, jsonLength, json);
    writeU32(bytes, 12, std::uint32_t(json.size()));
    writeU32(bytes, 8, std::uint32_t(bytes.size()));
    return true;
}

bool readWholeFile(const std::filesystem::path& path, std::string& bytes) {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return in || in.eof();
}

// A folder beside `path` that removes itself and what it holds.
struct TemporaryFolder {
    std::filesystem::path path;
    ~TemporaryFolder() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

bool isGltfExportPath(const std::filesystem::path& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".gltf" || ext == ".glb";
}

bool exportGltf(const std::filesystem::path& path, const core::Character& character,
                std::span<const core::Animation> clips, core::Report& report) {
    std::vector<const core::Animation*> pointers;
    for (const core::Animation& clip : clips) pointers.push_back(&clip);
    return exportGltf(path, character, std::span<const core::Animation* const>(pointers), report);
}

bool exportGltf(const std::filesystem::path& path, const core::Character& character,
                std::span<const core::Animation* const> clips, core::Report& report) {
    for (const core::Animation* clip : clips)
        SKIN_ASSERT(
            clip && clip->jointCount() == character.skeleton.jointCount(),
            "import::exportGltf(): a clip is null or its joint count is not the character's");
    Truncation truncation;
    const std::unique_ptr<aiScene> scene = buildScene(character, clips, truncation);
    const bool binary = lowerExtension(path) == ".glb";
    const std::string file = path.filename().string();
    // Assimp writes into a folder of our own beside the target (its .bin keeps the name the
    // JSON gives it); the finished files then replace the targets whole
    // (core/io/atomic_file.h), so a failure leaves what was there before.
    TemporaryFolder staging{core::io::temporaryPathBeside(path)};
    std::error_code ec;
    if (staging.path.empty() || !std::filesystem::create_directory(staging.path, ec)) {
        report.error(
            file, 0,
            "cannot create a temporary folder beside it: " + core::io::osReason(ec.value()));
        staging.path.clear();
        return false;
    }
    const std::filesystem::path staged = staging.path / path.filename();
    Assimp::Exporter exporter;
    if (exporter.Export(scene.get(), binary ? "glb2" : "gltf2", staged.string()) !=
        aiReturn_SUCCESS) {
        report.error(file, 0, std::string("Assimp cannot export it: ") + exporter.GetErrorString());
        return false;
    }
    std::string bytes;
    if (!readWholeFile(staged, bytes) || !renameClipsInBytes(bytes, binary, clips)) {
        report.error(file, 0, "cannot write the clip names into the exported file");
        return false;
    }
    // Everything is written (and fsynced) in the staging folder before anything is replaced:
    // a full disk fails there. The renames that follow stay on one file system.
    if (!core::io::writeFileAtomically(staged, bytes, report)) return false;
    const std::filesystem::path buffer = std::filesystem::path(staged).replace_extension(".bin");
    const std::filesystem::path dir =
        path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!binary && std::filesystem::exists(buffer, ec) &&
        !core::io::replaceFile(buffer, dir / buffer.filename(), report))
        return false;
    if (!core::io::replaceFile(staged, path, report)) return false;
    if (truncation.vertices > 0)
        report.warning(file, 0,
                       std::to_string(truncation.vertices) +
                           " vertices have more than 4 influences, which glTF "
                           "export keeps (JOINTS_0/WEIGHTS_0 only): the 4 largest kept, "
                           "renormalised; largest weight "
                           "dropped " +
                           std::to_string(truncation.largestDropped));
    return true;
}

}  // namespace import
