// Flattening of the Assimp node tree and transform helpers.
#include "import/internal/scene_graph.h"

#include <cmath>
#include <unordered_set>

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

std::optional<NodeTable> flattenNodes(const aiNode* root, core::Report& report,
                                      const std::string& file) {
    if (!root) {
        report.error(file, 0, "the scene has no root node");
        return std::nullopt;
    }
    NodeTable t;
    std::unordered_set<const aiNode*> seen;
    // Explicit stack instead of recursion: a hostile depth cannot overflow ours.
    struct Item {
        const aiNode* node;
        int parent;
        int depth;
    };
    std::vector<Item> stack{{root, -1, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (!item.node) {
            report.error(file, 0, "a node of the scene graph is null");
            return std::nullopt;
        }
        if (!seen.insert(item.node).second) {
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
        t.parents.push_back(item.parent);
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

}  // namespace import::internal
