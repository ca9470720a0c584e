// VertexParallel (core/simd/vertex_parallel.h): thread count resolution and the split of a
// vertex range into disjoint, aligned ranges that together cover it exactly once.

#include <QtTest>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "core/simd/vertex_parallel.h"

using core::simd::VertexParallel;

namespace {

struct Coverage {
    std::vector<std::atomic<int>> hits;
    std::mutex mutex;
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    std::vector<std::thread::id> threads;
    explicit Coverage(std::size_t n) : hits(n) {}
};

void record(const void* context, std::size_t begin, std::size_t end) {
    auto* c = static_cast<Coverage*>(const_cast<void*>(context));
    for (std::size_t v = begin; v < end; ++v) c->hits[v].fetch_add(1);
    std::lock_guard<std::mutex> lock(c->mutex);
    c->ranges.emplace_back(begin, end);
    c->threads.push_back(std::this_thread::get_id());
}

}  // namespace

class TestSimdVertexParallel : public QObject {
    Q_OBJECT
private slots:
    void threadCountResolves();
    void coversEveryVertexOnce_data();
    void coversEveryVertexOnce();
    void oneThreadRunsInlineAsOneRange();
    void callingThreadRunsTheFirstRange();
    void backToBackJobsNeverOverlap();
    void jobsAfterTheWorkersSleptStillRun();
    void threadCountChangesBetweenJobs();
    void workersStartWithTheFirstSplitJob();
};

void TestSimdVertexParallel::threadCountResolves() {
    VertexParallel p;
    QCOMPARE(p.threadCount(), 1);
    p.setThreadCount(3);
    QCOMPARE(p.threadCount(), 3);
    p.setThreadCount(0);
    QCOMPARE(p.threadCount(), int(std::max(1u, std::thread::hardware_concurrency())));
    p.setThreadCount(-4);
    QCOMPARE(p.threadCount(), 1);
}

void TestSimdVertexParallel::coversEveryVertexOnce_data() {
    QTest::addColumn<int>("threads");
    QTest::addColumn<int>("count");
    for (int threads : {2, 3, 8})
        for (int count : {0, 1, 100, 8191, 8192, 100003})
            QTest::newRow(qPrintable(QString("%1 threads, %2").arg(threads).arg(count)))
                << threads << count;
}

void TestSimdVertexParallel::coversEveryVertexOnce() {
    QFETCH(int, threads);
    QFETCH(int, count);
    VertexParallel p;
    p.setThreadCount(threads);
    Coverage c(static_cast<std::size_t>(count));
    p.run(static_cast<std::size_t>(count), &record, &c);
    for (int v = 0; v < count; ++v) QCOMPARE(c.hits[size_t(v)].load(), 1);
    QVERIFY(int(c.ranges.size()) <= threads);
    for (const auto& [begin, end] : c.ranges) {
        QVERIFY(begin < end);
        QCOMPARE(begin % core::simd::kRangeAlignment, size_t(0));  // range starts on the grid
    }
    // Large counts really are split (small ones may run as one range).
    if (count >= 2 * int(core::simd::kMinVerticesPerThread)) QVERIFY(c.ranges.size() >= 2);
}

void TestSimdVertexParallel::oneThreadRunsInlineAsOneRange() {
    VertexParallel p;
    Coverage c(50000);
    p.run(50000, &record, &c);
    QCOMPARE(c.ranges.size(), size_t(1));
    QCOMPARE(c.threads.front(), std::this_thread::get_id());
}

// The caller takes range 0; the other range is claimed by the worker, or by the caller when
// the worker is not running yet. Over many jobs the worker takes part (on a loaded machine
// it may miss some).
void TestSimdVertexParallel::callingThreadRunsTheFirstRange() {
    VertexParallel p;
    p.setThreadCount(2);
    int byWorker = 0;
    for (int job = 0; job < 200; ++job) {
        Coverage c(100000);
        p.run(100000, &record, &c);
        QCOMPARE(c.ranges.size(), size_t(2));
        for (std::size_t i = 0; i < c.ranges.size(); ++i) {
            if (c.ranges[i].first == 0) QCOMPARE(c.threads[i], std::this_thread::get_id());
            if (c.threads[i] != std::this_thread::get_id()) ++byWorker;
        }
        for (int v = 0; v < 100000; v += 997) QCOMPARE(c.hits[size_t(v)].load(), 1);
    }
    QVERIFY(byWorker > 0);
}

