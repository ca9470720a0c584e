// Flattening of the Assimp node tree and transform helpers.
#include "import/internal/scene_graph.h"

#include <cmath>
#include <unordered_map>

#include <glm/gtc/matrix_transform.hpp>

namespace import::internal {

int NodeTable::find(const std::string& name) const {
    const auto it = byName.find(name);
    return it == byName.end() ? -1 : it->second;
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
    const ai_real* rows[4] = {&m.a1, &m.b1, &m.c1, &m.d1};
    glm::dmat4 out(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[c][r] = static_cast<double>(rows[r][c]);
    return out;
}

bool isFinite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

namespace {

struct Item {
    const aiNode* node;
    int parent;
    int depth;
};

// The node's parent: the node listing it as a child, unless its own mParent names another
// node already in the table. Assimp 5.2.5's Half-Life MDL loader lists every bone under
// one "<MDL_bones>" node but gives each bone transform relative to its parent bone, which
// only mParent names. Taking an earlier node keeps parents before children.
int parentOf(const Item& item, const std::unordered_map<const aiNode*, int>& seen, NodeTable& t) {
    if (item.parent < 0 || !item.node->mParent ||
        item.node->mParent == t.nodes[size_t(item.parent)])
        return item.parent;
    const auto it = seen.find(item.node->mParent);
    if (it == seen.end() || it->second >= t.count() - 1) return item.parent;
    ++t.reparented;
    return it->second;
}

}  // namespace

std::optional<NodeTable> flattenNodes(const aiNode* root, core::Report& report,
                                      const std::string& file) {
    if (!root) {
        report.error(file, 0, "the scene has no root node");
        return std::nullopt;
    }
    NodeTable t;
    std::unordered_map<const aiNode*, int> seen;  // node -> index
    // Explicit stack instead of recursion: a hostile depth cannot overflow ours.
    std::vector<Item> stack{{root, -1, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (!item.node) {
            report.error(file, 0, "a node of the scene graph is null");
            return std::nullopt;
        }
        if (!seen.emplace(item.node, t.count()).second) {
            report.error(file, 0,
                         "node '" + std::string(item.node->mName.C_Str()) +
                             "' is reached twice (a loop in the node hierarchy)");
            return std::nullopt;
        }
        if (t.count() >= kMaxNodes || item.depth > kMaxDepth) {
            report.error(file, 0, "the node hierarchy is too large or too deep");
            return std::nullopt;
        }
        const int index = t.count();
        t.nodes.push_back(item.node);
        t.parents.push_back(parentOf(item, seen, t));
        t.names.emplace_back(item.node->mName.C_Str());
        t.restLocal.push_back(toGlm(item.node->mTransformation));
        if (!t.byName.emplace(t.names.back(), index).second) ++t.duplicateNames;
        if (item.node->mNumChildren > 0 && !item.node->mChildren) {
            report.error(file, 0, "node '" + t.names.back() + "' has children but no array");
            return std::nullopt;
        }
        // Reverse push keeps the children in file order when popped.
        for (unsigned i = item.node->mNumChildren; i-- > 0;)
            stack.push_back({item.node->mChildren[i], index, item.depth + 1});
    }
    t.restWorld.resize(t.nodes.size());
    worldTransforms(t, t.restLocal, t.restWorld);
    return t;
}

void worldTransforms(const NodeTable& table, std::span<const glm::dmat4> local,
                     std::span<glm::dmat4> world) {
    for (int i = 0; i < table.count(); ++i) {
        const int p = table.parents[static_cast<size_t>(i)];
        world[static_cast<size_t>(i)] =
            p < 0 ? local[static_cast<size_t>(i)]
                  : world[static_cast<size_t>(p)] * local[static_cast<size_t>(i)];
    }
}

RigidPart rigidPart(const glm::dmat4& m) {
    RigidPart out;
    out.translation = glm::dvec3(m[3]);
    glm::dmat3 l(m);
    if (glm::determinant(l) < 0.0) l[0] = -l[0];
    for (int c = 0; c < 3; ++c) {
        const double len = glm::length(l[c]);
        if (!(len > 1e-12) || !std::isfinite(len)) {
            out.finite = false;
            return out;
        }
        l[c] /= len;
    }
    // Gram-Schmidt on top of the column normalisation: with shear the columns are not
    // orthogonal, and quat_cast expects a rotation.
    l[1] = glm::normalize(l[1] - glm::dot(l[1], l[0]) * l[0]);
    l[2] = glm::cross(l[0], l[1]);
    out.rotation = glm::normalize(glm::quat_cast(l));
    out.finite = std::isfinite(out.translation.x + out.translation.y + out.translation.z);
    return out;
}

core::Pose poseOfWorldMatrices(const std::vector<glm::dmat4>& bind) {
    core::Pose pose(static_cast<int>(bind.size()));
    std::vector<glm::mat3> scales(bind.size(), glm::mat3(1.0f));
    bool scaled = false;
    for (size_t j = 0; j < bind.size(); ++j) {
        const RigidPart r = rigidPart(bind[j]);
        pose.positions[j] = glm::vec3(r.translation);
        pose.orientations[j] = glm::quat(r.rotation);
        if (!r.finite) continue;
        const glm::dmat3 s = glm::transpose(glm::mat3_cast(r.rotation)) * glm::dmat3(bind[j]);
        scales[j] = glm::mat3(s);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k)
                scaled = scaled || std::abs(s[c][k] - (c == k ? 1.0 : 0.0)) > 1e-6;
    }
    if (scaled) pose.scales = std::move(scales);
    return pose;
}

}  // namespace import::internal
