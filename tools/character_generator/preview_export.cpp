// Seed linear blend skinning (lab question 6) for the posed previews.
#include "preview_export.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <glm/geometric.hpp>

#include "core/quaternion.h"

namespace chargen {
namespace {

glm::vec3 skinVertex(const core::SkinnedMesh& mesh, const core::Pose& pose, int v) {
    glm::vec3 y(0.0f);
    for (const core::Influence& in : mesh.influences(v)) {
        if (in.weight == 0.0f) continue;
        const size_t j = in.joint;
        y += in.weight * (pose.positions[j] + core::applyRotation(pose.orientations[j], in.local));
    }
    return y;
}

}  // namespace

bool writePosedObj(const std::filesystem::path& path, const core::SkinnedMesh& mesh,
                   const core::Pose& pose, const std::string& texture) {
    std::ofstream out(path);
    if (!out) return false;
    if (!texture.empty()) {
        std::filesystem::path mtl = path;
        mtl.replace_extension(".mtl");
        std::ofstream m(mtl);
        m << "newmtl skin\nKd 1 1 1\nmap_Kd " << texture << "\n";
        out << "mtllib " << mtl.filename().string() << "\nusemtl skin\n";
    }
    char line[128];
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const glm::vec3 p = skinVertex(mesh, pose, v);
        std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
        out << line;
    }
    for (const glm::vec2& uv : mesh.uvs()) {
        std::snprintf(line, sizeof line, "vt %.6f %.6f\n", uv.x, uv.y);
        out << line;
    }
    const auto tris = mesh.triangles();
    for (size_t t = 0; t + 2 < tris.size(); t += 3) {
        std::snprintf(line, sizeof line, "f %u/%u %u/%u %u/%u\n", tris[t] + 1, tris[t] + 1,
                      tris[t + 1] + 1, tris[t + 1] + 1, tris[t + 2] + 1, tris[t + 2] + 1);
        out << line;
    }
    return static_cast<bool>(out);
}

}  // namespace chargen
