#pragma once
// Writes that never destroy (SQLite's and QSaveFile's pattern): the bytes go to a new
// temporary file in the target's folder, are written whole, flushed to the disk (fsync) and
// checked, then the temporary is renamed over the target. The rename is atomic on POSIX
// file systems, so a reader sees the old file or the new one, never a part. On any failure
// the old file is left as it was, the temporary is removed, and the message names the OS
// reason ("ENOSPC: no space left on device").
//
// A process that may exceed its file size limit (ulimit -f) must ignore SIGXFSZ
// (ignoreFileSizeSignal()) for the error path to run instead of the process dying.

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/report.h"

namespace core::io {

// Replaces `path` with `bytes` as described above. A new file gets the permissions a plain
// create would (0666 minus the umask); a replaced one keeps its own. False with an error
// naming `path` and the OS reason; `path` is then untouched.
bool writeFileAtomically(const std::filesystem::path& path, std::string_view bytes, Report& report);

// Moves the finished file `from` over `to` (same file system: rename(2), atomic). False
// with an error naming `to` and the OS reason; `from` is then removed and `to` untouched.
bool replaceFile(const std::filesystem::path& from, const std::filesystem::path& to,
                 Report& report);

// A path for a temporary file beside `target` that does not exist yet: same folder, name
// ".<target name>.tmp-<random>"; `suffix` is appended (e.g. ".gltf" for tools that choose
// the format by extension). Empty on failure.
std::filesystem::path temporaryPathBeside(const std::filesystem::path& target,
                                          std::string_view suffix = {});

// The OS reason for errno value `error`, as "ENOSPC: no space left on device".
std::string osReason(int error);

// Whether `output` names the same file as one of `inputs` (the same path, or through links
// or another name for the same inode). A file that does not exist yet is no input's.
bool isSameFile(const std::filesystem::path& output, std::span<const std::filesystem::path> inputs);

// SIGXFSZ ignored: a write past the file size limit then fails with EFBIG instead of
// killing the process (call once at start-up).
void ignoreFileSizeSignal();

}  // namespace core::io
