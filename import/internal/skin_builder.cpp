// Skeleton, bind pose and merged mesh from an Assimp scene.
//
// Assimp's skinning convention: a vertex v of a mesh (in the mesh node's space) is posed
// as sum_k w_k * World_jk(t) * Offset_jk * v, so Offset_j maps mesh space to joint j's
// frame, and joint j's world bind matrix is M * inverse(Offset_j) with M the mesh node's
// world transform (identity for glTF skinned meshes, whose node transform the glTF 2.0
// specification says to ignore). Core influences store the vertex in the joint's rigid
// bind frame: local = conj(q_bind) (B * Offset * v - p_bind), which keeps any scale or
// shear of B in the local coordinates (what the seed formula needs: exact while the
// joint keeps its bind scale); the bind pose also carries that scale (poseOfWorldMatrices), for the
// backends that apply pose * inverse(bind) to bind positions.
#include "import/internal/skin_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <unordered_set>

#include <glm/gtc/matrix_inverse.hpp>

namespace import::internal {
namespace {

struct Instance {
    unsigned mesh;
    int node;
};
struct Entry {
    std::uint32_t joint;
    double weight;
    glm::dvec3 local;
};
struct Candidate {
    std::string name;
    int node;
    glm::dmat4 bind;
};

bool usable(const aiMesh* m) {
    return m && m->mNumVertices > 0 && m->mVertices && m->mNumFaces > 0 && m->mFaces;
}

// Every (node, mesh) pair, skinned meshes once (a second node showing the same skinned
// mesh would put a copy on the same joints).
std::vector<Instance> instances(const aiScene& scene, const NodeTable& nodes, ImportReport& out) {
    std::vector<Instance> list;
    std::unordered_set<unsigned> skinnedSeen;
    for (int n = 0; n < nodes.count(); ++n) {
        const aiNode* node = nodes.nodes[static_cast<size_t>(n)];
        for (unsigned k = 0; node->mMeshes && k < node->mNumMeshes; ++k) {
            const unsigned m = node->mMeshes[k];
            if (m >= scene.mNumMeshes || !usable(scene.mMeshes[m])) continue;
            if (scene.mMeshes[m]->mNumBones > 0 && !skinnedSeen.insert(m).second) {
                ++out.ignored.extraMeshInstances;
                continue;
            }
            list.push_back({m, n});
        }
    }
    std::vector<bool> shown(scene.mNumMeshes, false);
    for (const Instance& in : list) shown[in.mesh] = true;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m)
        if (!shown[m] && usable(scene.mMeshes[m]) && !skinnedSeen.count(m))
            ++out.ignored.unattachedMeshes;
    return list;
}

// The last row is 0 0 0 1 (to float rounding): anything else is no rigid-with-scale
// transform, and 0 0 0 0 (found by fuzz_import_gltf) has no inverse whatever the 3x3 part.
bool affine(const glm::dmat4& m) {
    return std::abs(m[0][3]) <= 1e-6 && std::abs(m[1][3]) <= 1e-6 && std::abs(m[2][3]) <= 1e-6 &&
           std::abs(m[3][3] - 1.0) <= 1e-6;
}

bool invertible(const glm::dmat4& m) {
    return isFinite(m) && affine(m) && std::abs(glm::determinant(glm::dmat3(m))) > 1e-18;
}

// Why invertible(m) is false, for the report: "not finite", "determinant 0" (of the 3x3
// part) or "last row 0 0 0 0, not 0 0 0 1".
std::string whyNotInvertible(const glm::dmat4& m) {
    if (!isFinite(m)) return "not finite";
    const double det = glm::determinant(glm::dmat3(m));
    if (!(std::abs(det) > 1e-18)) return "determinant " + shortNumber(det);
    return "last row " + shortNumber(m[0][3]) + " " + shortNumber(m[1][3]) + " " +
           shortNumber(m[2][3]) + " " + shortNumber(m[3][3]) + ", not 0 0 0 1";
}

// "mesh 'name'", or "mesh N" (Assimp's index) when it has none: the start of a problem's place.
std::string meshLabel(const aiMesh& mesh, unsigned index) {
    return mesh.mName.length > 0 ? "mesh '" + core::boundedMessage(mesh.mName.C_Str()) + "'"
                                 : "mesh " + std::to_string(index);
}

glm::dmat4 rigidInverse(const glm::dmat4& bind) {
    const RigidPart r = rigidPart(bind);
    const glm::dmat3 rt = glm::transpose(glm::mat3_cast(r.rotation));
    glm::dmat4 out(rt);
    out[3] = glm::dvec4(-(rt * r.translation), 1.0);
    return out;
}

class Builder {
public:
    Builder(const aiScene& scene, const NodeTable& nodes, bool ignoreSkinnedM, ImportReport& out)
        : m_scene(scene), m_nodes(nodes), m_ignoreSkinnedM(ignoreSkinnedM), m_out(out) {}

