// skinspect-generate-character OUTDIR [--obj CLIP:FRAME:FILE.obj]... [--threads N]
//
// Writes the shipped character into OUTDIR (mesh/body.basemesh, mesh/body.skeleton with
// the bind transforms, anim/*.animation, texture/texture.png). The output depends only on
// this program: no clock, no random seed, no unordered iteration, and the thread count
// changes nothing. --obj also writes the mesh skinned (seed LBS) with a clip's key frame,
// for previews (see render_preview.py). See docs/character.md.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "animation_clips.h"
#include "core/io/animation_io.h"
#include "core/io/basemesh_io.h"
#include "core/io/skeleton_io.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"
#include "core/skinning/palette_mesh.h"
#include "implicit_body.h"
#include "mesh_cleanup.h"
#include "polygonise.h"
#include "preview_export.h"
#include "skeleton_def.h"
#include "texture.h"
#include "weights.h"

namespace fs = std::filesystem;
using namespace chargen;

namespace {

constexpr int kTargetVertices = 25000;

struct ObjRequest {
    std::string clip;
    int frame = 0;
    fs::path file;
};

struct Clock {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
};

int fail(const std::string& message) {
    std::fprintf(stderr, "skinspect-generate-character: %s\n", message.c_str());
    return 1;
}

core::Pose bindPose() {
    const Rig& r = rig();
    core::Pose pose(r.jointCount());
    for (int j = 0; j < r.jointCount(); ++j)
        pose.positions[static_cast<size_t>(j)] = glm::vec3(r.bindPositions[static_cast<size_t>(j)]);
    return pose;
}

// The polygonised, simplified and relaxed surface; empty on failure.
TriMesh buildSurface(const Body& body, int threads, std::string& log) {
    GridSpec g;
    g.cell = 0.0025;
    // Offset so no flat face of a rounded box lies on a grid plane (zero corner values).
    g.origin = {-0.95 + 0.000371, -0.03 + 0.000913, -0.16 + 0.000577};
    g.cellsX = 768;
    g.cellsY = 736;
    g.cellsZ = 192;
    TriMesh m = polygonise(body, g, threads);
    keepLargestComponent(m);
    log += "marching tetrahedra: " + std::to_string(m.positions.size()) + " vertices, " +
           std::to_string(m.indices.size() / 3) + " triangles; " + checkMesh(m).text() + "\n";
    if (!simplify(m, kTargetVertices, log)) return {};
    relax(m, body, 3);
    const MeshCheck check = checkMesh(m);
    log += "after relaxation: " + check.text() + ", folds " + std::to_string(countFolds(m, body)) +
           "\n";
    if (!check.ok()) return {};
    return m;
}

std::optional<core::SkinnedMesh> buildSkinnedMesh(const TriMesh& m, const Body& body,
                                                  const core::Pose& bind, core::Report& report) {
    const std::vector<VertexWeights> weights = computeWeights(m, body);
    core::RawMesh raw;
    raw.influencesPerVertex = core::kSeedInfluences;
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const glm::vec3 x(m.positions[v]);
        raw.positions.push_back(x);
        raw.uvs.push_back(uvOf(m.positions[v]));
        // Weights rounded to float, the largest one absorbing the rounding so they sum to 1.
        float w[4];
        double rest = 1.0;
        for (int k = 3; k >= 1; --k) {
            w[k] = static_cast<float>(weights[v].weights[static_cast<size_t>(k)]);
            rest -= w[k];
        }
        w[0] = static_cast<float>(rest);
        for (int k = 0; k < 4; ++k) {
            core::Influence in;
            if (w[k] > 0.0f) {
                const size_t j = static_cast<size_t>(weights[v].joints[static_cast<size_t>(k)]);
                in.joint = static_cast<std::uint32_t>(j);
                in.weight = w[k];
                // local = conj(q_bind) (x - p_bind); the bind orientations are the identity.
                // Differences of the stored floats, computed exactly in double.
                const glm::dvec3 d = glm::dvec3(x) - glm::dvec3(bind.positions[j]);
                const glm::dquat qb(bind.orientations[j]);
                in.local = glm::vec3(glm::conjugate(qb) * d);
            }
            raw.influences.push_back(in);
        }
    }
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        raw.faceSizes.push_back(3);
        raw.faceIndices.insert(raw.faceIndices.end(), m.indices.begin() + t,
                               m.indices.begin() + t + 3);
    }
    return core::buildMesh(std::move(raw), kJointCount, report, "body.basemesh");
}

