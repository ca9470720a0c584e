#pragma once
// What the user opened: the character, its colour map and its clips, and the loading that
// produces them (Tiled's MapDocument). No selection, playback or display here: those are
// the editor's (ui::Session), which owns one Document and adapts its state to every change.
//
// Loading runs on a worker thread (QtConcurrent) and posts the result back; a request is
// all or nothing: when any file of it fails, the character and clips stay exactly as they
// were and loadFailed() carries the reader's message. The document's content changes only
// there, on the thread the Document lives on.

#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <vector>

#include "core/animation.h"
#include "core/character.h"

namespace ui {

// A clip loaded for the current character, with the file it came from.
struct Clip {
    std::shared_ptr<const core::Animation> animation;
    QString path;
};

// What a worker thread produced for one load request (internal, public for QFutureWatcher).
struct LoadOutcome {
    bool ok = false;
    std::shared_ptr<const core::Character> character;  // set when a mesh was requested
    QString characterPath;                             // absolute, with `character`
    QImage texture;                                    // the colour map found beside the mesh
    QString texturePath;
    std::vector<Clip> clips;
    std::shared_ptr<const core::Character> clipsCheckedAgainst;  // for animation-only requests
    QString failedFile;                                          // the first file that failed
    QString message;  // the reader's diagnostics ("file:line: field …"), one per line
    QString warnings;
    QString importReport;  // import::formatImportReport() of each imported file
};

namespace internal {
struct LoadControl;
}

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    // --- Loading (asynchronous) ------------------------------------------------------
    // Loads a mesh (with the .skeleton beside it) and, with it, `animations`. On success the
    // new character replaces the old one and its clips replace the old clips.
    void openCharacter(const QString& meshPath, const QStringList& animations = {});
    // Adds clips for the current character (a path already loaded is replaced by the new
    // read). Fails when there is no character or a clip's joint count does not match.
    void openAnimations(const QStringList& paths);
    // Reads the character and every clip again from their files, as openCharacter() does;
    // on success `afterReload` runs last (the editor puts back what the user was looking at).
    // Does nothing without a character.
    void reload(std::function<void()> afterReload = {});
    bool isLoading() const { return m_pending > 0; }
    // Cancels every pending request: an import stops at its next check (Assimp's parse
    // itself runs to its end) and the request fails with "import cancelled", changing
    // nothing. Seed files are read to the end, then dropped the same way.
    void cancelLoading();
    // Progress of the running import, 0..1; -1 when not known (seed files, Assimp's parse).
    double loadProgress() const;
    // The import report (import::formatImportReport) of the last successful request that
    // imported a file; empty when it read seed files only.
    QString lastImportReport() const { return m_lastImportReport; }
    // Blocks (processing events) until no load is pending or `timeoutMs` passed; for tests
    // and the command line. True when idle.
    bool waitForIdle(int timeoutMs = 30000);

    // --- Content ---------------------------------------------------------------------
    const std::shared_ptr<const core::Character>& character() const { return m_character; }
    bool hasCharacter() const { return m_character != nullptr; }
    QString characterPath() const { return m_characterPath; }
    // The character's colour map (null when none was found: the viewport draws a checker).
    // Looked up beside the mesh: <stem>.png, texture.png, ../texture/<stem>.png,
    // ../texture/texture.png (the shipped layout).
    const QImage& texture() const { return m_texture; }
    QString texturePath() const { return m_texturePath; }
    const std::vector<Clip>& clips() const { return m_clips; }
    // The clip `index`, or null for an index out of range.
    const core::Animation* animation(int index) const;

signals:
    // A new character and its clips replaced the old ones (texture and path with them).
    void characterChanged();
    // Clips were added to the current character (or read again in place of the clips of the
    // same file); `firstNew` is the index of the request's first clip.
    void clipsChanged(int firstNew);

    void loadingChanged(bool loading);
    void loadStarted(const QString& description);
    // The whole request failed; nothing changed. `file` is the first file that failed,
    // `message` the reader's diagnostics.
    void loadFailed(const QString& file, const QString& message);
    // The request succeeded (`warnings` may hold the readers' warnings); after the content's
    // own …Changed, so the editor's state already fits the new content.
    void loadSucceeded(const QString& description, const QString& warnings);
    // After loadSucceeded, when the request imported a file: the import report's text.
    void importReportReady(const QString& report);

private:
    using LoadWork = std::function<LoadOutcome(internal::LoadControl*)>;
    // A character request (open or reload): the mesh with `animations`, replacing all.
    void loadCharacter(const QString& description, const QString& meshPath,
                       const QStringList& animations, std::function<void()> afterSuccess);
    void startLoad(const QString& description, LoadWork work,
                   std::function<void()> afterSuccess = {});
    bool applyOutcome(LoadOutcome outcome, int characterRequest, bool cancelled);
    void applyCharacter(LoadOutcome& outcome);
    int mergeClips(std::vector<Clip> clips);  // returns the index of the first new clip

    std::shared_ptr<const core::Character> m_character;
    QString m_characterPath;
    QImage m_texture;
    QString m_texturePath;
    std::vector<Clip> m_clips;

    int m_pending = 0;
    std::vector<std::shared_ptr<internal::LoadControl>> m_controls;  // of the pending requests
    QString m_lastImportReport;
    int m_characterRequests = 0;  // numbers character requests; older results are dropped
};

// Short human description of a loaded character: "arm · 3 joints · 106 vertices · …".
QString describeCharacter(const core::Character& character);

}  // namespace ui
