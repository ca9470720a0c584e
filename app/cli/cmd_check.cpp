// skinspect-cli check FILE… [--anim A [--clip C] [--backend NAME] [--allow-partial]] [--json]:
// the validation report (its options: checkCommand()). Exit code 0 when clean, 1 with warnings
// only, 2 with any error (and 2 for usage errors). --anim A is read for the first character among
// FILE like `skin --anim` (its diagnostics count like any file's), and each of its clips (or the
// one
// --clip names) gets the notes of clip_analysis.h: collapse findings under linear blend
// (or --backend) and curve warnings. The notes never change the exit code.

#include <cstdio>
#include <filesystem>

#include "app/cli/clip_analysis.h"
#include "app/cli/command_line.h"
#include "app/cli/commands.h"
#include "app/cli/json.h"
#include "app/cli/loaded_files.h"
#include "app/cli/scene_loading.h"
#include "app/cli/shared_options.h"

namespace cli {
namespace {

// A residual above this means the local coordinates and the bind pose disagree.
constexpr float kResidualWarning = 1e-4f;

// Returns the bind residual (negative when the file holds no character), computed once:
// it is a full skinning pass in double precision.
float addCharacterChecks(LoadedFile& f) {
    if (!f.character) return -1.0f;
    const float residual = core::bindResidual(*f.character);
    if (residual > kResidualWarning) {
        // Named like the readers' messages (the file's name) and in %g form: a residual of
        // 1e38 prints as such, not as 39 digits of %f.
        char number[32];
        std::snprintf(number, sizeof number, "%.3g", static_cast<double>(residual));
        f.report.warning(std::filesystem::path(f.path).filename().string(), 0,
                         std::string("bind residual ") + number +
                             " m: the local coordinates disagree with the bind pose");
    }
    return residual;
}

Json analysisJson(const std::vector<ClipAnalysis>& analyses) {
    Json notes = Json::array();
    for (const ClipAnalysis& a : analyses) {
        Json note;
        note["clip"] = a.clip;
        note["backend"] = a.backend;
        note["method"] = a.method;
        note["scanTimes"] = a.scanTimes;
        if (!a.notRun.empty()) note["collapseNotRun"] = a.notRun;
        note["collapse"] = a.findingTexts;
        note["curveWarnings"] = a.curveWarnings;
        notes.push_back(std::move(note));
    }
    return notes;
}

Json fileJson(const LoadedFile& f, float residual) {
    Json file;
    file["file"] = f.path;
    file["kind"] = toString(f.kind);
    file["loaded"] = f.ok();
    if (residual >= 0.0f) file["bindResidual"] = residual;
    if (!f.importReport.empty()) file["importReport"] = f.importReport;
    Json diagnostics = Json::array();
    for (const core::Diagnostic& d : f.report.items()) {
        Json diagnostic;
        diagnostic["severity"] = d.severity == core::Severity::Error ? "error" : "warning";
        diagnostic["line"] = d.line;
        diagnostic["message"] = d.message;
        diagnostic["text"] = d.text();
        diagnostics.push_back(std::move(diagnostic));
    }
    file["diagnostics"] = std::move(diagnostics);
    return file;
}

void writeJson(const std::vector<LoadedFile>& files, const std::vector<float>& residuals,
               const std::vector<ClipAnalysis>& analyses, int errors, int warnings, int exitCode) {
    Json root;
    root["files"] = Json::array();
    for (size_t i = 0; i < files.size(); ++i)
        root["files"].push_back(fileJson(files[i], residuals[i]));
    root["clipNotes"] = analysisJson(analyses);
    root["errors"] = errors;
    root["warnings"] = warnings;
    root["exitCode"] = exitCode;
    printJson(root);
}

// The file of --anim, read for the first character among `files` (an error entry when
// there is none), appended to `files`.
void loadAnim(const Options& o, std::vector<LoadedFile>& files) {
    LoadedFile f;
    f.path = *o.value("anim");
    f.kind = kindOf(f.path);
    if (const core::Character* c = firstCharacter(files))
        readClipsFor(f.path, *c, o.has("allow-partial"), f.clips, f.report);
    else
        f.report.error(f.path, 0, "--anim needs a character among the files to apply it to");
    files.push_back(std::move(f));
}

// The clips of --anim to analyse (all, or --clip's); false with `error` for an unknown clip.
bool clipsToAnalyse(const Options& o, const LoadedFile& anim,
                    std::vector<const core::Animation*>& clips, std::string& error) {
    if (!o.value("clip")) {
        for (const core::Animation& clip : anim.clips) clips.push_back(&clip);
        return true;
    }
    const int index = findClip(anim.clips, *o.value("clip"));
    if (index < 0) {
        error = "--clip: no clip '" + *o.value("clip") + "' in " + anim.path;
        return false;
    }
    clips.push_back(&anim.clips[static_cast<size_t>(index)]);
    return true;
}

void printAnalysis(const ClipAnalysis& a) {
    std::printf("clip '%s' (notes, not counted as warnings):\n", a.clip.c_str());
    if (!a.notRun.empty())
        std::printf("  collapse check not run: %s\n", a.notRun.c_str());
    else
        std::printf("  collapse under %s (%s) at %d scan time%s:%s\n", a.backend.c_str(),
                    a.method.c_str(), a.scanTimes, a.scanTimes == 1 ? "" : "s",
                    a.findingTexts.empty() ? " none" : "");
    for (const std::string& text : a.findingTexts) std::printf("    %s\n", text.c_str());
    std::printf("  curves:%s\n", a.curveWarnings.empty() ? " no sign flip or speed jump" : "");
    for (const std::string& text : a.curveWarnings) std::printf("    %s\n", text.c_str());
}

}  // namespace

const CommandSpec& checkCommand() {
    static const CommandSpec spec{
        "check",
        "the validation report of the files; exit 0 when clean, 1 with warnings, 2 with errors",
        "skinspect-cli check [--json] FILE...\n"
        "skinspect-cli check [--json] FILE... --anim A [--clip C] [--backend NAME] "
        "[--allow-partial]",
        "FILE",
        "Files to validate: seed files (.basemesh, .skeleton, .animation) or imported models.",
        {kJsonOption,
         {"anim", "A",
          "Also notes per clip of A, read for the first character among FILE like skin --anim "
          "(its diagnostics count like any file's): collapse findings under linear blend (or "
          "--backend) and curve warnings (quaternion sign flips, speed jumps)."},
         {"clip", "NAME|INDEX", "Only this clip of --anim, by name or index."},
         {"backend", "NAME",
          "The backend whose method the collapse check runs (skinspect-cli backends lists "
          "them; default: linear blend, cpu-lbs-seed where its seed formula is exact, else "
          "cpu-lbs-palette)."},
         kAllowPartialOption},
        "The clip notes never change the exit code: 0 when the files are clean, 1 with "
        "warnings only, 2 with any error (and for usage errors)."};
    return spec;
}

int runCheck(const std::vector<std::string>& args) {
    Options o;
    if (const std::optional<int> handled = parseCommandLine(checkCommand(), args, o))
        return *handled;
    if (o.positional.empty()) return usageError(checkCommand(), "no FILE given");
    if (!o.value("anim") && (o.value("clip") || o.value("backend") || o.has("allow-partial")))
        return usageError(checkCommand(), "--clip, --backend and --allow-partial need --anim");
    std::vector<LoadedFile> files = loadFiles(o.positional);
    if (o.value("anim")) loadAnim(o, files);
    int errors = 0, warnings = 0;
    std::vector<float> residuals;
    for (LoadedFile& f : files) {
        residuals.push_back(addCharacterChecks(f));
        for (const core::Diagnostic& d : f.report.items())
            ++(d.severity == core::Severity::Error ? errors : warnings);
    }
    std::vector<ClipAnalysis> analyses;
    if (o.value("anim") && files.back().ok()) {
        std::vector<const core::Animation*> clips;
        std::string error;
        if (!clipsToAnalyse(o, files.back(), clips, error) ||
            !analyseClips(*firstCharacter(files), clips, o.value("backend"), analyses, error)) {
            while (!error.empty() && error.back() == '\n') error.pop_back();
            std::fprintf(stderr, "skinspect-cli check: %s\n", error.c_str());
            return 2;
        }
    }
    const int exitCode = errors > 0 ? 2 : warnings > 0 ? 1 : 0;
    if (o.has("json")) {
        writeJson(files, residuals, analyses, errors, warnings, exitCode);
        return exitCode;
    }
    for (const LoadedFile& f : files) {
        std::printf("%s: %s\n", f.path.c_str(), f.ok() ? "loaded" : "not loaded");
        for (const core::Diagnostic& d : f.report.items()) std::printf("  %s\n", d.text().c_str());
        if (!f.importReport.empty()) std::printf("%s", f.importReport.c_str());
    }
    for (const ClipAnalysis& a : analyses) printAnalysis(a);
    std::printf("%d errors, %d warnings\n", errors, warnings);
    return exitCode;
}

}  // namespace cli