namespace {

// Every vertex's counter must equal the job number before the job adds one: a range run
// late (after run() returned) or twice, or a job reading the next one's size, breaks it.
struct Sequenced {
    std::vector<std::atomic<int>> done;
    std::atomic<int> job{0};
    std::atomic<int> wrong{0};
    explicit Sequenced(std::size_t n) : done(n) {}
};

void advance(const void* context, std::size_t begin, std::size_t end) {
    auto* s = static_cast<Sequenced*>(const_cast<void*>(context));
    const int job = s->job.load();
    for (std::size_t v = begin; v < end; ++v)
        if (s->done[v].fetch_add(1) != job) s->wrong.fetch_add(1);
}

}  // namespace

void TestSimdVertexParallel::backToBackJobsNeverOverlap() {
    for (int threads : {2, 3, 8}) {
        VertexParallel p;
        p.setThreadCount(threads);
        Sequenced s(40000);
        // Sizes from one range to one per thread, so that some jobs leave workers idle.
        const std::size_t sizes[] = {40000, 9000, 100, 40000, 20000, 4096 * 3, 1};
        for (int job = 0; job < 700; ++job) {
            const std::size_t n = sizes[job % 7];
            p.run(n, &advance, &s);
            // Vertices past n were not in this job: bring them level for the next one.
            for (std::size_t v = n; v < s.done.size(); ++v) s.done[v].fetch_add(1);
            s.job.fetch_add(1);
        }
        QCOMPARE(s.wrong.load(), 0);
        for (const std::atomic<int>& d : s.done) QCOMPARE(d.load(), 700);
    }
}

void TestSimdVertexParallel::jobsAfterTheWorkersSleptStillRun() {
    VertexParallel p;
    p.setThreadCount(2);
    for (int i = 0; i < 3; ++i) {
        // Well past the workers' polling time, so they wait asleep for this job.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        Coverage c(30000);
        p.run(30000, &record, &c);
        QCOMPARE(c.ranges.size(), size_t(2));
        for (int v = 0; v < 30000; ++v) QCOMPARE(c.hits[size_t(v)].load(), 1);
    }
}

void TestSimdVertexParallel::threadCountChangesBetweenJobs() {
    VertexParallel p;
    for (int threads : {2, 4, 1, 3, 2, 0}) {
        p.setThreadCount(threads);
        Coverage c(100000);
        p.run(100000, &record, &c);
        QCOMPARE(int(c.ranges.size()), p.threadCount());
        for (int v = 0; v < 100000; ++v) QCOMPARE(c.hits[size_t(v)].load(), 1);
    }
}  // the last count's workers are joined here, some of them asleep

namespace {

// Threads of this process (Linux: one /proc/self/task entry each).
int processThreads() {
    int n = 0;
    for ([[maybe_unused]] const auto& entry :
         std::filesystem::directory_iterator("/proc/self/task"))
        ++n;
    return n;
}

// processThreads() once it equals `expected`, or after 2 s: a joined thread's task entry
// can outlive the join by a moment (the kernel wakes the joiner before it reaps the task).
int settledThreads(int expected) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    int n = processThreads();
    while (n != expected && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        n = processThreads();
    }
    return n;
}

}  // namespace

// setThreadCount() is cheap (the benchmark runner probes unprepared backends with it): the
// workers start with the first job that is split, and end with the VertexParallel.
void TestSimdVertexParallel::workersStartWithTheFirstSplitJob() {
    if (!std::filesystem::exists("/proc/self/task")) QSKIP("needs Linux's /proc/self/task");
    const int before = processThreads();
    {
        VertexParallel p;
        p.setThreadCount(4);
        QCOMPARE(processThreads(), before);
        Coverage small(100);
        p.run(100, &record, &small);  // one range: runs inline
        QCOMPARE(processThreads(), before);
        Coverage c(100000);
        p.run(100000, &record, &c);
        QCOMPARE(settledThreads(before + 3), before + 3);
        p.setThreadCount(2);
        QCOMPARE(settledThreads(before), before);
    }
    QCOMPARE(settledThreads(before), before);
}

QTEST_APPLESS_MAIN(TestSimdVertexParallel)
#include "tst_simd_vertex_parallel.moc"
