// libFuzzer target for core::io::readSkeleton(): any bytes, read as .skeleton text. An
// accepted skeleton has parents in range and no cycle, a parents-first order that covers
// every joint once, names that find their joint, a unit finite bind pose when present, and
// it reads back the same after writeSkeleton().
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/io/skeleton_io.h"
#include "fuzz/character_checks.h"

namespace {

void checkBindPose(const core::io::SkeletonFile& file) {
    if (!file.bindPose) return;
    FUZZ_CHECK(file.bindPose->jointCount() == file.skeleton.jointCount(), "bind pose size");
    FUZZ_CHECK(fuzz::finitePose(*file.bindPose), "non-finite bind pose");
    FUZZ_CHECK(fuzz::unitOrientations(*file.bindPose), "non-unit bind orientation");
}

void checkRoundTrip(const core::io::SkeletonFile& file) {
    const core::Pose* bind = file.bindPose ? &*file.bindPose : nullptr;
    core::Report report;
    const auto again =
        core::io::readSkeleton(core::io::writeSkeleton(file.skeleton, bind), "again", report);
    FUZZ_CHECK(again.has_value(), "the written skeleton does not read back");
    const auto same = [](auto a, auto b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end());
    };
    FUZZ_CHECK(same(again->skeleton.names(), file.skeleton.names()) &&
                   same(again->skeleton.parents(), file.skeleton.parents()),
               "the written skeleton reads back different");
    FUZZ_CHECK(again->bindPose.has_value() == file.bindPose.has_value(), "bind pose lost");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    core::Report report;
    const auto file = core::io::readSkeleton(text, "fuzz.skeleton", report);
    FUZZ_CHECK(file.has_value() != report.hasErrors(), "result and report disagree");
    if (!file) return 0;
    fuzz::checkHierarchy(file->skeleton);
    checkBindPose(*file);
    checkRoundTrip(*file);
    return 0;
}
