// VertexParallel (core/simd/vertex_parallel.h): thread count resolution and the split of a
// vertex range into disjoint, aligned ranges that together cover it exactly once.

#include <QtTest>

#include <atomic>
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

QTEST_APPLESS_MAIN(TestSimdVertexParallel)
#include "tst_simd_vertex_parallel.moc"
