// Writes through a temporary file and rename(2), the pattern of SQLite's journal and Qt's
// QSaveFile, with POSIX calls (the core's platform is Linux; see atomic_file.h).
#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <random>

namespace core::io {
namespace {

const char* errnoName(int error) {
    switch (error) {
        case ENOSPC:
            return "ENOSPC";
        case EFBIG:
            return "EFBIG";
        case EDQUOT:
            return "EDQUOT";
        case EACCES:
            return "EACCES";
        case EPERM:
            return "EPERM";
        case EROFS:
            return "EROFS";
        case ENOENT:
            return "ENOENT";
        case ENOTDIR:
            return "ENOTDIR";
        case EISDIR:
            return "EISDIR";
        case EIO:
            return "EIO";
        case EXDEV:
            return "EXDEV";
        case ENAMETOOLONG:
            return "ENAMETOOLONG";
        case EEXIST:
            return "EEXIST";
        default:
            return nullptr;
    }
}

// The permissions `path` should get: its own when it exists, else 0666 minus the umask.
mode_t targetMode(const std::filesystem::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

bool fail(Report& report, const std::filesystem::path& path, const std::string& what, int error) {
    report.error(path.string(), 0, what + ": " + osReason(error));
    return false;
}

bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = EIO;
            return false;
        }
        bytes.remove_prefix(static_cast<size_t>(n));
    }
    return true;
}

}  // namespace

std::string osReason(int error) {
    const char* name = errnoName(error);
    const std::string text = std::strerror(error);
    std::string lower = text;
    if (!lower.empty())
        lower[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lower[0])));
    return name ? std::string(name) + ": " + lower
                : lower + " (errno " + std::to_string(error) + ")";
}

std::filesystem::path temporaryPathBeside(const std::filesystem::path& target,
                                          std::string_view suffix) {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    const std::filesystem::path dir =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    for (int attempt = 0; attempt < 16; ++attempt) {
        char tag[20];
        std::snprintf(tag, sizeof tag, "%012llx",
                      static_cast<unsigned long long>(rng() & 0xffffffffffffULL));
        std::filesystem::path candidate =
            dir / ("." + target.filename().string() + ".tmp-" + tag + std::string(suffix));
        std::error_code ec;
        if (!std::filesystem::exists(candidate, ec) && !ec) return candidate;
    }
    return {};
}

bool writeFileAtomically(const std::filesystem::path& path, std::string_view bytes,
                         Report& report) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        return fail(report, path, "cannot write the file", EISDIR);
    const std::filesystem::path temp = temporaryPathBeside(path);
    if (temp.empty()) return fail(report, path, "cannot create a temporary file beside it", EEXIST);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) return fail(report, path, "cannot create a temporary file beside it", errno);
    const bool written =
        writeAll(fd, bytes) && ::fchmod(fd, targetMode(path)) == 0 && ::fsync(fd) == 0;
    const int writeError = errno;
    if (::close(fd) != 0 && written) {
        const int closeError = errno;
        ::unlink(temp.c_str());
        return fail(report, path, "cannot write the file", closeError);
    }
    if (!written) {
        ::unlink(temp.c_str());
        return fail(report, path, "cannot write the file", writeError);
    }
    return replaceFile(temp, path, report);
}

bool replaceFile(const std::filesystem::path& from, const std::filesystem::path& to,
                 Report& report) {
    if (::rename(from.c_str(), to.c_str()) == 0) return true;
    const int error = errno;
    ::unlink(from.c_str());
    return fail(report, to, "cannot replace the file", error);
}

bool isSameFile(const std::filesystem::path& output,
                std::span<const std::filesystem::path> inputs) {
    std::error_code ec;
    if (!std::filesystem::exists(output, ec)) return false;
    for (const std::filesystem::path& input : inputs) {
        std::error_code e2;
        if (std::filesystem::equivalent(output, input, e2) && !e2) return true;
    }
    return false;
}

void ignoreFileSizeSignal() {
    std::signal(SIGXFSZ, SIG_IGN);
}

}  // namespace core::io