    glm::dmat4 meshWorld(const Instance& in) const {
        const bool skinned = m_scene.mMeshes[in.mesh]->mNumBones > 0;
        return skinned && m_ignoreSkinnedM ? glm::dmat4(1.0)
                                           : m_nodes.restWorld[static_cast<size_t>(in.node)];
    }

    // Candidate joints of the bones of one instance (the first offset of a name wins).
    void collectBones(const Instance& in) {
        const aiMesh& mesh = *m_scene.mMeshes[in.mesh];
        const glm::dmat4 M = meshWorld(in);
        for (unsigned b = 0; mesh.mBones && b < mesh.mNumBones; ++b) {
            const aiBone* bone = mesh.mBones[b];
            if (!bone) continue;
            const std::string name = bone->mName.C_Str();
            if (m_byName.count(name)) continue;
            const int node = m_nodes.find(name);
            // The first of each problem is named in the report (describeJoints()).
            const std::string where =
                "joint '" + core::boundedMessage(name) + "' of " + meshLabel(mesh, in.mesh);
            if (node < 0 && m_out.bonesWithoutNode++ == 0) m_out.firstBoneWithoutNode = where;
            const glm::dmat4 offset = toGlm(bone->mOffsetMatrix);
            glm::dmat4 bind;
            if (invertible(offset)) {
                bind = M * glm::inverse(offset);
            } else {  // bad-inputs 33: fall back to the node's rest transform
                if (m_out.singularOffsets++ == 0)
                    m_out.firstSingularOffset =
                        where + " (" + whyNotInvertible(offset) +
                        (node < 0 ? "; no node: the mesh node's transform is used)" : ")");
                bind = node >= 0 ? m_nodes.restWorld[static_cast<size_t>(node)] : M;
            }
            m_byName[name] = static_cast<int>(m_candidates.size());
            m_candidates.push_back({name, node, bind});
        }
    }

    // A joint for the mesh node itself: vertices without bone weights follow it rigidly,
    // as a renderer moves an unskinned mesh with its node.
    void ensureNodeJoint(int node) {
        for (const Candidate& c : m_candidates)
            if (c.node == node) return;
        m_candidates.push_back({m_nodes.names[static_cast<size_t>(node)], node,
                                m_nodes.restWorld[static_cast<size_t>(node)]});
        ++m_out.nodeJoints;
    }

    // Orders joints like their nodes (parents first), assigns parents = nearest joint
    // ancestor, decomposes the bind matrices.
    JointSet finishJoints() {
        std::stable_sort(
            m_candidates.begin(), m_candidates.end(), [](const Candidate& a, const Candidate& b) {
                return (a.node < 0 ? INT32_MAX : a.node) < (b.node < 0 ? INT32_MAX : b.node);
            });
        JointSet js;
        std::unordered_map<int, int> jointOfNode;
        for (size_t j = 0; j < m_candidates.size(); ++j) {
            const Candidate& c = m_candidates[j];
            if (c.node >= 0) jointOfNode.emplace(c.node, static_cast<int>(j));
            js.skeleton.names.push_back(c.name);
            js.node.push_back(c.node);
            js.bind.push_back(c.bind);
        }
        m_byName.clear();
        for (size_t j = 0; j < m_candidates.size(); ++j)
            m_byName.emplace(m_candidates[j].name, static_cast<int>(j));
        for (const Candidate& c : m_candidates) {
            int parent = -1;
            for (int n = c.node < 0 ? -1 : m_nodes.parents[static_cast<size_t>(c.node)]; n >= 0;
                 n = m_nodes.parents[static_cast<size_t>(n)]) {
                if (auto it = jointOfNode.find(n); it != jointOfNode.end()) {
                    parent = it->second;
                    break;
                }
            }
            js.skeleton.parents.push_back(parent);
        }
        m_out.renamedJoints = sanitizeNames(js.skeleton.names);
        js.bindPose = poseOfWorldMatrices(js.bind);
        return js;
    }

