// importScene(): Assimp read, skin build, clips, report. The conversion rules are
// in docs/import.md; the pieces live in internal/.
#include "import/import_scene.h"

#include <assimp/commonMetaData.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <unordered_set>

#include "core/mesh_stats.h"
#include "import/internal/axis_conversion.h"
#include "import/internal/clip_builder.h"
#include "import/internal/gltf_animation.h"
#include "import/internal/gltf_preflight.h"
#include "import/internal/gltf_skin_check.h"
#include "import/internal/scene_graph.h"
#include "import/internal/skin_builder.h"
#include "import/internal/texture_source.h"

namespace import {
namespace {

using internal::JointSet;
using internal::NodeTable;

// Forwards Assimp's progress (the first half of the bar) and the cancel state. Assimp
// 5.2.5 ignores the return value inside its parsers; it costs nothing to give it.
class ProgressForwarder : public Assimp::ProgressHandler {
public:
    explicit ProgressForwarder(std::function<bool(float)> f) : m_f(std::move(f)) {}
    bool Update(float percentage) override {
        return m_f(std::clamp(percentage, 0.0f, 1.0f) * 0.5f);
    }

private:
    std::function<bool(float)> m_f;
};

// The importer owns its handler and deletes it; handing it back with nullptr first (which
// Assimp documents as releasing it to the caller) lets us own it with a unique_ptr.
struct AssimpReader {
    std::unique_ptr<ProgressForwarder> handler;
    Assimp::Importer importer;
    ~AssimpReader() { importer.SetProgressHandler(nullptr); }
};

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void note(ImportReport& out, core::Report& report, const std::string& file, std::string text) {
    report.warning(file, 0, text);
    out.approximations.push_back(std::move(text));
}

void readMetadata(const aiScene& scene, ImportReport& out) {
    if (const aiMetadata* md = scene.mMetaData) {
        aiString format;
        if (md->Get(AI_METADATA_SOURCE_FORMAT, format)) out.format = format.C_Str();
        int32_t i = 0;
        if (md->Get("UpAxis", i)) out.upAxis = i;
        if (md->Get("UpAxisSign", i)) out.upAxisSign = i;
        float f = 0.0f;
        double d = 0.0;
        if (md->Get("UnitScaleFactor", f))
            out.unitScaleFactor = f;
        else if (md->Get("UnitScaleFactor", d))
            out.unitScaleFactor = d;
    }
    // Collada's <up_axis>Z_UP</up_axis> is not passed on as metadata: Assimp rotates the
    // root node by -90 degrees about X instead. Recognise that rotation.
    const aiMatrix4x4& r = scene.mRootNode->mTransformation;
    const bool zUpFix =
        std::abs(r.b3 - 1) < 1e-6 && std::abs(r.c2 + 1) < 1e-6 && std::abs(r.a1 - 1) < 1e-6;
    if (!out.upAxis && zUpFix && out.format.find("Collada") != std::string::npos) {
        out.upAxis = 2;
        out.upAxisSign = 1;
        out.axisNote =
            "the file is Z up; Assimp rotated its root node to Y up, which the import keeps";
    } else {
        out.axisNote = "axes and units are kept as Assimp returns them (no conversion)";
    }
}

// Known Assimp 5.2.5 defects: an error when the result would be wrong, notes otherwise.
bool checkKnownDefects(const aiScene& scene, const std::string& ext, ImportReport& out,
                       core::Report& report, const std::string& file) {
    unsigned bones = 0;
    for (unsigned m = 0; m < scene.mNumMeshes; ++m)
        bones += scene.mMeshes[m] ? scene.mMeshes[m]->mNumBones : 0;
    if (ext == "iqm" && bones == 0) {
        report.error(file, 0,
                     "Assimp 5.2.5 loads IQM files without their skeleton and skin "
                     "(no bones, no animation); not imported");
        return false;
    }
    if (ext == "mdl")
        out.formatNotes.push_back(
            "MDL: Assimp 5.2.5 gives Half-Life clips wrong durations "
            "(mDuration does not match the keys); the key times are used");
    if (ext == "bvh")
        out.formatNotes.push_back("BVH: the mesh is Assimp's own stick figure, one box per joint");
    if (ext == "md5mesh")
        out.formatNotes.push_back(
            "MD5: clips come from a .md5anim of the same name beside the file");
    return true;
}

std::optional<core::Character> makeCharacter(internal::SkinBuild& build, const std::string& name,
                                             core::Report& report, const std::string& file) {
    std::optional<core::Skeleton> skeleton =
        core::buildSkeleton(build.joints.skeleton, report, file);
    if (!skeleton) return std::nullopt;
    std::optional<core::SkinnedMesh> mesh =
        core::buildMesh(std::move(build.mesh), skeleton->jointCount(), report, file);
    if (!mesh) return std::nullopt;
    std::optional<core::Character> c = core::buildCharacter(
        name, std::move(*skeleton), std::move(*mesh), build.joints.bindPose, report, file);
    if (c) c->bindPoseSource = core::BindPoseSource::Imported;
    return c;
}

std::string n(int v) {
    return std::to_string(v);
}

// Sentences for what the weight conversion changed (also warnings).
void describeWeights(ImportReport& out, core::Report& report, const std::string& file) {
    const WeightReport& w = out.weights;
    if (w.truncatedVertices > 0)
        note(out, report, file,
             n(w.truncatedVertices) + " vertices had more than " + n(w.influencesPerVertex) +
                 " influences (up to " + n(w.maxInfluencesFound) +
                 "): the largest kept and renormalised; largest weight dropped " +
                 std::to_string(w.largestDroppedWeight));
    if (w.verticesNotSummingToOne > 0)
        note(out, report, file,
             n(w.verticesNotSummingToOne) + " vertices had weights summing to " +
                 std::to_string(w.minWeightSum) + ".." + std::to_string(w.maxWeightSum) +
                 ": renormalised");
    if (w.unweightedVertices > 0)
        note(
            out, report, file,
            n(w.unweightedVertices) +
                " vertices of skinned meshes had no weight: they follow their mesh's node rigidly");
    if (out.rigidMeshes > 0)
        note(out, report, file,
             n(out.rigidMeshes) + " meshes without bones follow their node rigidly (weight 1)");
    if (w.invalidWeightsSkipped + w.invalidFacesSkipped > 0)
        note(out, report, file,
             n(w.invalidWeightsSkipped) + " invalid weights and " + n(w.invalidFacesSkipped) +
                 " faces with out-of-range indices skipped" +
                 (w.firstInvalidWeight.empty() ? "" : "; first: " + w.firstInvalidWeight));
}

// glTF: the weights Assimp 5.2.5 dropped without a word (gltf_skin_check.h) count as
// skipped; the first is named unless Assimp's scene already had a bad one.
void addGltfWeightFindings(const std::filesystem::path& path, WeightReport& w) {
    const std::optional<internal::GltfSkinFindings> f = internal::checkGltfSkins(path);
    if (!f || f->invalidWeights == 0) return;
    if (w.firstInvalidWeight.empty()) w.firstInvalidWeight = f->firstInvalidWeight;
    w.invalidWeightsSkipped += f->invalidWeights;
}

// Assimp's reason for refusing the file; for glTF, a skin joint that indexes no node is
// named too (Assimp only says "Array index N is out of bounds").
std::string assimpFailure(const std::filesystem::path& path, const char* assimpError) {
    std::string text = std::string("Assimp cannot read it: ") + assimpError;
    const std::string ext = lowerExtension(path);
    if (ext != "gltf" && ext != "glb") return text;
    const std::optional<internal::GltfSkinFindings> f = internal::checkGltfSkins(path);
    if (f && !f->missingJointNode.empty()) text += " (" + f->missingJointNode + ")";
    return text;
}

// Sentences for what the joint conversion changed; joints without influence.
void describeJoints(const JointSet& joints, const core::Character& character, ImportReport& out,
                    core::Report& report, const std::string& file) {
    if (out.singularOffsets > 0)
        note(out, report, file,
             n(out.singularOffsets) +
                 " bones had a singular or non-finite offset (inverse bind) matrix; first: " +
                 out.firstSingularOffset + ": its node's rest transform is the bind pose");
    if (out.bonesWithoutNode > 0)
        note(out, report, file,
             n(out.bonesWithoutNode) + " bones name no node; first: " + out.firstBoneWithoutNode +
                 ": kept as roots that stay in the bind pose");
    if (out.nonConvexPolygons > 0)
        note(out, report, file,
             n(out.nonConvexPolygons) +
                 " polygons are not convex: their fan triangulation is wrong (import with "
                 "triangulate)");
    if (out.renamedJoints > 0)
        note(out, report, file,
             n(out.renamedJoints) +
                 " joint names were empty, repeated or held blanks or '#': made valid");
    double lo = INFINITY, hi = 0.0;
    for (const glm::dmat4& b : joints.bind)
        for (int c = 0; c < 3; ++c)
            lo = std::min(lo, glm::length(glm::dvec3(b[c]))),
            hi = std::max(hi, glm::length(glm::dvec3(b[c])));
    if (hi - lo > 1e-4 || std::abs(hi - 1.0) > 1e-4)
        // Not an approximation any more (the bind pose carries it), but worth knowing.
        out.formatNotes.push_back(
            "joint bind transforms carry scale (axis lengths " + std::to_string(lo) + ".." +
            std::to_string(hi) +
            "): kept in the bind pose; seed-formula backends follow a joint only "
            "while it keeps its bind scale");
    const std::vector<core::JointWeightStats> stats =
        core::jointWeightStats(character.mesh, character.skeleton.jointCount());
    for (int j = 0; j < character.skeleton.jointCount(); ++j)
        if (stats[size_t(j)].vertexCount == 0)
            out.weights.jointsWithoutInfluence.push_back(character.skeleton.name(j));
}

// One warning listing what the import left out.
void warnIgnored(const ImportReport& out, core::Report& report, const std::string& file) {
    const IgnoredData& ig = out.ignored;
    if (ig.morphTargets + ig.extraUvSets + ig.vertexColorSets + ig.cameras + ig.lights +
            ig.pointAndLineFaces + ig.extraMeshInstances + ig.morphAnimations +
            ig.unattachedMeshes >
        0)
        report.warning(file, 0,
                       "ignored: " + n(ig.morphTargets) + " morph targets, " +
                           n(ig.morphAnimations) + " morph/mesh animation channels, " +
                           n(ig.extraUvSets) + " extra UV sets, " + n(ig.vertexColorSets) +
                           " vertex colour sets, " + n(ig.cameras) + " cameras, " + n(ig.lights) +
                           " lights, " + n(ig.pointAndLineFaces) + " point/line faces, " +
                           n(ig.extraMeshInstances) + " repeated skinned mesh instances, " +
                           n(ig.unattachedMeshes) + " meshes in no node");
}

// One sentence per clip for what the report should point out.
void describeClip(const ClipReport& clip, ImportReport& out, core::Report& report,
                  const std::string& file) {
    if (std::abs(clip.fileDurationTicks - clip.endTicks) > 1.0 && clip.keyCount > 1)
        note(out, report, file,
             "clip '" + clip.name + "': the file's duration (" +
                 std::to_string(clip.fileDurationTicks) + " ticks) disagrees with its keys (" +
                 std::to_string(clip.startTicks) + ".." + std::to_string(clip.endTicks) +
                 "); the keys are used");
    if (clip.ticksPerSecondGuessed)
        note(out, report, file,
             "clip '" + clip.name + "': ticks per second not given; " +
                 std::to_string(clip.ticksPerSecond) + " assumed");
}

// glTF: the animation channels Assimp 5.2.5 reads wrong, read from the file (none for
// other formats, or when the file's data cannot be read: then Assimp's keys, with a warning).
std::vector<std::vector<internal::FileChannel>> fileChannels(const aiScene& scene,
                                                             const std::filesystem::path& path,
                                                             core::Report& report,
                                                             const std::string& file) {
    const std::string ext = lowerExtension(path);
    if ((ext != "gltf" && ext != "glb") || scene.mNumAnimations == 0) return {};
    auto channels = internal::readGltfChannels(path, report, file);
    if (!channels) return {};
    if (channels->size() != scene.mNumAnimations) {
        report.warning(file, 0,
                       "the file has " + std::to_string(channels->size()) +
                           " animations, Assimp read " + std::to_string(scene.mNumAnimations) +
                           ": its STEP and CUBICSPLINE samplers are read as linear");
        return {};
    }
    return std::move(*channels);
}

std::vector<core::Animation> buildClips(const aiScene& scene, const NodeTable& nodes,
                                        const JointSet& joints, const std::filesystem::path& path,
                                        const ImportOptions& options,
                                        const std::function<bool()>& cancelled, ImportReport& out,
                                        core::Report& report) {
    const std::string file = path.filename().string();
    const std::vector<std::vector<internal::FileChannel>> fromFile =
        fileChannels(scene, path, report, file);
    std::vector<core::Animation> clips;
    std::set<std::string> names;
    for (unsigned a = 0; scene.mAnimations && a < scene.mNumAnimations; ++a) {
        const aiAnimation* anim = scene.mAnimations[a];
        if (!anim || cancelled()) continue;
        out.ignored.morphAnimations +=
            static_cast<int>(anim->mNumMorphMeshChannels + anim->mNumMeshChannels);
        ClipReport clip;
        clip.name = anim->mName.length > 0 ? anim->mName.C_Str() : "clip_" + std::to_string(a);
        for (int k = 2; names.count(clip.name); ++k)
            clip.name = std::string(anim->mName.C_Str()) + "_" + std::to_string(k);
        std::optional<core::Animation> built = internal::clipFromAnimation(
            *anim, nodes, joints, options, fromFile.empty() ? nullptr : &fromFile[a], clip, report,
            file);
        if (!built) continue;
        names.insert(clip.name);
        describeClip(clip, out, report, file);
        clips.push_back(std::move(*built));
        out.clips.push_back(std::move(clip));
        if (options.progress)
            options.progress(0.75f + 0.25f * float(a + 1) / float(scene.mNumAnimations));
    }
    return clips;
}

// The character (or, for animation-only files, the animated joints) into `result`;
// returns the joint set the clips are sampled for. nullopt on error or cancellation.
std::optional<JointSet> convertSkin(const aiScene& scene, const NodeTable& nodes,
                                    const std::filesystem::path& path, const ImportOptions& options,
                                    const std::function<bool()>& cancelled, ImportedScene& result,
                                    core::Report& report) {
    const std::string file = path.filename().string();
    const std::string ext = lowerExtension(path);
    ImportReport& out = result.report;
    // Animation-only files: no mesh, or a scene Assimp marks incomplete (a lone .md5anim
    // comes with a stand-in mesh of one box per joint, which is not the user's mesh).
    const bool incomplete = (scene.mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0;
    if ((scene.mNumMeshes == 0 || incomplete) && scene.mNumAnimations > 0) {
        JointSet joints = internal::animatedNodeJoints(scene, nodes);
        std::optional<core::Skeleton> skeleton = core::buildSkeleton(joints.skeleton, report, file);
        if (!skeleton) return std::nullopt;
        result.animationSkeleton = std::move(*skeleton);
        result.animationRestPose = joints.bindPose;
        out.joints = result.animationSkeleton.jointCount();
        return joints;
    }
    if (scene.mNumMeshes == 0 || incomplete) {
        report.error(file, 0,
                     "the file has neither a mesh nor an animation (Assimp read no usable scene)");
        return std::nullopt;
    }
    // glTF 2.0 (3.7.3.1): "the transform of the node that references the skinned mesh is ignored".
    const bool gltf = ext == "gltf" || ext == "glb";
    std::optional<internal::SkinBuild> build =
        internal::buildSkin(scene, nodes, gltf, options, cancelled, out, report, file);
    if (!build) return std::nullopt;
    if (gltf) addGltfWeightFindings(path, out.weights);
    out.skinnedMeshTransformIgnored = gltf && out.bones > 0;
    JointSet joints = build->joints;
    result.character = makeCharacter(*build, path.stem().string(), report, file);
    if (!result.character) return std::nullopt;
    out.bindResidual = core::bindResidual(*result.character);
    result.texture = internal::findTexture(scene, nodes, path, out, report);
    describeWeights(out, report, file);
    describeJoints(joints, *result.character, out, report, file);
    return joints;
}

}  // namespace

std::optional<ImportedScene> importScene(const std::filesystem::path& path,
                                         const ImportOptions& options, core::Report& report) {
    const std::string file = path.filename().string();
    bool stop = false;
    const std::function<bool()> cancelled = [&] {
        stop = stop || (options.cancel && options.cancel->load());
        return stop;
    };
    const std::function<bool(float)> progress = [&](float f) {
        if (options.progress && !options.progress(f)) stop = true;
        return !cancelled();
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        report.error(file, 0, "cannot open '" + path.string() + "': not a readable file");
        return std::nullopt;
    }
    const std::string ext = lowerExtension(path);
    if (ext == "gltf" || ext == "glb")
        if (const std::string crash = internal::gltfAssimpCrash(path); !crash.empty()) {
            report.error(file, 0, crash);
            return std::nullopt;
        }
    AssimpReader reader;
    reader.handler = std::make_unique<ProgressForwarder>(progress);
    reader.importer.SetProgressHandler(reader.handler.get());
    // No LimitBoneWeights (we truncate and report), no Triangulate by default (core keeps
    // polygons); validation rejects inconsistent structures before we read them.
    const unsigned flags = aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices |
                           (options.triangulate ? aiProcess_Triangulate : 0u);
    const aiScene* scene = reader.importer.ReadFile(path.string(), flags);
    auto cancelledError = [&] {
        report.error(file, 0, "import cancelled");
        return std::nullopt;
    };
    if (cancelled()) return cancelledError();
    if (!scene || !scene->mRootNode) {
        report.error(file, 0, assimpFailure(path, reader.importer.GetErrorString()));
        return std::nullopt;
    }
    ImportedScene result;
    ImportReport& out = result.report;
    readMetadata(*scene, out);
    out.ignored.cameras = static_cast<int>(scene->mNumCameras);
    out.ignored.lights = static_cast<int>(scene->mNumLights);
    if (!checkKnownDefects(*scene, lowerExtension(path), out, report, file)) return std::nullopt;
    std::optional<NodeTable> nodes = internal::flattenNodes(scene->mRootNode, report, file);
    if (!nodes) return std::nullopt;
    if (nodes->duplicateNames > 0)
        note(out, report, file,
             std::to_string(nodes->duplicateNames) +
                 " nodes repeat an earlier node's name: bones and channels bind to the first");
    if (nodes->reparented > 0)
        out.formatNotes.push_back(
            std::to_string(nodes->reparented) +
            " nodes are listed under one node but name another as their parent "
            "(Assimp's Half-Life MDL bones): the parent they name is used");
    if (!progress(0.5f)) return cancelledError();

    std::optional<JointSet> joints =
        convertSkin(*scene, *nodes, path, options, cancelled, result, report);
    if (cancelled()) return cancelledError();
    if (!joints) return std::nullopt;
    if (!progress(0.75f)) return cancelledError();
    result.clips = buildClips(*scene, *nodes, *joints, path, options, cancelled, out, report);
    if (cancelled()) return cancelledError();
    warnIgnored(result.report, report, file);
    if (!result.character && result.clips.empty()) {
        report.error(file, 0, "no mesh and no usable animation");
        return std::nullopt;
    }
    if (options.convertToYUp) {
        std::string why;
        if (const auto r = internal::yUpRotation(out, why)) {
            if (!internal::rotateScene(result, *r, report, file)) return std::nullopt;
            out.axisNote = why + ": rotated to Y up (" +
                           (out.upAxisSign.value_or(1) < 0 ? "+" : "-") + "90 degrees about X)";
        }
    }
    if (options.progress) options.progress(1.0f);  // also for files without clips
    return result;
}

std::vector<std::string> supportedExtensions() {
    Assimp::Importer importer;
    std::string list;  // "*.3ds;*.obj;..."
    importer.GetExtensionList(list);
    std::set<std::string> exts;
    size_t pos = 0;
    while (pos < list.size()) {
        size_t end = list.find(';', pos);
        if (end == std::string::npos) end = list.size();
        std::string e = list.substr(pos, end - pos);
        while (!e.empty() && (e[0] == '*' || e[0] == '.')) e.erase(0, 1);
        std::transform(e.begin(), e.end(), e.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        if (!e.empty()) exts.insert(e);
        pos = end + 1;
    }
    return {exts.begin(), exts.end()};
}

bool isSupportedFile(const std::filesystem::path& path) {
    const std::vector<std::string> exts = supportedExtensions();
    return std::binary_search(exts.begin(), exts.end(), lowerExtension(path));
}

}  // namespace import
