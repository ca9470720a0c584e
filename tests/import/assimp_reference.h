#pragma once
// Expected values computed straight from Assimp's data structures, independently of
// skinspect_import and of core's sampling: node world transforms at any time (each
// channel evaluated on its own keys: positions and scales lerped, rotations slerped on the
// shortest arc, held before the first and after the last key; the hierarchy walked to the
// root), and Assimp-convention skinning (sum w * World * Offset * v). Test-only.

#include <assimp/scene.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace testref {

inline const aiNode* findNode(const aiNode* n, const std::string& name) {
    if (name == n->mName.C_Str()) return n;
    for (unsigned i = 0; i < n->mNumChildren; ++i)
        if (const aiNode* f = findNode(n->mChildren[i], name)) return f;
    return nullptr;
}

inline glm::dvec3 toD(const aiVector3D& v) {
    return {v.x, v.y, v.z};
}
inline glm::dquat toD(const aiQuaternion& q) {
    return glm::normalize(glm::dquat(q.w, q.x, q.y, q.z));
}

inline glm::dmat4 toD(const aiMatrix4x4& m) {
    glm::dmat4 out;
    const ai_real* rows[4] = {&m.a1, &m.b1, &m.c1, &m.d1};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[c][r] = rows[r][c];
    return out;
}

// Shoemake's slerp written out, on the shortest arc; normalised lerp when the keys are
// (nearly) the same rotation.
inline glm::dquat slerp(const glm::dquat& a, glm::dquat b, double u) {
    double d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (d < 0.0) b = -b, d = -d;
    if (d > 1.0 - 1e-12) return glm::normalize(a * (1.0 - u) + b * u);
    const double theta = std::acos(std::min(d, 1.0));
    return glm::normalize(a * (std::sin((1.0 - u) * theta) / std::sin(theta)) +
                          b * (std::sin(u * theta) / std::sin(theta)));
}
inline glm::dvec3 blend(const glm::dvec3& a, const glm::dvec3& b, double u) {
    return a + (b - a) * u;
}
inline glm::dquat blend(const glm::dquat& a, const glm::dquat& b, double u) {
    return slerp(a, b, u);
}