    int jointOf(const std::string& boneName) const {
        const auto it = m_byName.find(boneName);
        return it == m_byName.end() ? -1 : it->second;
    }
    const std::vector<Candidate>& candidates() const { return m_candidates; }

private:
    const aiScene& m_scene;
    const NodeTable& m_nodes;
    bool m_ignoreSkinnedM;
    ImportReport& m_out;
    std::vector<Candidate> m_candidates;
    std::unordered_map<std::string, int> m_byName;
};

// Bone weights of one mesh per vertex; bad entries are counted and skipped (bad-inputs
// 36, 37). `weighted` marks vertices with at least one usable weight.
void scanWeights(const aiMesh& mesh, std::vector<bool>& weighted) {
    weighted.assign(mesh.mNumVertices, false);
    for (unsigned b = 0; mesh.mBones && b < mesh.mNumBones; ++b) {
        const aiBone* bone = mesh.mBones[b];
        if (!bone || (bone->mNumWeights > 0 && !bone->mWeights)) continue;
        for (unsigned k = 0; k < bone->mNumWeights; ++k) {
            const aiVertexWeight& vw = bone->mWeights[k];
            if (vw.mVertexId < mesh.mNumVertices && std::isfinite(vw.mWeight) && vw.mWeight > 0)
                weighted[vw.mVertexId] = true;
        }
    }
}

}  // namespace

std::string shortNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

int sanitizeNames(std::vector<std::string>& names) {
    int changed = 0;
    std::unordered_set<std::string> used;
    for (size_t i = 0; i < names.size(); ++i) {
        std::string n = names[i];
        for (char& ch : n)
            if (ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '#' || ch == '\v' ||
                ch == '\f')
                ch = '_';
        if (n.empty()) n = "joint_" + std::to_string(i);
        const std::string stem = n;
        for (int k = 2; used.count(n); ++k) n = stem + "_" + std::to_string(k);
        used.insert(n);
        if (n != names[i]) ++changed;
        names[i] = std::move(n);
    }
    return changed;
}

namespace {

// Accumulates the instances into one raw mesh; influences are finished per vertex at the
// end, once the largest influence count is known.
class MeshMerger {
public:
    MeshMerger(const aiScene& scene, const JointSet& joints, ImportReport& out)
        : m_scene(scene), m_joints(joints), m_out(out) {}

    int jointOfNode(int node) const {
        for (size_t j = 0; j < m_joints.node.size(); ++j)
            if (m_joints.node[j] == node) return static_cast<int>(j);
        return -1;
    }

    void add(const Instance& in, const glm::dmat4& M, const Builder& builder) {
        m_mesh = meshLabel(*m_scene.mMeshes[in.mesh], in.mesh);
        const aiMesh& mesh = *m_scene.mMeshes[in.mesh];
        const std::uint32_t base = static_cast<std::uint32_t>(m_raw.positions.size());
        const std::uint32_t nv = mesh.mNumVertices;
        std::vector<glm::dvec3> v(nv);
        for (std::uint32_t i = 0; i < nv; ++i) {
            v[i] = glm::dvec3(mesh.mVertices[i].x, mesh.mVertices[i].y, mesh.mVertices[i].z);
            m_raw.positions.push_back(glm::vec3(M * glm::dvec4(v[i], 1.0)));
            const aiVector3D* uv = mesh.mTextureCoords[0];
            m_raw.uvs.push_back(uv ? glm::vec2(uv[i].x, uv[i].y) : glm::vec2(0.0f));
        }
        countIgnored(mesh);
        addFaces(mesh, base);
        m_entries.resize(m_raw.positions.size());
        addWeights(mesh, v, M, builder, base);
        bindUnweighted(in, v, M, base);
        ++m_out.meshes;
    }

