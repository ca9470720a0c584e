// libFuzzer target for core::io::readBasemesh(): any bytes, read as .basemesh text. The
// reader must refuse with an error or return a mesh whose every table agrees with the
// others (SkinnedMesh's header), and that mesh must survive a write/read round trip.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <glm/vector_relational.hpp>

#include "core/io/basemesh_io.h"
#include "core/skeleton.h"
#include "fuzz/fuzz_checks.h"

namespace {

void checkInfluences(const core::SkinnedMesh& mesh) {
    const int k = mesh.influencesPerVertex();
    FUZZ_CHECK(k >= 1 && k <= core::kMaxInfluences, "influences per vertex out of range");
    FUZZ_CHECK(mesh.influences().size() == size_t(mesh.vertexCount()) * size_t(k),
               "influence count is not vertices x influencesPerVertex");
    FUZZ_CHECK(mesh.jointCountUsed() >= 0 && mesh.jointCountUsed() <= core::kMaxJoints,
               "jointCountUsed out of range");
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        double sum = 0.0;
        for (const core::Influence& in : mesh.influences(v)) {
            FUZZ_CHECK(std::isfinite(in.weight) && in.weight >= 0.0f, "bad weight");
            FUZZ_CHECK(fuzz::finite(in.local), "non-finite local position");
            FUZZ_CHECK(in.weight == 0.0f || int(in.joint) < mesh.jointCountUsed(),
                       "joint index at or past jointCountUsed");
            sum += in.weight;
        }
        FUZZ_CHECK(std::abs(sum - 1.0) < 1e-3, "weights do not sum to 1");
        const int slot = mesh.dominantSlot(v);
        FUZZ_CHECK(slot >= 0 && slot < k, "dominant slot out of range");
    }
}

void checkFaces(const core::SkinnedMesh& mesh) {
    const auto sizes = mesh.faceSizes();
    const auto offsets = mesh.faceOffsets();
    FUZZ_CHECK(offsets.size() == sizes.size() + 1 && offsets.front() == 0,
               "face offsets do not frame the faces");
    size_t triangles = 0;
    for (size_t f = 0; f < sizes.size(); ++f) {
        FUZZ_CHECK(sizes[f] >= 3, "face with fewer than 3 vertices");
        FUZZ_CHECK(offsets[f + 1] == offsets[f] + sizes[f], "face offsets disagree with sizes");
        triangles += sizes[f] - 2;
    }
    FUZZ_CHECK(offsets.back() == mesh.faceIndices().size(), "face indices count");
    FUZZ_CHECK(mesh.triangles().size() == 3 * triangles, "triangle count");
    const auto n = std::uint32_t(mesh.vertexCount());
    for (std::uint32_t i : mesh.faceIndices()) FUZZ_CHECK(i < n, "face index out of range");
    for (std::uint32_t i : mesh.triangles()) FUZZ_CHECK(i < n, "triangle index out of range");
}

void checkMesh(const core::SkinnedMesh& mesh) {
    FUZZ_CHECK(mesh.vertexCount() >= 1, "a mesh without vertices was accepted");
    const auto n = size_t(mesh.vertexCount());
    FUZZ_CHECK(mesh.uvs().size() == n && mesh.normals().size() == n, "per-vertex table sizes");
    for (size_t v = 0; v < n; ++v) {
        FUZZ_CHECK(fuzz::finite(mesh.positions()[v]), "non-finite position");
        const glm::vec2 uv = mesh.uvs()[v];
        FUZZ_CHECK(std::isfinite(uv.x) && std::isfinite(uv.y), "non-finite uv");
        FUZZ_CHECK(fuzz::finite(mesh.normals()[v]), "non-finite normal");
    }
    FUZZ_CHECK(glm::all(glm::lessThanEqual(mesh.boundsMin(), mesh.boundsMax())), "bounds");
    checkInfluences(mesh);
    checkFaces(mesh);
}

// The header promises readBasemesh(writeBasemesh(m)) reproduces m bit for bit.
void checkRoundTrip(const core::SkinnedMesh& mesh) {
    core::Report report;
    // Joint count 0 as in the first read: a known count would reset padding slots that
    // point past it, which is a change the reader is allowed to make.
    const auto again = core::io::readBasemesh(core::io::writeBasemesh(mesh), "again", 0, report);
    FUZZ_CHECK(again.has_value(), "the written mesh does not read back");
    const auto same = [](auto a, auto b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    };
    FUZZ_CHECK(same(again->positions(), mesh.positions()) && same(again->uvs(), mesh.uvs()) &&
                   same(again->influences(), mesh.influences()) &&
                   same(again->faceIndices(), mesh.faceIndices()) &&
                   same(again->faceSizes(), mesh.faceSizes()),
               "the written mesh reads back different");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    core::Report report;
    const auto mesh = core::io::readBasemesh(text, "fuzz.basemesh", 0, report);
    FUZZ_CHECK(mesh.has_value() != report.hasErrors(), "result and report disagree");
    if (!mesh) return 0;
    checkMesh(*mesh);
    checkRoundTrip(*mesh);
    return 0;
}
