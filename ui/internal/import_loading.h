#pragma once
// Files the Assimp import library reads (glTF, FBX, Collada, .x, BVH, ...), opened on the
// load worker thread. Without skinspect_import (SKIN_HAVE_IMPORT undefined) nothing is an
// import file and the functions below are never reached.

#include <QString>
#include <QStringList>
#include <atomic>
#include <memory>
#include <vector>

#include "core/character.h"
#include "ui/session.h"

namespace ui::internal {

// What the Session shares with a running load: the cancel flag (import::ImportOptions::
// cancel) and the progress of the current import, in thousandths (-1: not known).
struct LoadControl {
    std::atomic<bool> cancel{false};
    std::atomic<int> progress{-1};
};

// True for the seed formats (.basemesh, .skeleton, .animation).
bool isSeedFile(const QString& path);
// True when the import library reads `path` and it is not a seed file.
bool isImportFile(const QString& path);
// The extensions the import library reads, lower case without the dot (empty without it).
QStringList importExtensions();
// Extensions that hold motion only (applied to the current character when dropped).
bool isMotionFile(const QString& path);
// File dialog filters: the seed extension, every import extension, "All files".
QString characterFileFilter();
QString animationFileFilter();

// Imports `path` as the character (its clips with it). Fails when the file has no character.
// Fills character, characterPath, clips, warnings, importReport, texture; not ok.
bool importCharacterFile(const QString& path, LoadControl* control, LoadOutcome& outcome);
// Imports `path` and applies its clips to `character` by joint name (core/joint_mapping.h)
// into `clips`; appends to outcome.warnings and outcome.importReport. When fewer than half
// of the character's animated joints match, the user is asked first (confirmMapping(),
// joint_mapping_dialog.h: a dialog on the GUI thread while this worker waits); Cancel, or no
// one to ask, fails the file. False (failure fields set) on error.
bool importAnimationFile(const core::Character& character, const QString& path,
                         LoadControl* control, LoadOutcome& outcome,
                         std::vector<core::Animation>& clips);

}  // namespace ui::internal
