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
#include "fuzz/fuzz_checks.h"

namespace {

void checkHierarchy(const core::Skeleton& s) {
    const int n = s.jointCount();
    FUZZ_CHECK(n >= 1 && n <= core::kMaxJoints, "joint count out of range");
    FUZZ_CHECK(int(s.parents().size()) == n && int(s.names().size()) == n, "table sizes");
    FUZZ_CHECK(!s.roots().empty(), "no root");
    for (int j = 0; j < n; ++j) {
        FUZZ_CHECK(s.parent(j) >= -1 && s.parent(j) < n && s.parent(j) != j, "parent out of range");
        FUZZ_CHECK(!s.name(j).empty() && s.findJoint(s.name(j)) == j,
                   "name does not find its joint");
        for (int c : s.children(j)) FUZZ_CHECK(c >= 0 && c < n && s.parent(c) == j, "child table");
    }
    // Parents first: each joint appears once, after its parent (so there is no cycle).
    std::vector<int> position(size_t(n), -1);
    const auto order = s.topologicalOrder();
    FUZZ_CHECK(int(order.size()) == n, "order does not cover every joint");
    for (int i = 0; i < n; ++i) {
        const int j = order[size_t(i)];
        FUZZ_CHECK(j >= 0 && j < n && position[size_t(j)] < 0, "order repeats a joint");
        position[size_t(j)] = i;
        const int p = s.parent(j);
        FUZZ_CHECK(p < 0 || position[size_t(p)] >= 0, "a child comes before its parent");
        FUZZ_CHECK(s.depth(j) == (p < 0 ? 0 : s.depth(p) + 1), "depth");
    }
}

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
    checkHierarchy(file->skeleton);
    checkBindPose(*file);
    checkRoundTrip(*file);
    return 0;
}
