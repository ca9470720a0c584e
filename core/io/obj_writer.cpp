#include "core/io/obj_writer.h"

#include "core/io/atomic_file.h"

#include <charconv>
#include <fstream>

#include "core/assert.h"

namespace core::io {
namespace {

void appendFloat(std::string& out, float value) {
    char buf[32];
    const auto result = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, result.ptr);
}

void appendVec(std::string& out, const char* tag, std::span<const float> values) {
    out += tag;
    for (float v : values) {
        out += ' ';
        appendFloat(out, v);
    }
    out += '\n';
}

}  // namespace

std::string writeObj(const SkinnedMesh& mesh, std::span<const glm::vec3> positions,
                     std::span<const glm::vec3> normals, const std::string& comment) {
    const size_t count = static_cast<size_t>(mesh.vertexCount());
    SKIN_ASSERT(positions.size() == count, "core::io::writeObj(): positions size");
    SKIN_ASSERT(normals.empty() || normals.size() == count, "core::io::writeObj(): normals size");
    std::string out;
    out.reserve(count * 96 + mesh.faceIndices().size() * 24);
    if (!comment.empty()) out += "# " + comment + '\n';
    for (const glm::vec3& p : positions) appendVec(out, "v", {&p.x, 3});
    for (const glm::vec2& t : mesh.uvs()) appendVec(out, "vt", {&t.x, 2});
    for (const glm::vec3& n : normals) appendVec(out, "vn", {&n.x, 3});
    const auto sizes = mesh.faceSizes();
    const auto offsets = mesh.faceOffsets();
    const auto indices = mesh.faceIndices();
    for (size_t f = 0; f < sizes.size(); ++f) {
        out += 'f';
        for (uint32_t k = 0; k < sizes[f]; ++k) {
            const std::string i = std::to_string(indices[offsets[f] + k] + 1);  // OBJ is 1-based
            out += ' ' + i + '/' + i;
            if (!normals.empty()) out += '/' + i;
        }
        out += '\n';
    }
    return out;
}

bool writeObjFile(const std::filesystem::path& path, const SkinnedMesh& mesh,
                  std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                  const std::string& comment, Report& report) {
    return writeFileAtomically(path, writeObj(mesh, positions, normals, comment), report);
}

}  // namespace core::io
