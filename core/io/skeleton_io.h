#pragma once
// Reader and writer of ".skeleton": one line per joint, `name parent`, optionally followed
// by the joint's bind transform `px py pz qx qy qz qw` (world space). See docs/formats.md.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/pose.h"
#include "core/report.h"
#include "core/skeleton.h"

namespace core::io {

struct SkeletonFile {
    Skeleton skeleton;
    std::optional<Pose> bindPose;  // present when every line carries a bind transform
};

// Parses a whole .skeleton text; nullopt with errors in `report` on any problem.
std::optional<SkeletonFile> readSkeleton(std::string_view text, const std::string& fileName,
                                         Report& report);
std::optional<SkeletonFile> readSkeletonFile(const std::filesystem::path& path, Report& report);

// `bindPose` (optional, joint count must match) is written as the extra columns.
std::string writeSkeleton(const Skeleton& skeleton, const Pose* bindPose = nullptr);
bool writeSkeletonFile(const std::filesystem::path& path, const Skeleton& skeleton,
                       const Pose* bindPose, Report& report);

}  // namespace core::io
