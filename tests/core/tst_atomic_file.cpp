// core::io::writeFileAtomically and friends (core/io/atomic_file.h): a write replaces its
// target whole or not at all. The failure is injected with the file size limit
// (RLIMIT_FSIZE, what `ulimit -f` sets; SIGXFSZ ignored), which needs no privileges: the old
// file must stay byte for byte, no temporary may stay behind, and the message names the OS
// reason. Also: permissions, a directory or a missing folder as target, and sameness of
// files through links.

#include <QTemporaryDir>
#include <QtTest>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/io/atomic_file.h"

namespace fs = std::filesystem;
using namespace core;

namespace {

std::string contentsOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Files of `dir` other than `keep`.
int strayFiles(const fs::path& dir, const fs::path& keep) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename() != keep.filename();
    return n;
}

// While alive, files may grow to `bytes` at most (and SIGXFSZ is ignored).
struct FileSizeLimit {
    rlimit old{};
    explicit FileSizeLimit(rlim_t bytes) {
        io::ignoreFileSizeSignal();
        getrlimit(RLIMIT_FSIZE, &old);
        rlimit lower = old;
        lower.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &lower);
    }
    ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old); }
};

}  // namespace

class TestAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void refusesDirectoryAndMissingFolder();
    void writesNewFileWithUmaskPermissions();
    void replaceKeepsPermissions();
    void failedWriteKeepsTheOldFile();
    void sameFileThroughLinks();
    void osReasonNamesTheError();
};

void TestAtomicFile::refusesDirectoryAndMissingFolder() {
    QTemporaryDir dir;
    Report report;
    QVERIFY(!io::writeFileAtomically(dir.path().toStdString(), "x", report));
    QVERIFY2(QString::fromStdString(report.text()).contains("EISDIR"), report.text().c_str());
    Report missing;
    QVERIFY(!io::writeFileAtomically(fs::path(dir.path().toStdString()) / "no" / "such.obj", "x",
                                     missing));
    QVERIFY2(QString::fromStdString(missing.text()).contains("ENOENT: no such file or directory"),
             missing.text().c_str());
}

void TestAtomicFile::writesNewFileWithUmaskPermissions() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "new.txt";
    const mode_t mask = umask(022);
    Report report;
    QVERIFY2(io::writeFileAtomically(path, "hello\n", report), report.text().c_str());
    umask(mask);
    QCOMPARE(contentsOf(path), std::string("hello\n"));
    struct stat st {};
    QCOMPARE(stat(path.c_str(), &st), 0);
    QCOMPARE(st.st_mode & 0777, mode_t(0644));
    QCOMPARE(strayFiles(path.parent_path(), path), 0);
}

void TestAtomicFile::replaceKeepsPermissions() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "kept.txt";
    Report report;
    QVERIFY(io::writeFileAtomically(path, "old", report));
    QCOMPARE(chmod(path.c_str(), 0640), 0);
    QVERIFY(io::writeFileAtomically(path, "new contents", report));
    QCOMPARE(contentsOf(path), std::string("new contents"));
    struct stat st {};
    QCOMPARE(stat(path.c_str(), &st), 0);
    QCOMPARE(st.st_mode & 0777, mode_t(0640));
}

void TestAtomicFile::failedWriteKeepsTheOldFile() {
    QTemporaryDir dir;
    const fs::path path = fs::path(dir.path().toStdString()) / "good.obj";
    const std::string good(20000, 'g');
    Report report;
    QVERIFY(io::writeFileAtomically(path, good, report));
    {
        const FileSizeLimit limit(8192);
        QVERIFY(!io::writeFileAtomically(path, std::string(100000, 'n'), report));
    }
    QVERIFY2(QString::fromStdString(report.text())
                 .contains("good.obj: cannot write the file: EFBIG: file too large"),
             report.text().c_str());
    QCOMPARE(contentsOf(path), good);
    QCOMPARE(strayFiles(path.parent_path(), path), 0);  // the temporary is gone
}

void TestAtomicFile::sameFileThroughLinks() {
    QTemporaryDir dir;
    const fs::path base(dir.path().toStdString());
    Report report;
    QVERIFY(io::writeFileAtomically(base / "a.basemesh", "a", report));
    QVERIFY(io::writeFileAtomically(base / "b.basemesh", "b", report));
    fs::create_symlink(base / "a.basemesh", base / "link.obj");
    fs::create_hard_link(base / "a.basemesh", base / "hard.obj");
    const std::vector<fs::path> inputs{base / "a.basemesh"};
    QVERIFY(io::isSameFile(base / "a.basemesh", inputs));
    QVERIFY(io::isSameFile(base / "." / "a.basemesh", inputs));
    QVERIFY(io::isSameFile(base / "link.obj", inputs));
    QVERIFY(io::isSameFile(base / "hard.obj", inputs));
    QVERIFY(!io::isSameFile(base / "b.basemesh", inputs));
    QVERIFY(!io::isSameFile(base / "new.obj", inputs));  // not there yet: nobody's
}

void TestAtomicFile::osReasonNamesTheError() {
    QCOMPARE(QString::fromStdString(io::osReason(ENOSPC)),
             QString("ENOSPC: no space left on device"));
    QVERIFY(QString::fromStdString(io::osReason(EFBIG)).startsWith("EFBIG: "));
}

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "tst_atomic_file.moc"
