// importSceneIsolated(): posix_spawn (safe from a multithreaded program, unlike fork
// followed by anything but exec) of skinspect-import-worker with its standard output on a
// pipe; a 20 ms poll loop forwards progress, watches cancel and the clock, and reaps the
// child; then the archive the child wrote is read back.
#include "import/isolated_import.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "import/internal/worker_protocol.h"
#include "import/scene_archive.h"

#if defined(__unix__) || defined(__APPLE__)
#define SKIN_IMPORT_POSIX 1
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#else
#define SKIN_IMPORT_POSIX 0
#endif

namespace import {
namespace {

constexpr std::uint64_t kGiB = std::uint64_t(1) << 30;

std::string gib(std::uint64_t bytes) {
    const double g = double(bytes) / double(kGiB);
    char text[32];
    std::snprintf(text, sizeof text, g == double(std::uint64_t(g)) ? "%.0f GiB" : "%.1f GiB", g);
    return text;
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
}

#if SKIN_IMPORT_POSIX

// A private directory for the archive and the child's stderr, removed on destruction.
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        std::error_code ec;
        std::string pattern =
            (std::filesystem::temp_directory_path(ec) / "skinspect-import-XXXXXX").string();
        if (ec) pattern = "/tmp/skinspect-import-XXXXXX";
        if (mkdtemp(pattern.data())) path = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
};

// The last non-empty line the child wrote on stderr (glibc's "free(): invalid pointer"
// and the like), at most 300 characters; empty when there is none.
std::string lastLine(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    if (last.size() > 300) last = last.substr(0, 300) + "...";
    return last;
}

// True when the child's stderr holds `text`.
bool stderrHas(const std::filesystem::path& file, const std::string& text) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.find(text) != std::string::npos) return true;
    return false;
}

enum class Stop { None, Cancelled, TimedOut };

struct Child {
    pid_t pid = -1;
    int status = 0;
    Stop stop = Stop::None;
};

// Reads "progress F" lines from `fd` (non-blocking) into the caller's callback.
class ProgressReader {
public:
    explicit ProgressReader(int fd) : m_fd(fd) {}
    // False when the callback asked to cancel.
    bool pump(const ImportOptions& options) {
        char buffer[512];
        bool keepGoing = true;
        for (;;) {
            const ssize_t n = read(m_fd, buffer, sizeof buffer);
            if (n <= 0) {
                if (n == 0) m_eof = true;
                break;
            }
            m_line.append(buffer, size_t(n));
        }
        for (size_t end; (end = m_line.find('\n')) != std::string::npos; m_line.erase(0, end + 1)) {
            const std::string line = m_line.substr(0, end);
            if (line.rfind(internal::kProgressPrefix, 0) != 0 || !options.progress) continue;
            const float f =
                std::strtof(line.c_str() + std::strlen(internal::kProgressPrefix), nullptr);
            keepGoing = options.progress(std::clamp(f, 0.0f, 1.0f)) && keepGoing;
        }
        return keepGoing;
    }
    bool eof() const { return m_eof; }

private:
    int m_fd;
    bool m_eof = false;
    std::string m_line;
};

// Waits for the child, forwarding progress; kills it on cancel or timeout.
void supervise(Child& child, int progressFd, const ImportOptions& options, double timeLimit) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    ProgressReader progress(progressFd);
    for (;;) {
        pollfd p{progressFd, POLLIN, 0};
        if (!progress.eof())
            poll(&p, 1, 20);
        else
            usleep(20'000);
        if (!progress.pump(options) || (options.cancel && options.cancel->load()))
            child.stop = Stop::Cancelled;
        else if (std::chrono::duration<double>(Clock::now() - start).count() > timeLimit)
            child.stop = Stop::TimedOut;
        if (child.stop != Stop::None) {
            kill(child.pid, SIGKILL);
            waitpid(child.pid, &child.status, 0);
            return;
        }
        const pid_t done = waitpid(child.pid, &child.status, WNOHANG);
        if (done == child.pid || done < 0) {
            progress.pump(options);
            return;
        }
    }
}

// The error for a child that did not exit normally with status 0.
std::string childFailure(const Child& child, const WorkerOptions& w, std::uint64_t memoryLimit,
                         const std::string& file, const std::filesystem::path& stderrFile) {
    const std::string reading = " reading " + file;
    std::string text;
    const std::string detail = lastLine(stderrFile);
    // A sanitizer build's allocator reports an exhausted limit itself, and exits.
    const bool sanitizerOutOfMemory =
        stderrHas(stderrFile, "SUMMARY: AddressSanitizer: out-of-memory") ||
        stderrHas(stderrFile, "SUMMARY: AddressSanitizer: allocation-size-too-big");
    if ((WIFEXITED(child.status) && WEXITSTATUS(child.status) == kWorkerExitOutOfMemory) ||
        sanitizerOutOfMemory)
        return "the importer ran out of memory (limit " + gib(memoryLimit) + ")" + reading;
    if (WIFSIGNALED(child.status)) {
        const int sig = WTERMSIG(child.status);
        if (sig == SIGXCPU)
            text =
                "the importer ran out of CPU time (limit " + seconds(w.timeLimit) + ")" + reading;
        else if (sig == SIGKILL)
            text = "the importer was killed" + reading + " (the system may have run out of memory)";
        else
            text = "the importer crashed (signal " + std::to_string(sig) + ", " + strsignal(sig) +
                   ")" + reading;
    } else {
        text = "the importer failed (exit status " +
               std::to_string(WIFEXITED(child.status) ? WEXITSTATUS(child.status) : -1) + ")" +
               reading;
    }
    return detail.empty() ? text : text + ": " + detail;
}

