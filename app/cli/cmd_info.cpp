// skinspect-cli info FILE…: counts, joint tree, frames and duration, weight statistics,
// bind residual. With --joint NAME: that joint's matrix chain and twist instead
// (info_joint.h).

#include <cstdio>
#include <functional>

#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/info_joint.h"
#include "app/cli/loaded_files.h"
#include "app/cli/shared_options.h"
#include "core/mesh_stats.h"

namespace cli {
namespace {

const char* bindSourceText(core::BindPoseSource s) {
    switch (s) {
        case core::BindPoseSource::SkeletonFile:
            return "from the .skeleton file";
        case core::BindPoseSource::FittedFromMesh:
            return "fitted from the mesh's local coordinates";
        case core::BindPoseSource::Imported:
            return "imported";
    }
    return "";
}

void printJointTree(const core::Skeleton& skeleton,
                    const std::vector<core::JointWeightStats>* stats) {
    std::function<void(int, int)> print = [&](int joint, int depth) {
        std::printf("    %*s%d %s", depth * 2, "", joint, skeleton.name(joint).c_str());
        if (stats) {
            const core::JointWeightStats& s = (*stats)[static_cast<size_t>(joint)];
            if (s.vertexCount > 0)
                std::printf("  (%d vertices, max weight %.3g)", s.vertexCount, s.maxWeight);
            else
                std::printf("  (no vertex)");
        }
        std::printf("\n");
        for (int child : skeleton.children(joint)) print(child, depth + 1);
    };
    for (int root : skeleton.roots()) print(root, 0);
}

void printCharacter(const LoadedFile& f) {
    const core::Character& c = *f.character;
    const core::SkinnedMesh& m = c.mesh;
    std::printf("%s: character '%s'\n", f.path.c_str(), c.name.c_str());
    std::printf("  vertices %d, polygons %d, triangles %d\n", m.vertexCount(), m.faceCount(),
                m.triangleCount());
    const glm::vec3 lo = m.boundsMin(), hi = m.boundsMax();
    std::printf("  bounds (%.4g, %.4g, %.4g) .. (%.4g, %.4g, %.4g), size %.4g\n", lo.x, lo.y, lo.z,
                hi.x, hi.y, hi.z, m.size());
    const std::string source = c.bindPoseSource == core::BindPoseSource::Imported ? "from the file"
                               : c.skeleton.isFlat()
                                   ? "no .skeleton file: flat, named by index"
                                   : core::skeletonPathFor(f.path).filename().string();
    std::printf("  joints %d (%s)\n", c.skeleton.jointCount(), source.c_str());
    std::printf("  bind pose %s\n", bindSourceText(c.bindPoseSource));
    std::printf("  bind residual %.3g m\n", core::bindResidual(c));
    const core::InfluenceStats s = core::influenceStats(m);
    std::printf("  influences per vertex %d; vertices by non-zero influences:",
                m.influencesPerVertex());
    for (size_t k = 0; k < s.nonZeroHistogram.size(); ++k)
        if (s.nonZeroHistogram[k] > 0) std::printf(" %zu:%d", k, s.nonZeroHistogram[k]);
    std::printf("\n  weight sums %.7g .. %.7g, smallest non-zero weight %.3g\n", s.minWeightSum,
                s.maxWeightSum, s.minNonZeroWeight);
    const auto stats = core::jointWeightStats(m, c.skeleton.jointCount());
    std::printf("  joint tree:\n");
    printJointTree(c.skeleton, &stats);
}

void printAnimation(const std::string& path, const core::Animation& a) {
    std::printf("%s: animation '%s'\n", path.c_str(), a.name().c_str());
    std::printf("  frames %d, joints %d, key rate %g per second\n", a.frameCount(), a.jointCount(),
                a.keyRate());
    std::printf("  duration %.4g s looping, %.4g s played once\n", a.duration(true),
                a.duration(false));
}

void printSkeleton(const LoadedFile& f) {
    const core::Skeleton& s = f.skeleton->skeleton;
    std::printf("%s: skeleton, %d joints, %zu roots, bind pose %s\n", f.path.c_str(),
                s.jointCount(), s.roots().size(),
                f.skeleton->bindPose ? "included" : "not included");
    printJointTree(s, nullptr);
}

}  // namespace

const CommandSpec& infoCommand() {
    static const CommandSpec spec{
        "info",
        "counts, joint tree, frames and duration, weights and bind residual of each file; "
        "with --joint, one joint's matrix chain and twist instead",
        "skinspect-cli info FILE...\n"
        "skinspect-cli info FILE... --joint NAME|INDEX [--anim A] [--clip C] [--time T] "
        "[--dqs]\n"
        "                   [--once] [--nearest] [--interp local|world] [--allow-partial]",
        "FILE",
        "Seed files (.basemesh, .skeleton, .animation) or imported models.",
        {{"joint", "NAME|INDEX",
          "Instead of the summaries: this joint's matrix chain at --time (local TRS, parent "
          "world, world, inverse bind, skinning matrix, determinant) and its twist about the "
          "bone axis. The character is the first among FILE."},
         {"dqs", nullptr, "With --joint: also the skinning transform's unit dual quaternion."},
         kAnimOption,
         {"clip", "NAME|INDEX",
          "Which clip, of --anim or of FILE, by name or index (default: the first)."},
         kTimeOption,
         kOnceOption,
         kNearestOption,
         kInterpOption,
         kAllowPartialOption},
        "The options other than --joint go with --joint only."};
    return spec;
}

int runInfo(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(infoCommand(), args, o))
        return *handled;
    if (o.positional.empty()) return usageError(infoCommand(), "no FILE given");
    const bool poseOptions = !o.values.empty() || !o.flags.empty();
    if (poseOptions && !o.value("joint"))
        return usageError(infoCommand(), "the pose options need --joint");
    if (o.value("joint")) return runInfoJoint(o);
    int exitCode = 0;
    for (const LoadedFile& f : loadFiles(o.positional)) {
        if (!f.ok()) {
            std::fprintf(stderr, "%s", f.report.text().c_str());
            exitCode = 2;
            continue;
        }
        if (f.character) printCharacter(f);
        if (f.animation) printAnimation(f.path, *f.animation);
        for (const core::Animation& clip : f.clips) printAnimation(f.path, clip);
        if (!f.importReport.empty()) std::printf("%s", f.importReport.c_str());
        if (f.skeleton) printSkeleton(f);
        for (const core::Diagnostic& d : f.report.items()) std::printf("  %s\n", d.text().c_str());
    }
    return exitCode;
}

}  // namespace cli
