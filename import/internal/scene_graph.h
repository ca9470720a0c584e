#pragma once
// The Assimp node hierarchy flattened into arrays (parents before children), with the
// rest (non-animated) local transforms in double precision. Internal to skinspect_import.

#include <assimp/matrix4x4.h>
#include <assimp/scene.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/pose.h"
#include "core/report.h"

namespace import::internal {

struct NodeTable {
    std::vector<const aiNode*> nodes;   // depth-first order: a parent precedes its children
    std::vector<int> parents;           // -1 for the root
    std::vector<std::string> names;     // aiNode::mName
    std::vector<glm::dmat4> restLocal;  // aiNode::mTransformation
    std::vector<glm::dmat4> restWorld;  // product of restLocal from the root down
    std::unordered_map<std::string, int> byName;  // first node in depth-first order
    int duplicateNames = 0;                       // nodes whose name an earlier node already has
    int reparented = 0;  // nodes whose mParent is not the node listing them (its mParent is used)

    int find(const std::string& name) const;  // node index or -1
    int count() const { return static_cast<int>(nodes.size()); }
};

// Walks the hierarchy from `root` (through mChildren; a node whose mParent names another,
// earlier node takes that one as its parent: Assimp's Half-Life MDL bones). Errors (nullopt): a
// null root or child pointer, a node reached twice (a loop or a shared child), more than kMaxNodes
// nodes or a depth beyond kMaxDepth (Assimp recurses too, so such files are rejected before it
// matters).
inline constexpr int kMaxNodes = 1 << 20;
inline constexpr int kMaxDepth = 1024;
std::optional<NodeTable> flattenNodes(const aiNode* root, core::Report& report,
                                      const std::string& file);

// world[i] = world[parent] * local[i]; `local` and `world` have table.count() entries.
void worldTransforms(const NodeTable& table, std::span<const glm::dmat4> local,
                     std::span<glm::dmat4> world);

// Assimp matrices are row-major (a1..a4 is the first row), GLM's are column-major.
glm::dmat4 toGlm(const aiMatrix4x4& m);

// A transform split into translation, rotation and the linear rest. `rotation` is the
// orthonormal part of the 3x3 block (columns normalised, a mirrored block gets its first
// axis negated first), so linear == mat3(rotation) * stretch up to shear.
struct RigidPart {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    bool finite = true;  // false when the matrix holds NaN/Inf or a zero-length axis
};
RigidPart rigidPart(const glm::dmat4& m);

bool isFinite(const glm::dmat4& m);

// The pose of world (bind) matrices: per joint the rigid part (rigidPart()) and, when some
// joint's 3x3 part differs from its rotation by more than 1e-6, Pose::scales[j] =
// transpose(R_j) * mat3(m_j), so that orientation * scale is the matrix's linear part and
// pose * inverse(bind) with a clip's world scale is exact (core::skinningMatrix). A joint
// that keeps its bind scale then has relative scale 1, which the seed-formula backends need.
core::Pose poseOfWorldMatrices(const std::vector<glm::dmat4>& matrices);

}  // namespace import::internal
