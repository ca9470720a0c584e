// libFuzzer target for core::io::readBasemesh(): any bytes, read as .basemesh text. The
// reader must refuse with an error or return a mesh whose every table agrees with the
// others (SkinnedMesh's header), and that mesh must survive a write/read round trip.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/basemesh_io.h"
#include "fuzz/character_checks.h"

namespace {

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
    fuzz::checkMesh(*mesh);
    checkRoundTrip(*mesh);
    return 0;
}