    // Per vertex: merge repeated joints, record sums, keep the largest `maxInfluences`,
    // normalise, pad to the slot count.
    core::RawMesh finish(int maxInfluences) {
        WeightReport& w = m_out.weights;
        size_t most = 1;
        for (const auto& list : m_entries) most = std::max(most, list.size());
        const int k = std::clamp(static_cast<int>(most),
                                 std::min(core::kSeedInfluences, maxInfluences), maxInfluences);
        m_raw.influencesPerVertex = k;
        m_raw.influences.assign(m_entries.size() * static_cast<size_t>(k), core::Influence{});
        bool first = true;
        for (size_t vtx = 0; vtx < m_entries.size(); ++vtx) {
            std::vector<Entry>& list = m_entries[vtx];
            mergeRepeated(list);
            std::stable_sort(list.begin(), list.end(),
                             [](const Entry& a, const Entry& b) { return a.weight > b.weight; });
            double sum = 0.0;
            for (const Entry& e : list) sum += e.weight;
            w.maxInfluencesFound = std::max(w.maxInfluencesFound, static_cast<int>(list.size()));
            w.minWeightSum = first ? float(sum) : std::min(w.minWeightSum, float(sum));
            w.maxWeightSum = first ? float(sum) : std::max(w.maxWeightSum, float(sum));
            first = false;
            if (std::abs(sum - 1.0) > core::kWeightSumTolerance) ++w.verticesNotSummingToOne;
            if (list.size() > static_cast<size_t>(k)) {
                ++w.truncatedVertices;
                w.largestDroppedWeight =
                    std::max(w.largestDroppedWeight, float(list[size_t(k)].weight));
                list.resize(static_cast<size_t>(k));
                sum = 0.0;
                for (const Entry& e : list) sum += e.weight;
            }
            for (size_t s = 0; s < list.size(); ++s)
                m_raw.influences[vtx * size_t(k) + s] = {list[s].joint, float(list[s].weight / sum),
                                                         glm::vec3(list[s].local)};
        }
        w.influencesPerVertex = k;
        return std::move(m_raw);
    }

private:
    void countIgnored(const aiMesh& mesh) {
        for (unsigned c = 1; c < AI_MAX_NUMBER_OF_TEXTURECOORDS; ++c)
            if (mesh.mTextureCoords[c]) ++m_out.ignored.extraUvSets;
        for (unsigned c = 0; c < AI_MAX_NUMBER_OF_COLOR_SETS; ++c)
            if (mesh.mColors[c]) ++m_out.ignored.vertexColorSets;
        m_out.ignored.morphTargets += static_cast<int>(mesh.mNumAnimMeshes);
    }

