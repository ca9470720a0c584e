#include "app/cli/scene_loading.h"

#include <charconv>
#include <filesystem>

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
#endif

// Clips from --anim FILE, fitted to `loaded.character`.
bool clipsFromFile(const std::string& path, const LoadedCharacter& loaded,
                   std::vector<core::Animation>& clips, core::Report& report) {
    const core::Character& c = loaded.character;
    if (isSeedFile(path)) {
        std::optional<core::Animation> anim =
            core::io::readAnimationFile(path, c.skeleton.jointCount(), report,
                                        c.skeleton.parents());
        if (!anim || !core::checkAnimationFits(c, *anim, path, report)) return false;
        clips.push_back(std::move(*anim));
        return true;
    }
#if SKIN_HAVE_IMPORT
    std::optional<import::ImportedScene> scene = importFile(path, report);
    if (!scene) return false;
    std::optional<import::AppliedAnimation> applied =
        import::applyAnimation(*scene, c, report, std::filesystem::path(path).filename().string());
    if (!applied) return false;
    clips = std::move(applied->clips);
    return true;
#else
    report.error(path, 0, "not a seed .animation, and this build cannot import other formats");
    return false;
#endif
}

// Index of --clip among `clips`: a name, or an index; -1 when none matches.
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

}  // namespace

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
    report.error(meshPath, 0, "unknown file type (expected .basemesh; this build cannot import other formats)");
    return std::nullopt;
#endif
}

bool choosePose(const Options& o, LoadedCharacter& loaded, core::Pose& pose, std::string& what,
                std::string& error, std::optional<core::Bounds>* clipBounds) {
    pose = loaded.character.bindPose;
    what = "bind pose";
    const double time = o.number("time", error).value_or(0.0);
    if (!error.empty()) return false;
    std::vector<core::Animation> fromFile;
    const core::Animation* clip = nullptr;
    if (!chooseClip(o, loaded, fromFile, clip, error)) return false;
    if (!clip) return true;  // no clips: the bind pose
    const core::Animation& anim = *clip;
    core::SampleOptions options;
    options.looping = !o.has("once");
    options.interpolation = o.has("nearest") ? core::Interpolation::Nearest : core::Interpolation::Slerp;
    core::sample(anim, time, options, pose);
    if (clipBounds) *clipBounds = core::clipBounds(loaded.character, anim);
    what = "'" + anim.name() + "' at " + std::to_string(time) + " s";
    return true;
}

bool chooseClip(const Options& o, LoadedCharacter& loaded, std::vector<core::Animation>& storage,
                const core::Animation*& clip, std::string& error) {
    clip = nullptr;
    const std::vector<core::Animation>* clips = &loaded.clips;
    if (const auto animPath = o.value("anim")) {
        core::Report report;
        storage.clear();
        if (!clipsFromFile(*animPath, loaded, storage, report)) {
            error = report.text();
            return false;
        }
        clips = &storage;
    }
    if (clips->empty()) {
        if (o.value("clip")) error = "--clip: the character has no clips";
        return error.empty();
    }
    const int index = o.value("clip") ? findClip(*clips, *o.value("clip")) : 0;
    if (index < 0) {
        error = "--clip: no clip '" + *o.value("clip") + "' (clips:";
        for (const core::Animation& a : *clips) error += " " + a.name();
        error += ")";
        return false;
    }
    clip = &(*clips)[static_cast<size_t>(index)];
    return true;
}

}  // namespace cli