// A channel's value at `time` (ticks): its keys (sorted by time) held before the first
// and after the last, blended in between.
template <class Key>
auto evaluate(const Key* keys, unsigned count, double time) {
    const auto earlier = [](const Key& a, const Key& b) { return a.mTime < b.mTime; };
    std::vector<Key> sorted;
    if (!std::is_sorted(keys, keys + count, earlier)) {  // no test model has such keys
        sorted.assign(keys, keys + count);
        std::stable_sort(sorted.begin(), sorted.end(), earlier);
        keys = sorted.data();
    }
    if (time <= keys[0].mTime) return toD(keys[0].mValue);
    if (time >= keys[count - 1].mTime) return toD(keys[count - 1].mValue);
    Key probe;
    probe.mTime = time;
    const size_t i = size_t(std::upper_bound(keys, keys + count, probe, earlier) - keys) - 1;
    const double u = (time - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
    return blend(toD(keys[i].mValue), toD(keys[i + 1].mValue), u);
}

// The first channel of `anim` with keys that names `node`, when `node` is the first node of
// that name (a channel drives the first node of its name).
inline const aiNodeAnim* channelOf(const aiNode* root, const aiNode* node,
                                   const aiAnimation* anim) {
    if (!anim || findNode(root, node->mName.C_Str()) != node) return nullptr;
    for (unsigned c = 0; c < anim->mNumChannels; ++c) {
        const aiNodeAnim* ch = anim->mChannels[c];
        if (ch->mNodeName == node->mName &&
            ch->mNumPositionKeys + ch->mNumRotationKeys + ch->mNumScalingKeys > 0)
            return ch;
    }
    return nullptr;
}

// T * R * S (Assimp's composition of a channel's components).
inline glm::dmat4 compose(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    glm::dmat4 m(glm::mat3_cast(r));
    for (int c = 0; c < 3; ++c) m[c] *= s[c];
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

// Local transform of `node` at `time` (ticks); a component without keys keeps the node's
// rest value (Assimp's own decomposition of mTransformation).
inline glm::dmat4 localAt(const aiNode* root, const aiNode* node, const aiAnimation* anim,
                          double time) {
    const aiNodeAnim* ch = channelOf(root, node, anim);
    if (!ch) return toD(node->mTransformation);
    aiVector3D restS, restP;
    aiQuaternion restR;
    node->mTransformation.Decompose(restS, restR, restP);
    const glm::dvec3 p =
        ch->mNumPositionKeys ? evaluate(ch->mPositionKeys, ch->mNumPositionKeys, time) : toD(restP);
    const glm::dquat r =
        ch->mNumRotationKeys ? evaluate(ch->mRotationKeys, ch->mNumRotationKeys, time) : toD(restR);
    const glm::dvec3 s =
        ch->mNumScalingKeys ? evaluate(ch->mScalingKeys, ch->mNumScalingKeys, time) : toD(restS);
    return compose(p, r, s);
}

// World transform of `node` at `time`, walking up to the root. `anim` may be null (rest).
inline glm::dmat4 worldAt(const aiNode* root, const aiNode* node, const aiAnimation* anim,
                          double time) {
    glm::dmat4 world(1.0);
    for (const aiNode* n = node; n; n = n->mParent) world = localAt(root, n, anim, time) * world;
    return world;
}

// The clip's first key (clip time 0): the earliest key of any channel that has more than
// one key (a lone key is a constant).
inline double firstKeyTicks(const aiAnimation& anim) {
    double first = INFINITY;
    for (unsigned c = 0; c < anim.mNumChannels; ++c) {
        const aiNodeAnim* ch = anim.mChannels[c];
        if (ch->mNumPositionKeys > 1) first = std::min(first, ch->mPositionKeys[0].mTime);
        if (ch->mNumRotationKeys > 1) first = std::min(first, ch->mRotationKeys[0].mTime);
        if (ch->mNumScalingKeys > 1) first = std::min(first, ch->mScalingKeys[0].mTime);
    }
    return std::isfinite(first) ? first : 0.0;
}

struct Instance {
    const aiMesh* mesh;
    const aiNode* node;
};

// Mesh instances in the order the importer merges them: nodes depth-first, pre-order,
// meshes in node order; a skinned mesh once, an unskinned one per node showing it.
inline void collectInstances(const aiScene& scene, const aiNode* n, std::vector<Instance>& out,
                             std::vector<unsigned>& skinnedSeen) {
    for (unsigned k = 0; k < n->mNumMeshes; ++k) {
        const unsigned m = n->mMeshes[k];
        const aiMesh* mesh = scene.mMeshes[m];
        if (mesh->mNumVertices == 0 || mesh->mNumFaces == 0) continue;
        if (mesh->mNumBones > 0) {
            if (std::find(skinnedSeen.begin(), skinnedSeen.end(), m) != skinnedSeen.end()) continue;
            skinnedSeen.push_back(m);
        }
        out.push_back({mesh, n});
    }
    for (unsigned i = 0; i < n->mNumChildren; ++i)
        collectInstances(scene, n->mChildren[i], out, skinnedSeen);
}

// Skinned positions at `time` (ticks) of every instance, weights normalised per vertex:
// sum w World(bone) Offset v / sum w. Vertices no bone weighs, and meshes without bones,
// follow their node: World(node) * inverse(Rest(node)) * M * v, with M the node's rest
// world transform (the identity for glTF skinned meshes, whose node transform glTF
// ignores). A bone without a node keeps its bind pose (World * Offset = M).
inline std::vector<glm::dvec3> skinAt(const aiScene& scene, const aiAnimation* anim, double time,
                                      bool gltf) {
    std::vector<Instance> instances;
    std::vector<unsigned> seen;
    collectInstances(scene, scene.mRootNode, instances, seen);
    const aiNode* root = scene.mRootNode;
    std::vector<glm::dvec3> out;
    for (const Instance& in : instances) {
        const aiMesh* mesh = in.mesh;
        const glm::dmat4 rest = worldAt(root, in.node, nullptr, 0.0);
        const glm::dmat4 M = gltf && mesh->mNumBones > 0 ? glm::dmat4(1.0) : rest;
        const glm::dmat4 rigid = worldAt(root, in.node, anim, time) * glm::inverse(rest) * M;
        std::vector<glm::dvec3> sum(mesh->mNumVertices, glm::dvec3(0.0));
        std::vector<double> wsum(mesh->mNumVertices, 0.0);
        for (unsigned b = 0; b < mesh->mNumBones; ++b) {
            const aiBone* bone = mesh->mBones[b];
            const aiNode* node = findNode(root, bone->mName.C_Str());
            const glm::dmat4 m =
                node ? worldAt(root, node, anim, time) * toD(bone->mOffsetMatrix) : M;
            for (unsigned k = 0; k < bone->mNumWeights; ++k) {
                const aiVertexWeight& vw = bone->mWeights[k];
                if (!(vw.mWeight > 0.0f) || vw.mVertexId >= mesh->mNumVertices) continue;
                sum[vw.mVertexId] +=
                    glm::dvec3(m * glm::dvec4(toD(mesh->mVertices[vw.mVertexId]), 1.0)) *
                    double(vw.mWeight);
                wsum[vw.mVertexId] += vw.mWeight;
            }
        }
        for (unsigned v = 0; v < mesh->mNumVertices; ++v)
            out.push_back(wsum[v] > 0.0
                              ? sum[v] / wsum[v]
                              : glm::dvec3(rigid * glm::dvec4(toD(mesh->mVertices[v]), 1.0)));
    }
    return out;
}

}  // namespace testref
