// skinspect-cli check FILE… [--json]: the validation report. Exit code 0 when clean,
// 1 with warnings only, 2 with any error.

#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/json.h"
#include "app/cli/loaded_files.h"
#include "app/cli/options.h"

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

void writeJson(const std::vector<LoadedFile>& files, const std::vector<float>& residuals,
               int errors, int warnings, int exitCode) {
    JsonWriter j;
    j.beginObject().beginArray("files");
    for (size_t i = 0; i < files.size(); ++i) {
        const LoadedFile& f = files[i];
        j.beginObject()
            .value("file", f.path)
            .value("kind", toString(f.kind))
            .value("loaded", f.ok());
        if (residuals[i] >= 0.0f) j.value("bindResidual", static_cast<double>(residuals[i]));
        if (!f.importReport.empty()) j.value("importReport", f.importReport);
        j.beginArray("diagnostics");
        for (const core::Diagnostic& d : f.report.items()) {
            j.beginObject()
                .value("severity", d.severity == core::Severity::Error ? "error" : "warning")
                .value("line", d.line)
                .value("message", d.message)
                .value("text", d.text())
                .endObject();
        }
        j.endArray().endObject();
    }
    j.endArray().value("errors", errors).value("warnings", warnings).value("exitCode", exitCode);
    j.endObject();
    std::printf("%s\n", j.text().c_str());
}

}  // namespace

int runCheck(const std::vector<std::string>& args) {
    const Options o = parseOptions(args, {}, {"json"});
    if (!o.error.empty() || o.positional.empty()) {
        std::fprintf(stderr, "usage: skinspect-cli check [--json] FILE...\n%s\n", o.error.c_str());
        return 2;
    }
    std::vector<LoadedFile> files = loadFiles(o.positional);
    int errors = 0, warnings = 0;
    std::vector<float> residuals;
    for (LoadedFile& f : files) {
        residuals.push_back(addCharacterChecks(f));
        for (const core::Diagnostic& d : f.report.items())
            ++(d.severity == core::Severity::Error ? errors : warnings);
    }
    const int exitCode = errors > 0 ? 2 : warnings > 0 ? 1 : 0;
    if (o.has("json")) {
        writeJson(files, residuals, errors, warnings, exitCode);
        return exitCode;
    }
    for (const LoadedFile& f : files) {
        std::printf("%s: %s\n", f.path.c_str(), f.ok() ? "loaded" : "not loaded");
        for (const core::Diagnostic& d : f.report.items()) std::printf("  %s\n", d.text().c_str());
        if (!f.importReport.empty()) std::printf("%s", f.importReport.c_str());
    }
    std::printf("%d errors, %d warnings\n", errors, warnings);
    return exitCode;
}

}  // namespace cli