    void addFaces(const aiMesh& mesh, std::uint32_t base) {
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices < 3 || !face.mIndices) {
                ++m_out.ignored.pointAndLineFaces;
                continue;
            }
            bool ok = true;
            for (unsigned i = 0; i < face.mNumIndices; ++i)
                ok = ok && face.mIndices[i] < mesh.mNumVertices;
            if (!ok) {
                ++m_out.weights.invalidFacesSkipped;
                continue;
            }
            m_raw.faceSizes.push_back(face.mNumIndices);
            for (unsigned i = 0; i < face.mNumIndices; ++i)
                m_raw.faceIndices.push_back(base + face.mIndices[i]);
            if (face.mNumIndices > 3) {
                ++m_out.polygonsAboveTriangles;
                if (!convex(mesh, face)) ++m_out.nonConvexPolygons;
            }
        }
    }

    // Convex and planar enough for a fan: every corner turns the same way about the
    // polygon's Newell normal.
    static bool convex(const aiMesh& mesh, const aiFace& face) {
        const unsigned n = face.mNumIndices;
        auto p = [&](unsigned i) {
            const aiVector3D& a = mesh.mVertices[face.mIndices[i % n]];
            return glm::dvec3(a.x, a.y, a.z);
        };
        glm::dvec3 normal(0.0);
        for (unsigned i = 0; i < n; ++i) normal += glm::cross(p(i), p(i + 1));
        for (unsigned i = 0; i < n; ++i)
            if (glm::dot(glm::cross(p(i + 1) - p(i), p(i + 2) - p(i + 1)), normal) < 0.0)
                return false;
        return true;
    }

    void addWeights(const aiMesh& mesh, const std::vector<glm::dvec3>& v, const glm::dmat4& M,
                    const Builder& builder, std::uint32_t base) {
        WeightReport& w = m_out.weights;
        for (unsigned b = 0; mesh.mBones && b < mesh.mNumBones; ++b) {
            const aiBone* bone = mesh.mBones[b];
            if (!bone) continue;
            if (bone->mNumWeights > 0 && !bone->mWeights) {  // bad-inputs 36
                if (w.invalidWeightsSkipped == 0)
                    w.firstInvalidWeight = place(*bone) + ": " + std::to_string(bone->mNumWeights) +
                                           " weights without a weight array";
                w.invalidWeightsSkipped += static_cast<int>(bone->mNumWeights);
                continue;
            }
            const int joint = builder.jointOf(bone->mName.C_Str());
            if (joint < 0) continue;
            const glm::dmat4& B = m_joints.bind[static_cast<size_t>(joint)];
            const glm::dmat4 offset = toGlm(bone->mOffsetMatrix);
            const glm::dmat4 toLocal = rigidInverse(B) * (invertible(offset) ? B * offset : M);
            for (unsigned k = 0; k < bone->mNumWeights; ++k) {
                const aiVertexWeight& vw = bone->mWeights[k];
                if (vw.mVertexId >= mesh.mNumVertices || !std::isfinite(vw.mWeight) ||
                    vw.mWeight < 0) {
                    if (w.invalidWeightsSkipped++ == 0) nameInvalid(*bone, k, mesh.mNumVertices);
                } else if (vw.mWeight == 0) {
                    ++w.zeroWeightsSkipped;
                } else {
                    const glm::dvec3 l(toLocal * glm::dvec4(v[vw.mVertexId], 1.0));
                    m_entries[base + vw.mVertexId].push_back({std::uint32_t(joint), vw.mWeight, l});
                }
            }
        }
    }

    // "mesh 'tri', joint 'tip'": where a weight problem is (describeWeights() names the first).
    std::string place(const aiBone& bone) const {
        return m_mesh + ", joint '" + core::boundedMessage(bone.mName.C_Str()) + "'";
    }
    void nameInvalid(const aiBone& bone, unsigned k, unsigned vertices) {
        const aiVertexWeight& vw = bone.mWeights[k];
        m_out.weights.firstInvalidWeight =
            vw.mVertexId >= vertices
                ? place(bone) + ", weight " + std::to_string(k) + ": vertex " +
                      std::to_string(vw.mVertexId) + " is out of range (" +
                      std::to_string(vertices) + " vertices)"
                : place(bone) + ", vertex " + std::to_string(vw.mVertexId) + ": weight " +
                      shortNumber(vw.mWeight) +
                      (std::isfinite(vw.mWeight) ? " is negative" : " is not finite");
    }

    void bindUnweighted(const Instance& in, const std::vector<glm::dvec3>& v, const glm::dmat4& M,
                        std::uint32_t base) {
        const aiMesh& mesh = *m_scene.mMeshes[in.mesh];
        const int carrier = jointOfNode(in.node);
        if (mesh.mNumBones == 0) ++m_out.rigidMeshes;
        for (std::uint32_t i = 0; i < mesh.mNumVertices; ++i) {
            if (!m_entries[base + i].empty() || carrier < 0) continue;
            if (mesh.mNumBones > 0) ++m_out.weights.unweightedVertices;
            const glm::dmat4 toLocal = rigidInverse(m_joints.bind[size_t(carrier)]) * M;
            m_entries[base + i].push_back(
                {std::uint32_t(carrier), 1.0, glm::dvec3(toLocal * glm::dvec4(v[i], 1.0))});
        }
    }

    void mergeRepeated(std::vector<Entry>& list) {
        for (size_t a = 0; a < list.size(); ++a)
            for (size_t b = a + 1; b < list.size();)
                if (list[b].joint == list[a].joint) {
                    list[a].weight += list[b].weight;
                    list.erase(list.begin() + std::ptrdiff_t(b));
                    ++m_out.weights.duplicateWeightsMerged;
                } else {
                    ++b;
                }
    }

    const aiScene& m_scene;
    const JointSet& m_joints;
    ImportReport& m_out;
    core::RawMesh m_raw;
    std::vector<std::vector<Entry>> m_entries;
    std::string m_mesh;  // meshLabel() of the mesh add() is reading
};

}  // namespace