// Spawns the worker with stdout on `pipeWrite`, stderr to `stderrFile`. -1 on failure.
pid_t spawnWorker(const std::filesystem::path& worker, const std::vector<std::string>& args,
                  int pipeRead, int pipeWrite, const std::filesystem::path& stderrFile) {
    std::vector<std::string> argvStrings;
    argvStrings.push_back(worker.string());
    argvStrings.insert(argvStrings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : argvStrings) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, pipeRead);
    posix_spawn_file_actions_adddup2(&actions, pipeWrite, STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipeWrite);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrFile.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    pid_t pid = -1;
    const int rc =
        posix_spawn(&pid, argvStrings[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? pid : -1;
}

std::optional<ImportedScene> runWorker(const std::filesystem::path& worker,
                                       const std::filesystem::path& path,
                                       const ImportOptions& options, core::Report& report,
                                       const WorkerOptions& w) {
    const std::string file = path.filename().string();
    TempDir dir;
    int fds[2];
    if (dir.path.empty() || pipe2(fds, O_CLOEXEC) != 0) {
        report.error(file, 0,
                     std::string("cannot start the import worker: ") + std::strerror(errno));
        return std::nullopt;
    }
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
    internal::WorkerRequest request;
    request.options = options;
    request.memoryLimit = w.memoryLimit ? w.memoryLimit : defaultMemoryLimit();
    request.cpuLimit = w.timeLimit;
    request.input = std::filesystem::absolute(path).string();
    request.output = (dir.path / "scene.archive").string();
    const std::filesystem::path stderrFile = dir.path / "stderr.txt";
    Child child;
    child.pid = spawnWorker(worker, internal::workerArguments(request), fds[0], fds[1], stderrFile);
    close(fds[1]);
    if (child.pid < 0) {
        close(fds[0]);
        report.error(file, 0, "cannot start the import worker " + worker.string());
        return std::nullopt;
    }
    supervise(child, fds[0], options, w.timeLimit);
    close(fds[0]);
    if (child.stop == Stop::Cancelled) {
        report.error(file, 0, "import cancelled");
        return std::nullopt;
    }
    if (child.stop == Stop::TimedOut) {
        report.error(file, 0,
                     "the importer took longer than " + seconds(w.timeLimit) + " reading " + file +
                         ": stopped");
        return std::nullopt;
    }
    if (!WIFEXITED(child.status) || WEXITSTATUS(child.status) != 0) {
        report.error(file, 0, childFailure(child, w, request.memoryLimit, file, stderrFile));
        return std::nullopt;
    }
    std::optional<ImportedScene> scene = readSceneArchive(request.output, file, report);
    if (scene && scene->character) scene->character->file = file;  // not in the archive
    return scene;
}

#endif  // SKIN_IMPORT_POSIX

}  // namespace

std::uint64_t defaultMemoryLimit() {
    std::uint64_t limit = 8 * kGiB;
#if SKIN_IMPORT_POSIX
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0)
        limit = std::min(limit, std::uint64_t(pages) * std::uint64_t(pageSize) / 2);
#endif
    return limit;
}

std::filesystem::path findImportWorker() {
    std::error_code ec;
    if (const char* env = std::getenv("SKINSPECT_IMPORT_WORKER"); env && *env)
        if (std::filesystem::is_regular_file(env, ec)) return env;
#if SKIN_IMPORT_POSIX
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const std::filesystem::path beside = self.parent_path() / "skinspect-import-worker";
        if (std::filesystem::is_regular_file(beside, ec)) return beside;
    }
#endif
    return {};
}

std::optional<ImportedScene> importSceneIsolated(const std::filesystem::path& path,
                                                 const ImportOptions& options, core::Report& report,
                                                 const WorkerOptions& worker) {
    const std::filesystem::path executable =
        worker.worker.empty() ? findImportWorker() : worker.worker;
    std::error_code ec;
#if SKIN_IMPORT_POSIX
    if (!executable.empty() && std::filesystem::is_regular_file(executable, ec)) {
        if (!std::filesystem::is_regular_file(path, ec)) {  // the same error as in-process
            report.error(path.filename().string(), 0,
                         "cannot open '" + path.string() + "': not a readable file");
            return std::nullopt;
        }
        return runWorker(executable, path, options, report, worker);
    }
#endif
    report.warning(path.filename().string(), 0,
                   "the import worker (skinspect-import-worker) was not found beside the program: "
                   "importing in this process, without a memory or time limit");
    return importScene(path, options, report);
}

}  // namespace import
