#pragma once
// The work a load request does on a worker thread: read and validate files with the core
// readers (and the import library, see import_loading.h), never touching the Session.
// Pure functions, so they can run anywhere.

#include <QString>
#include <QStringList>
#include <memory>
#include <vector>

#include "core/character.h"
#include "core/report.h"
#include "ui/session.h"

namespace ui::internal {

struct LoadControl;

// Reads `meshPath` (and the .skeleton beside it, or an imported scene with its own clips)
// and every animation for it, clip names made unique (appendClips). `control` (may be
// null) carries the cancel flag.
LoadOutcome loadCharacterFiles(const QString& meshPath, const QStringList& animations,
                               LoadControl* control = nullptr);
// Reads animations for `character` (must not be null) and checks that each fits it.
// `keptClipNames`: the names of the clips that stay in the character's list beside the new
// ones (those of other files), so that the new names differ from them too.
LoadOutcome loadAnimationFiles(std::shared_ptr<const core::Character> character,
                               const QStringList& animations, LoadControl* control = nullptr,
                               const QStringList& keptClipNames = {});
// Appends `clips` (read from `path`, absolute) to outcome.clips, each renamed where needed
// so that no two clips of the outcome, nor a clip and `keptClipNames`, share a name
// (core::uniqueClipName: "Motion", "Motion (2)"). Clips of a request are loaded in file
// order, so reading the same files again gives the same names.
void appendClips(LoadOutcome& outcome, std::vector<core::Animation> clips, const QString& path,
                 const QStringList& keptClipNames = {});
// The colour map for a mesh (see Session::texture()), or an empty string.
QString findTexture(const QString& meshPath);
// The path as the core readers take it.
std::filesystem::path toPath(const QString& path);
// A failed outcome for `file` with the errors of `report`; the warnings of a report.
LoadOutcome failureOf(const QString& file, const core::Report& report);
QString warningsOf(const core::Report& report);

}  // namespace ui::internal
