#pragma once
// The work a load request does on a worker thread: read and validate files with the core
// readers, never touching the Session. Pure functions, so they can run anywhere.

#include <QString>
#include <QStringList>
#include <memory>

#include "core/character.h"
#include "ui/session.h"

namespace ui::internal {

// Reads `meshPath` (and the .skeleton beside it) and every animation for it.
LoadOutcome loadCharacterFiles(const QString& meshPath, const QStringList& animations);
// Reads animations for `character` (must not be null) and checks that each fits it.
LoadOutcome loadAnimationFiles(std::shared_ptr<const core::Character> character,
                               const QStringList& animations);
// The colour map for a mesh (see Session::texture()), or an empty string.
QString findTexture(const QString& meshPath);
// The path as the core readers take it.
std::filesystem::path toPath(const QString& path);

}  // namespace ui::internal