// Writes every clip to OUTDIR/anim, and the posed OBJs requested for it.
bool writeClips(const fs::path& out, const core::SkinnedMesh& mesh,
                const std::vector<ObjRequest>& objs, core::Report& report) {
    for (const ClipDef& def : clipDefs()) {
        std::vector<WorldPose> keys;
        if (def.name == "bind_pose") {
            WorldPose w;
            for (int j = 0; j < kJointCount; ++j) {
                w.positions.push_back(rig().bindPositions[static_cast<size_t>(j)]);
                w.orientations.emplace_back(1, 0, 0, 0);
            }
            keys.push_back(w);
        } else {
            keys = makeClip(def.name);
        }
        std::optional<core::Animation> clip =
            core::buildAnimation(toRawAnimation(def.name, keys), report, def.name + ".animation");
        if (!clip ||
            !core::io::writeAnimationFile(out / "anim" / (def.name + ".animation"), *clip, report))
            return false;
        for (const ObjRequest& req : objs) {
            if (req.clip != def.name) continue;
            if (req.frame < 0 || req.frame >= clip->frameCount()) {
                report.error(req.file.string(), 0, "--obj frame out of range");
                return false;
            }
            if (!writePosedObj(req.file, mesh, clip->key(req.frame),
                               fs::absolute(out / "texture" / "texture.png").string())) {
                report.error(req.file.string(), 0, "cannot write the OBJ");
                return false;
            }
        }
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2)
        return fail(
            "usage: skinspect-generate-character OUTDIR [--obj CLIP:FRAME:FILE.obj]... [--threads "
            "N]");
    const fs::path out = argv[1];
    std::vector<ObjRequest> objs;
    int threads = static_cast<int>(std::min(4u, std::max(1u, std::thread::hardware_concurrency())));
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--threads" && i + 1 < argc) {
            threads = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--obj" && i + 1 < argc) {
            const std::string spec = argv[++i];
            const size_t c1 = spec.find(':'), c2 = spec.find(':', c1 + 1);
            if (c1 == std::string::npos || c2 == std::string::npos)
                return fail("bad --obj " + spec);
            objs.push_back({spec.substr(0, c1), std::atoi(spec.substr(c1 + 1, c2 - c1 - 1).c_str()),
                            spec.substr(c2 + 1)});
        } else {
            return fail("unknown argument " + a);
        }
    }
    Clock clock;
    const Body body;
    std::string log;
    const TriMesh surface = buildSurface(body, threads, log);
    std::printf("%s", log.c_str());
    if (surface.indices.empty()) return fail("the surface did not pass the manifold checks");

    core::Report report;
    core::RawSkeleton rawSkeleton;
    rawSkeleton.names = rig().names;
    rawSkeleton.parents = rig().parents;
    const std::optional<core::Skeleton> skeleton =
        core::buildSkeleton(rawSkeleton, report, "body.skeleton");
    const core::Pose bind = bindPose();
    const std::optional<core::SkinnedMesh> mesh = buildSkinnedMesh(surface, body, bind, report);
    if (!skeleton || !mesh || report.hasErrors()) return fail(report.text());
    const double residual = core::perInfluenceBindResidual(*mesh, bind);
    std::printf("mesh: %d vertices, %d triangles, bind residual %.3g m\n", mesh->vertexCount(),
                mesh->triangleCount(), residual);
    if (residual > 1e-6) return fail("bind residual above 1e-6 m");

    std::error_code ec;
    for (const char* dir : {"mesh", "anim", "texture"}) fs::create_directories(out / dir, ec);
    if (!core::io::writeSkeletonFile(out / "mesh" / "body.skeleton", *skeleton, &bind, report) ||
        !core::io::writeBasemeshFile(out / "mesh" / "body.basemesh", *mesh, report))
        return fail(report.text());
    if (!writeClips(out, *mesh, objs, report)) return fail(report.text());
    const QImage texture = makeTexture(body);
    const fs::path png = out / "texture" / "texture.png";
    if (!texture.save(QString::fromStdString(png.string()), "PNG"))
        return fail("cannot write " + png.string());
    std::printf("wrote %s in %.1f s\n", out.string().c_str(), clock.seconds());
    return 0;
}
