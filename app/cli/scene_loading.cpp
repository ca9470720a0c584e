#include "app/cli/scene_loading.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <initializer_list>

#include <glm/common.hpp>

#include "core/io/animation_io.h"
#include "core/sampling.h"
#if SKIN_HAVE_IMPORT
#include "import/apply_animation.h"
#include "import/import_scene.h"
#include "import/isolated_import.h"
#endif

namespace cli {
namespace {

#if SKIN_HAVE_IMPORT
// In a worker process with memory and time limits: a hostile file gives an error.
std::optional<import::ImportedScene> importFile(const std::string& path, core::Report& report) {
    import::ImportOptions options;
    options.convertToYUp = true;  // as the app shows it
    return import::importSceneIsolated(path, options, report);
}

// The clips of an imported file applied by joint name; a mapping that needs confirmation
// is refused unless `allowPartial` (the command line's --allow-partial).
bool applyImported(const std::string& path, const core::Character& c, bool allowPartial,
                   std::vector<core::Animation>& clips, core::Report& report) {
    std::optional<import::ImportedScene> scene = importFile(path, report);
    if (!scene) return false;
    const std::string file = std::filesystem::path(path).filename().string();
    const core::JointMapping mapping = import::mapAnimationJoints(*scene, c);
    if (mapping.needsConfirmation && mapping.matchedCount > 0 && !allowPartial) {
        report.error(file, 0,
                     "the joint mapping needs confirmation: " + core::describeMapping(mapping) +
                         ". Matching rule: " + core::suggestionRuleText() +
                         ". Pass --allow-partial to apply it anyway (unmatched joints keep their "
                         "bind offset)");
        return false;
    }
    std::optional<import::AppliedAnimation> applied =
        import::applyAnimation(scene->skeleton(), scene->clips, c, mapping, report, file);
    if (!applied) return false;
    clips = std::move(applied->clips);
    return true;
}
#endif

// Clips from --anim FILE, fitted to `c` (readClipsFor()).
bool clipsFromFile(const std::string& path, const core::Character& c, bool allowPartial,
                   std::vector<core::Animation>& clips, core::Report& report) {
    if (isSeedFile(path)) {
        std::optional<core::Animation> anim = core::io::readAnimationFile(
            path, c.skeleton.jointCount(), report, c.skeleton.parents());
        if (!anim || !core::checkAnimationFits(c, *anim, path, report)) return false;
        clips.push_back(std::move(*anim));
        return true;
    }
#if SKIN_HAVE_IMPORT
    return applyImported(path, c, allowPartial, clips, report);
#else
    (void)allowPartial;
    report.error(path, 0, "not a seed .animation, and this build cannot import other formats");
    return false;
#endif
}

// The clips --clip and --blend choose from: those of --anim (read into `storage`), else the
// character's own.
bool clipList(const Options& o, LoadedCharacter& loaded, std::vector<core::Animation>& storage,
              const std::vector<core::Animation>*& clips, std::string& error) {
    clips = &loaded.clips;
    const auto animPath = o.value("anim");
    if (!animPath) return true;
    core::Report report;
    storage.clear();
    if (!clipsFromFile(*animPath, loaded.character, o.has("allow-partial"), storage, report)) {
        error = report.text();
        return false;
    }
    clips = &storage;
    return true;
}

std::string clipNames(const std::vector<core::Animation>& clips) {
    std::string names;
    for (const core::Animation& a : clips) names += " " + a.name();
    return names;
}

// --clip among `clips` (default: the first); null when there are none.
bool pickClip(const Options& o, const std::vector<core::Animation>& clips,
              const core::Animation*& clip, std::string& error) {
    clip = nullptr;
    if (clips.empty()) {
        if (o.value("clip")) error = "--clip: the character has no clips";
        return error.empty();
    }
    const int index = o.value("clip") ? findClip(clips, *o.value("clip")) : 0;
    if (index < 0) {
        error = "--clip: no clip '" + *o.value("clip") + "' (clips:" + clipNames(clips) + ")";
        return false;
    }
    clip = &clips[static_cast<size_t>(index)];
    return true;
}

struct Blend {
    const core::Animation* clip = nullptr;
    float weight = 0.5f;
};

// --blend CLIP2 (a clip of `clips` by name or index, else a file read like --anim, whose
// first clip is taken into `storage`) and --blend-weight W.
bool chooseBlend(const Options& o, const LoadedCharacter& loaded,
                 const std::vector<core::Animation>& clips, std::vector<core::Animation>& storage,
                 Blend& blend, std::string& error) {
    const std::optional<double> weight = o.number("blend-weight", error);
    if (!error.empty()) return false;
    const auto selector = o.value("blend");
    if (!selector) {
        if (weight) error = "--blend-weight needs --blend CLIP2";
        return error.empty();
    }
    if (weight && !(*weight >= 0.0 && *weight <= 1.0)) {
        error = "--blend-weight: expected a number from 0 to 1, got " + *o.value("blend-weight");
        return false;
    }
    blend.weight = static_cast<float>(weight.value_or(0.5));
    if (const int index = findClip(clips, *selector); index >= 0) {
        blend.clip = &clips[static_cast<size_t>(index)];
        return true;
    }
    if (!std::filesystem::is_regular_file(*selector)) {
        error = "--blend: no clip or file '" + *selector + "' (clips:" + clipNames(clips) + ")";
        return false;
    }
    core::Report report;
    if (!clipsFromFile(*selector, loaded.character, o.has("allow-partial"), storage, report) ||
        storage.empty()) {
        error = storage.empty() && !report.hasErrors() ? "--blend: " + *selector + " holds no clip"
                                                       : report.text();
        return false;
    }
    blend.clip = &storage.front();
    return true;
}

// Every clip the pose uses must suit the backend's method (seed formulas assume rigid joints).
bool acceptedBy(const core::MethodModule& method, const core::Character& character,
                std::initializer_list<const core::Animation*> clips, std::string& error) {
    core::Report report;
    for (const core::Animation* clip : clips)
        if (clip && !core::acceptsClip(method, character, *clip, report)) {
            error = report.text();
            return false;
        }
    return true;
}

// `pose` (the first clip's) crossfaded with `other` at the same time, in local joint space.
void blendInto(const core::Skeleton& skeleton, const core::Animation& other, double time,
               const core::SampleOptions& options, float weight, core::Pose& pose) {
    core::Pose second, mixed;
    core::sample(other, time, options, second);
    core::blendPoses(skeleton.parents(), skeleton.topologicalOrder(), pose, second, weight, mixed);
    pose = std::move(mixed);
}

}  // namespace

int findClip(const std::vector<core::Animation>& clips, const std::string& selector) {
    for (size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name() == selector) return static_cast<int>(i);
    int index = -1;
    const char* end = selector.data() + selector.size();
    const auto [ptr, ec] = std::from_chars(selector.data(), end, index);
    if (ec != std::errc() || ptr != end || index < 0 || index >= static_cast<int>(clips.size()))
        return -1;
    return index;
}

bool readSampleOptions(const Options& o, core::SampleOptions& options, std::string& error) {
    options.looping = !o.has("once");
    options.interpolation =
        o.has("nearest") ? core::Interpolation::Nearest : core::Interpolation::Slerp;
    const std::string space = o.value("interp").value_or("local");
    if (space != "local" && space != "world") {
        error = "--interp: expected local or world, got '" + space + "'";
        return false;
    }
    options.space =
        space == "world" ? core::InterpolationSpace::World : core::InterpolationSpace::Local;
    return true;
}

bool readClipsFor(const std::string& path, const core::Character& character, bool allowPartial,
                  std::vector<core::Animation>& clips, core::Report& report) {
    return clipsFromFile(path, character, allowPartial, clips, report);
}

bool isSeedFile(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    return ext == ".basemesh" || ext == ".skeleton" || ext == ".animation";
}

std::optional<LoadedCharacter> loadAnyCharacter(const std::string& meshPath, core::Report& report) {
    if (isSeedFile(meshPath)) {
        std::optional<core::Character> c = core::loadCharacter(meshPath, report);
        if (!c) return std::nullopt;
        LoadedCharacter loaded;
        loaded.character = std::move(*c);
        return loaded;
    }
#if SKIN_HAVE_IMPORT
    std::optional<import::ImportedScene> scene = importFile(meshPath, report);
    if (!scene) return std::nullopt;
    if (!scene->character) {
        report.error(std::filesystem::path(meshPath).filename().string(), 0,
                     "the file holds animation only, no skinned mesh: give a character with "
                     "--mesh and this file with --anim");
        return std::nullopt;
    }
    LoadedCharacter loaded;
    loaded.character = std::move(*scene->character);
    loaded.clips = std::move(scene->clips);
    loaded.importReport = import::formatImportReport(scene->report);
    loaded.texture = std::move(scene->texture);
    return loaded;
#else
    report.error(meshPath, 0,
                 "unknown file type (expected .basemesh; this build cannot import other formats)");
    return std::nullopt;
#endif
}

bool choosePose(const Options& o, LoadedCharacter& loaded, core::Pose& pose, std::string& what,
                std::string& error, const core::KeyPositionsVisitor* visitClipKeys,
                const core::MethodModule* method) {
    pose = loaded.character.bindPose;
    what = kBindPoseText;
    const double time = o.number("time", error).value_or(0.0);
    core::SampleOptions options;
    if (!error.empty() || !readSampleOptions(o, options, error)) return false;
    std::vector<core::Animation> fromFile, blendFile;
    const std::vector<core::Animation>* clips = nullptr;
    const core::Animation* clip = nullptr;
    Blend blend;
    if (!clipList(o, loaded, fromFile, clips, error) || !pickClip(o, *clips, clip, error) ||
        !chooseBlend(o, loaded, *clips, blendFile, blend, error))
        return false;
    if (!clip) {  // no clips: the bind pose
        if (blend.clip) error = "--blend: the character has no clip to blend with";
        return error.empty();
    }
    if (method && !acceptedBy(*method, loaded.character, {clip, blend.clip}, error)) return false;
    core::sample(*clip, time, options, pose);
    what = "'" + clip->name() + "' at " + std::to_string(time) + " s";
    if (blend.clip) {
        blendInto(loaded.character.skeleton, *blend.clip, time, options, blend.weight, pose);
        what += " blended with '" + blend.clip->name() + "' by " + std::to_string(blend.weight);
    }
    if (options.space == core::InterpolationSpace::World) what += ", world-space interpolation";
    if (visitClipKeys) {
        core::visitClipKeys(loaded.character, *clip, *visitClipKeys);
        if (blend.clip) core::visitClipKeys(loaded.character, *blend.clip, *visitClipKeys);
    }
    return true;
}

void warnIfTimeUnused(const Options& o, const std::string& what, const char* command,
                      const char* verbing) {
    if (!o.value("time") || what != kBindPoseText) return;
    const std::string why = o.value("anim") ? *o.value("anim") + " holds no clip"
                                            : "no --anim, and the mesh file has no clip of its own";
    std::fprintf(stderr, "skinspect-cli %s: warning: --time %s is unused: %s; %s the bind pose\n",
                 command, o.value("time")->c_str(), why.c_str(), verbing);
}

bool chooseClip(const Options& o, LoadedCharacter& loaded, std::vector<core::Animation>& storage,
                const core::Animation*& clip, std::string& error) {
    const std::vector<core::Animation>* clips = nullptr;
    clip = nullptr;
    return clipList(o, loaded, storage, clips, error) && pickClip(o, *clips, clip, error);
}

}  // namespace cli
