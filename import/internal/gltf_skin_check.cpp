// checkGltfSkins(): glTF 2.0 skins (specification 3.7.3 "Skins") against their meshes'
// JOINTS_n / WEIGHTS_n, with glTF-Validator's checks ACCESSOR_JOINTS_INDEX_OOB,
// ACCESSOR_WEIGHTS_NEGATIVE, ACCESSOR_INVALID_FLOAT, and skin joints that index no node.
#include "import/internal/gltf_skin_check.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/report.h"
#include "import/internal/gltf_container.h"

namespace import::internal {
namespace {

using gltf::Json;

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// "mesh 'name'", or "mesh N" when it has none.
std::string meshLabel(const Json& mesh, std::uint64_t index) {
    const auto name = mesh.find("name");
    if (name != mesh.end() && name->is_string() && !name->get<std::string>().empty())
        return "mesh '" + core::boundedMessage(name->get<std::string>()) + "'";
    return "mesh " + std::to_string(index);
}

// The skins' joint counts; the first joint that indexes no node into `out`.
std::vector<size_t> skinJointCounts(const Json& root, GltfSkinFindings& out) {
    const auto nodes = root.find("nodes");
    const size_t nodeCount = nodes != root.end() && nodes->is_array() ? nodes->size() : 0;
    std::vector<size_t> counts;
    const auto skins = root.find("skins");
    if (skins == root.end() || !skins->is_array()) return counts;
    for (size_t s = 0; s < skins->size(); ++s) {
        const Json& skin = (*skins)[s];
        const auto joints = skin.is_object() ? skin.find("joints") : skin.end();
        const bool list = joints != skin.end() && joints->is_array();
        counts.push_back(list ? joints->size() : 0);
        for (size_t j = 0; list && j < joints->size() && out.missingJointNode.empty(); ++j) {
            const Json& n = (*joints)[j];
            if (n.is_number_unsigned() && n.get<std::uint64_t>() < nodeCount) continue;
            out.missingJointNode = "skin " + std::to_string(s) + ", joint " + std::to_string(j) +
                                   ": node " + (n.is_number() ? n.dump() : "(not a number)") +
                                   " does not exist (the file has " + std::to_string(nodeCount) +
                                   " nodes)";
        }
    }
    return counts;
}

bool jointsType(const gltf::Accessor& a) {
    return a.components == 4 && (a.componentType == 5121 || a.componentType == 5123) &&
           !a.normalized;
}
bool weightsType(const gltf::Accessor& a) {
    return a.components == 4 &&
           (a.componentType == 5126 ||
            (a.normalized && (a.componentType == 5121 || a.componentType == 5123)));
}

// The problem of one weight ("" when it is valid): Assimp keeps only weights > 0 whose
// joint is in the skin.
std::string weightProblem(double joint, double weight, size_t jointCount) {
    if (!std::isfinite(weight)) return "weight " + number(weight) + " is not finite";
    if (weight < 0.0) return "weight " + number(weight) + " is negative";
    if (weight > 0.0 && joint >= double(jointCount))
        return "joint " + number(joint) + " is not one of the skin's " +
               std::to_string(jointCount) + " joints (weight " + number(weight) + ")";
    return {};
}

// One JOINTS_n / WEIGHTS_n pair of a primitive whose skin has `jointCount` joints.
void checkSet(const gltf::Accessor& joints, const gltf::Accessor& weights, size_t jointCount,
              const std::string& where, int set, GltfSkinFindings& out) {
    for (size_t v = 0; v < joints.count; ++v)
        for (int c = 0; c < 4; ++c) {
            const double weight = weights.value(v, c), joint = joints.value(v, c);
            const std::string problem = weightProblem(joint, weight, jointCount);
            if (problem.empty() || out.invalidWeights++ > 0) continue;
            // The slot is the joint's when the joint is wrong, else the weight's.
            const bool badJoint = std::isfinite(weight) && weight > 0.0;
            out.firstInvalidWeight = where + ", vertex " + std::to_string(v) + ", " +
                                     (badJoint ? "JOINTS_" : "WEIGHTS_") + std::to_string(set) +
                                     " slot " + std::to_string(c) +
                                     (badJoint ? "" : " (joint " + number(joint) + ")") + ": " +
                                     problem;
        }
}

void checkMesh(gltf::Document& doc, const Json& mesh, std::uint64_t index, size_t jointCount,
               GltfSkinFindings& out) {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array()) return;
    for (size_t p = 0; p < primitives->size(); ++p) {
        const Json& primitive = (*primitives)[p];
        const auto attributes =
            primitive.is_object() ? primitive.find("attributes") : primitive.end();
        if (attributes == primitive.end() || !attributes->is_object()) continue;
        for (int set = 0; set < 8; ++set) {
            const std::string n = std::to_string(set);
            const auto ji = gltf::unsignedMember(*attributes, ("JOINTS_" + n).c_str());
            const auto wi = gltf::unsignedMember(*attributes, ("WEIGHTS_" + n).c_str());
            if (!ji || !wi) break;
            std::string problem;
            const std::optional<gltf::Accessor> joints = doc.accessor(*ji, problem);
            const std::optional<gltf::Accessor> weights = doc.accessor(*wi, problem);
            if (!joints || !weights || !jointsType(*joints) || !weightsType(*weights) ||
                joints->count != weights->count)
                continue;
            checkSet(*joints, *weights, jointCount,
                     meshLabel(mesh, index) + ", primitive " + std::to_string(p), set, out);
        }
    }
}

}  // namespace

std::optional<GltfSkinFindings> checkGltfSkins(const std::filesystem::path& path) {
    std::string problem;
    std::optional<gltf::Document> doc = gltf::Document::read(path, problem);
    if (!doc) return std::nullopt;
    GltfSkinFindings out;
    const Json& root = doc->root();
    const std::vector<size_t> jointCounts = skinJointCounts(root, out);
    const auto nodes = root.find("nodes");
    if (nodes == root.end() || !nodes->is_array()) return out;
    std::set<std::uint64_t> checked;
    for (const Json& node : *nodes) {
        if (!node.is_object()) continue;
        const auto mesh = gltf::unsignedMember(node, "mesh");
        const auto skin = gltf::unsignedMember(node, "skin");
        if (!mesh || !skin || *skin >= jointCounts.size() || !checked.insert(*mesh).second)
            continue;
        if (const Json* m = gltf::element(root, "meshes", *mesh))
            checkMesh(*doc, *m, *mesh, jointCounts[*skin], out);
    }
    return out;
}

}  // namespace import::internal
