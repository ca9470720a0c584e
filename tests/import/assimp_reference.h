#pragma once
// Expected values computed straight from Assimp's data structures, independently of
// skinspect_import: node world transforms at exact key times (no interpolation) and
// Assimp-convention skinning (sum w * World * Offset * v). Test-only.

#include <assimp/scene.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace testref {

inline const aiNode* findNode(const aiNode* n, const std::string& name) {
    if (name == n->mName.C_Str()) return n;
    for (unsigned i = 0; i < n->mNumChildren; ++i)
        if (const aiNode* f = findNode(n->mChildren[i], name)) return f;
    return nullptr;
}

// The key of `keys` at exactly `time` (a lone key counts for all times); nullopt if none.
template <class Key>
std::optional<decltype(Key::mValue)> exactKey(const Key* keys, unsigned count, double time) {
    if (count == 1) return keys[0].mValue;
    for (unsigned i = 0; i < count; ++i)
        if (std::abs(keys[i].mTime - time) < 1e-6 * std::max(1.0, std::abs(time)))
            return keys[i].mValue;
    return std::nullopt;
}

// Local transform of `node` at `time` (ticks) in `anim`; nullopt when a channel of the
// node has keys but none at that time.
inline std::optional<aiMatrix4x4> localAt(const aiNode* node, const aiAnimation& anim,
                                          double time) {
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
        const aiNodeAnim* ch = anim.mChannels[c];
        if (ch->mNodeName != node->mName) continue;
        aiVector3D restS, restP;
        aiQuaternion restR;
        node->mTransformation.Decompose(restS, restR, restP);
        auto p =
            ch->mNumPositionKeys ? exactKey(ch->mPositionKeys, ch->mNumPositionKeys, time) : restP;
        auto r =
            ch->mNumRotationKeys ? exactKey(ch->mRotationKeys, ch->mNumRotationKeys, time) : restR;
        auto s =
            ch->mNumScalingKeys ? exactKey(ch->mScalingKeys, ch->mNumScalingKeys, time) : restS;
        if (!p || !r || !s) return std::nullopt;
        return aiMatrix4x4(*s, *r, *p);  // Assimp composes T * R * S
    }
    return node->mTransformation;
}

// World transform of `node` at `time`, walking up to the root.
inline std::optional<aiMatrix4x4> worldAt(const aiNode* node, const aiAnimation* anim,
                                          double time) {
    aiMatrix4x4 world;
    for (const aiNode* n = node; n; n = n->mParent) {
        std::optional<aiMatrix4x4> local = anim ? localAt(n, *anim, time) : n->mTransformation;
        if (!local) return std::nullopt;
        world = *local * world;
    }
    return world;
}

// Rotation of a world matrix (columns normalised), via Assimp's own matrix -> quaternion.
inline aiQuaternion rotationOf(const aiMatrix4x4& m) {
    aiVector3D s, p;
    aiQuaternion r;
    m.Decompose(s, r, p);
    return r;
}

// Assimp-convention skinned positions of every (first) skinned mesh instance, in the
// order skinspect_import merges them (depth-first, pre-order nodes, file order).
inline void collectInstances(const aiScene& scene, const aiNode* n, std::vector<const aiMesh*>& out,
                             std::vector<unsigned>& seen) {
    for (unsigned k = 0; k < n->mNumMeshes; ++k) {
        const unsigned m = n->mMeshes[k];
        if (std::find(seen.begin(), seen.end(), m) != seen.end()) continue;
        seen.push_back(m);
        out.push_back(scene.mMeshes[m]);
    }
    for (unsigned i = 0; i < n->mNumChildren; ++i)
        collectInstances(scene, n->mChildren[i], out, seen);
}

// Skinned positions at `time`, weights normalised per vertex; empty when some bone's
// node has no exact key there.
inline std::vector<aiVector3D> skinAt(const aiScene& scene, const aiAnimation* anim, double time) {
    std::vector<const aiMesh*> meshes;
    std::vector<unsigned> seen;
    collectInstances(scene, scene.mRootNode, meshes, seen);
    std::vector<aiVector3D> out;
    for (const aiMesh* mesh : meshes) {
        std::vector<aiVector3D> sum(mesh->mNumVertices, aiVector3D(0, 0, 0));
        std::vector<float> wsum(mesh->mNumVertices, 0.0f);
        for (unsigned b = 0; b < mesh->mNumBones; ++b) {
            const aiBone* bone = mesh->mBones[b];
            std::optional<aiMatrix4x4> w =
                worldAt(findNode(scene.mRootNode, bone->mName.C_Str()), anim, time);
            if (!w) return {};
            const aiMatrix4x4 m = *w * bone->mOffsetMatrix;
            for (unsigned k = 0; k < bone->mNumWeights; ++k) {
                const aiVertexWeight& vw = bone->mWeights[k];
                sum[vw.mVertexId] += (m * mesh->mVertices[vw.mVertexId]) * vw.mWeight;
                wsum[vw.mVertexId] += vw.mWeight;
            }
        }
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) out.push_back(sum[v] / wsum[v]);
    }
    return out;
}

}  // namespace testref
