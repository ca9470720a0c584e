#pragma once
// glTF 2.0 skins checked against the file itself, for what Assimp 5.2.5 drops without a
// word or refuses without naming: a JOINTS_n index past its skin's joint list, a negative
// or non-finite WEIGHTS_n value (Assimp keeps only weights > 0 whose joint exists, so the
// vertex silently loses that influence), and a skin joint that indexes no node (Assimp
// refuses the file with "Array index N is out of bounds", naming neither). Internal.

#include <filesystem>
#include <optional>
#include <string>

namespace import::internal {

struct GltfSkinFindings {
    int invalidWeights = 0;  // weights Assimp dropped (the checks of glTF-Validator)
    // The first: "mesh 'tri', primitive 0, vertex 1, JOINTS_0 slot 1: joint 5 is not one of
    // the skin's 2 joints (weight 0.5)", or "..., WEIGHTS_0 slot 0 (joint 0): weight -0.25 is
    // negative" / "weight nan is not finite". Vertices are the file's (before Assimp joins them).
    std::string firstInvalidWeight;
    // "skin 0, joint 1: node 7 does not exist (the file has 3 nodes)"; empty when all exist.
    std::string missingJointNode;
};

// Checks every skin's joints, and the JOINTS_n / WEIGHTS_n of each mesh shown by a node
// with a skin (against that node's skin; a mesh once). Sets whose accessors are not VEC4
// of the types glTF allows, or differ in count, are not checked (Assimp reports those).
// Accessors are bounds-checked (gltf_container.h). nullopt when the container or its JSON
// cannot be read.
std::optional<GltfSkinFindings> checkGltfSkins(const std::filesystem::path& path);

}  // namespace import::internal
