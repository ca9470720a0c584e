#include "app/cli/loaded_files.h"

#include "core/clip_names.h"
#include "core/io/animation_io.h"
#if SKIN_HAVE_IMPORT
#include "import/import_scene.h"
#include "import/isolated_import.h"
#endif

namespace cli {

FileKind kindOf(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    if (ext == ".basemesh") return FileKind::Mesh;
    if (ext == ".skeleton") return FileKind::Skeleton;
    if (ext == ".animation") return FileKind::Animation;
#if SKIN_HAVE_IMPORT
    if (import::isSupportedFile(path)) return FileKind::Imported;
#endif
    return FileKind::Unknown;
}

const char* toString(FileKind kind) {
    switch (kind) {
        case FileKind::Mesh:
            return "mesh";
        case FileKind::Skeleton:
            return "skeleton";
        case FileKind::Animation:
            return "animation";
        case FileKind::Imported:
            return "imported";
        case FileKind::Unknown:
            break;
    }
    return "unknown";
}

namespace {

void importInto(LoadedFile& f) {
#if SKIN_HAVE_IMPORT
    import::ImportOptions options;
    options.convertToYUp = true;  // as the app shows it (and glTF export expects Y up)
    std::optional<import::ImportedScene> scene =
        import::importSceneIsolated(f.path, options, f.report);
    if (!scene) return;
    f.character = std::move(scene->character);
    f.clips = std::move(scene->clips);
    f.importReport = import::formatImportReport(scene->report);
#else
    (void)f;
#endif
}

// Clip names unique over the whole command line, in file order ("Motion", "Motion (2)"):
// --clip, info and exports must be able to tell two files' clips apart.
void makeClipNamesUnique(std::vector<LoadedFile>& files) {
    std::vector<std::string> used;
    auto rename = [&used](core::Animation& clip) {
        clip.setName(core::uniqueClipName(used, clip.name()));
        used.push_back(clip.name());
    };
    for (LoadedFile& f : files) {
        for (core::Animation& clip : f.clips) rename(clip);
        if (f.animation) rename(*f.animation);
    }
}

}  // namespace

const core::Character* firstCharacter(const std::vector<LoadedFile>& files) {
    for (const LoadedFile& f : files)
        if (f.character) return &*f.character;
    return nullptr;
}

std::vector<LoadedFile> loadFiles(const std::vector<std::string>& paths) {
    std::vector<LoadedFile> files(paths.size());
    for (size_t i = 0; i < paths.size(); ++i) {
        files[i].path = paths[i];
        files[i].kind = kindOf(paths[i]);
    }
    for (LoadedFile& f : files) {
        if (f.kind == FileKind::Mesh) f.character = core::loadCharacter(f.path, f.report);
        if (f.kind == FileKind::Skeleton) f.skeleton = core::io::readSkeletonFile(f.path, f.report);
        if (f.kind == FileKind::Imported) importInto(f);
        if (f.kind == FileKind::Unknown)
            f.report.error(
                f.path, 0,
                "unknown file type '" + std::filesystem::path(f.path).extension().string() +
                    "' (expected .basemesh, .skeleton, .animation" +
                    std::string(SKIN_HAVE_IMPORT ? " or a format the importer reads)" : ")"));
    }
    const core::Character* character = firstCharacter(files);
    const int jointCount = character ? character->skeleton.jointCount() : 0;
    for (LoadedFile& f : files) {
        if (f.kind != FileKind::Animation) continue;
        f.animation = core::io::readAnimationFile(
            f.path, jointCount, f.report,
            character ? character->skeleton.parents() : std::span<const int>{});
        if (f.animation && character &&
            !core::checkAnimationFits(*character, *f.animation, f.path, f.report))
            f.animation.reset();
    }
    makeClipNamesUnique(files);
    return files;
}

}  // namespace cli