std::optional<SkinBuild> buildSkin(const aiScene& scene, const NodeTable& nodes,
                                   bool ignoreSkinnedMeshTransform, const ImportOptions& options,
                                   const std::function<bool()>& cancelled, ImportReport& out,
                                   core::Report& report, const std::string& file) {
    const std::vector<Instance> list = instances(scene, nodes, out);
    if (list.empty()) {
        report.error(file, 0, "no mesh with faces is attached to the node hierarchy");
        return std::nullopt;
    }
    // Pass 1: the joints (bones first, then nodes of meshes that need a rigid carrier).
    Builder builder(scene, nodes, ignoreSkinnedMeshTransform, out);
    std::vector<bool> weighted;
    std::unordered_set<std::string> boneNames;
    for (const Instance& in : list) {
        const aiMesh& mesh = *scene.mMeshes[in.mesh];
        builder.collectBones(in);
        for (unsigned b = 0; mesh.mBones && b < mesh.mNumBones; ++b)
            if (mesh.mBones[b]) boneNames.insert(mesh.mBones[b]->mName.C_Str());
        scanWeights(mesh, weighted);
        if (std::find(weighted.begin(), weighted.end(), false) != weighted.end())
            builder.ensureNodeJoint(in.node);
    }
    out.bones = static_cast<int>(boneNames.size());
    if (builder.candidates().size() > static_cast<size_t>(core::kMaxJoints)) {
        report.error(file, 0, "more than " + std::to_string(core::kMaxJoints) + " joints");
        return std::nullopt;
    }
    SkinBuild build;
    build.joints = builder.finishJoints();
    // Pass 2: vertices, faces and influences.
    MeshMerger merger(scene, build.joints, out);
    size_t vertices = 0;
    for (const Instance& in : list) {
        if (cancelled()) return std::nullopt;
        vertices += scene.mMeshes[in.mesh]->mNumVertices;
        if (vertices > static_cast<size_t>(INT32_MAX)) {
            report.error(file, 0, "more than 2^31 vertices in all meshes");
            return std::nullopt;
        }
        merger.add(in, builder.meshWorld(in), builder);
    }
    build.mesh = merger.finish(std::clamp(options.maxInfluences, 1, core::kMaxInfluences));
    if (build.mesh.faceSizes.empty()) {
        report.error(file, 0, "the meshes have no polygon (points and lines are not imported)");
        return std::nullopt;
    }
    out.vertices = static_cast<int>(build.mesh.positions.size());
    out.faces = static_cast<int>(build.mesh.faceSizes.size());
    out.joints = static_cast<int>(build.joints.node.size());
    return build;
}

JointSet animatedNodeJoints(const aiScene& scene, const NodeTable& nodes) {
    std::vector<bool> animated(static_cast<size_t>(nodes.count()), false);
    for (unsigned a = 0; scene.mAnimations && a < scene.mNumAnimations; ++a) {
        const aiAnimation* anim = scene.mAnimations[a];
        for (unsigned c = 0; anim && anim->mChannels && c < anim->mNumChannels; ++c)
            if (const aiNodeAnim* ch = anim->mChannels[c]; ch) {
                const int n = nodes.find(ch->mNodeName.C_Str());
                if (n >= 0) animated[size_t(n)] = true;
            }
    }
    std::vector<bool> keep(animated);
    // Ancestors (not the root unless animated), then descendants (parents come first).
    for (int n = nodes.count() - 1; n >= 0; --n)
        if (keep[size_t(n)])
            for (int p = nodes.parents[size_t(n)]; p > 0; p = nodes.parents[size_t(p)])
                keep[size_t(p)] = true;
    for (int n = 1; n < nodes.count(); ++n)
        if (keep[size_t(nodes.parents[size_t(n)])]) keep[size_t(n)] = true;
    JointSet js;
    std::vector<int> jointOfNode(static_cast<size_t>(nodes.count()), -1);
    for (int n = 0; n < nodes.count(); ++n) {
        if (!keep[size_t(n)]) continue;
        int parent = -1;
        for (int p = nodes.parents[size_t(n)]; p >= 0 && parent < 0; p = nodes.parents[size_t(p)])
            parent = jointOfNode[size_t(p)];
        jointOfNode[size_t(n)] = static_cast<int>(js.node.size());
        js.node.push_back(n);
        js.skeleton.names.push_back(nodes.names[size_t(n)]);
        js.skeleton.parents.push_back(parent);
        js.bind.push_back(nodes.restWorld[size_t(n)]);
    }
    sanitizeNames(js.skeleton.names);
    js.bindPose = poseOfWorldMatrices(js.bind);
    return js;
}

}  // namespace import::internal
