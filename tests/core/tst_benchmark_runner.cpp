// The benchmark runner: statistics of runs, replication of a character, the pose cycle,
// case order, ratios, errors, progress, cancel and the CSV. No timing is asserted: fake
// backends count their calls, and ratios are checked against the results' own rates.

#include <QtTest>

#include <memory>

#include "bench_fakes.h"
#include "core/benchmark_runner.h"
#include "core/io/animation_io.h"
#include "core/simd/kernel_target.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/reference_skinning.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "csv_fields.h"
#include "test_fixtures.h"

using namespace core;
using namespace bench_fakes;

class TestBenchmarkRunner : public QObject {
    Q_OBJECT
private slots:
    void summariseRunsTakesMedianAndSpread();
    void replicateKeepsCountsAndFaces_data();
    void replicateKeepsCountsAndFaces();
    void replicatedCopiesDeformLikeTheOriginal();
    void posesAreEvenlySpacedOverTheClip();
    void posesWithoutClipAreTheBindPose();
    void runsBaselineFirstAndComputesRatios();
    void positionsOnlyAndThreadsReachTheBackend();
    void normalLengthReachesTheBackend();
    void bandwidthForAThreadCount();
    void boundUsesTheResultsThreadCount();
    void missingBaselineLeavesRatiosZero();
    void failingCasesAreRecordedOthersRun();
    void cancelStopsBetweenFrames();
    void realCpuBackendsRun();
    void csvHasHeaderAndOneRowPerResult();
    void describeMachineFillsEveryField();
    void describeMachineMeasuresEachThreadCountOnce();
    void describeMachineNamesTheSimdTarget();
    void loadAverageIsThreeNumbers();
    void laterThreadPassesRunOnlyThreadedBackends();
};

void TestBenchmarkRunner::summariseRunsTakesMedianAndSpread() {
    BenchStats s = summariseRuns({3.0, 1.0, 2.0});
    QCOMPARE(s.median, 2.0);
    QCOMPARE(s.min, 1.0);
    QCOMPARE(s.max, 3.0);
    s = summariseRuns({4.0, 1.0, 3.0, 2.0});
    QCOMPARE(s.median, 2.5);
    QCOMPARE(s.min, 1.0);
    QCOMPARE(s.max, 4.0);
    s = summariseRuns({7.0});
    QCOMPARE(s.median, 7.0);
    QCOMPARE(s.min, 7.0);
    QCOMPARE(s.max, 7.0);
    s = summariseRuns({});
    QCOMPARE(s.median, 0.0);
    QCOMPARE(s.max, 0.0);
}

void TestBenchmarkRunner::replicateKeepsCountsAndFaces_data() {
    QTest::addColumn<int>("vertices");
    QTest::newRow("as loaded (0)") << 0;
    QTest::newRow("smaller than the mesh") << 50;
    QTest::newRow("exactly 3 copies") << 3 * 106;
    QTest::newRow("2 copies and a partial one") << 2 * 106 + 50;
}

void TestBenchmarkRunner::replicateKeepsCountsAndFaces() {
    QFETCH(int, vertices);
    const Character arm = fixtures::loadArm();
    const int n = arm.mesh.vertexCount();
    QCOMPARE(n, 106);
    const Character copy = replicateCharacter(arm, static_cast<std::size_t>(vertices));
    const int expected = vertices == 0 ? n : vertices;
    QCOMPARE(copy.mesh.vertexCount(), expected);
    // Polygons: every one per whole copy, and in the partial copy those whose vertices all
    // fall below its vertex count.
    const int whole = expected / n, rest = expected % n;
    int partialFaces = 0, partialTriangles = 0;
    for (int f = 0; f < arm.mesh.faceCount(); ++f) {
        const auto begin =
            arm.mesh.faceIndices().begin() + arm.mesh.faceOffsets()[static_cast<size_t>(f)];
        const auto end =
            arm.mesh.faceIndices().begin() + arm.mesh.faceOffsets()[static_cast<size_t>(f) + 1];
        if (rest > 0 && std::all_of(begin, end, [&](std::uint32_t i) { return int(i) < rest; })) {
            ++partialFaces;
            partialTriangles += static_cast<int>(end - begin) - 2;
        }
    }
    QCOMPARE(copy.mesh.faceCount(), whole * arm.mesh.faceCount() + partialFaces);
    QCOMPARE(copy.mesh.triangleCount(), whole * arm.mesh.triangleCount() + partialTriangles);
    for (std::uint32_t index : copy.mesh.faceIndices()) QVERIFY(int(index) < expected);
    // Each vertex is a copy of vertex i mod n; skeleton and bind pose unchanged.
    for (int v = 0; v < expected; ++v) {
        QCOMPARE(copy.mesh.positions()[static_cast<size_t>(v)],
                 arm.mesh.positions()[static_cast<size_t>(v % n)]);
        QVERIFY(std::ranges::equal(copy.mesh.influences(v), arm.mesh.influences(v % n)));
    }
    QCOMPARE(copy.skeleton.jointCount(), arm.skeleton.jointCount());
    QVERIFY(std::ranges::equal(copy.skeleton.names(), arm.skeleton.names()));
    QVERIFY(std::ranges::equal(copy.skeleton.parents(), arm.skeleton.parents()));
    QVERIFY(copy.bindPose == arm.bindPose);
    QCOMPARE(copy.bindPoseSource, arm.bindPoseSource);
    QCOMPARE(copy.name, arm.name);
}

void TestBenchmarkRunner::replicatedCopiesDeformLikeTheOriginal() {
    const Character arm = fixtures::loadArm();
    const size_t n = static_cast<size_t>(arm.mesh.vertexCount());
    const size_t count = 2 * n + 50;
    const Character copy = replicateCharacter(arm, count);
    std::mt19937 rng(7);
    const Pose pose = fixtures::randomPose(rng, arm.skeleton.jointCount());

    // The per-vertex reference formula: every copy of a vertex, bit for bit the same.
    std::vector<glm::dvec3> ra, rb, rna, rnb;
    referenceSkinLbs(arm.mesh, pose, ra, &arm.bindPose, &rna);
    referenceSkinLbs(copy.mesh, pose, rb, &copy.bindPose, &rnb);
    QCOMPARE(rb.size(), count);
    for (size_t v = 0; v < count; ++v) QVERIFY(rb[v] == ra[v % n]);
    // Whole copies keep every polygon, hence the same bind normals: same deformed normals.
    for (size_t v = 0; v < 2 * n; ++v) QVERIFY(rnb[v] == rna[v % n]);

    // cpu-lbs-seed on both: the same to float round-off (a SIMD kernel may run a vertex in
    // another lane or in its tail loop, with other rounding).
    BackendRegistry registry;
    registerCpuBackends(registry);
    std::unique_ptr<SkinningBackend> a = registry.create("cpu-lbs-seed"),
                                     b = registry.create("cpu-lbs-seed");
    Report report;
    QVERIFY(a->prepare(arm, report));
    QVERIFY(b->prepare(copy, report));
    std::vector<glm::vec3> pa(n), na(n), pb(count), nb(count);
    QVERIFY(a->skin(pose, pa, na));
    QVERIFY(b->skin(pose, pb, nb));
    for (size_t v = 0; v < count; ++v) QVERIFY(glm::length(pb[v] - pa[v % n]) < 1e-5f);
    for (size_t v = 0; v < 2 * n; ++v) QVERIFY(glm::length(nb[v] - na[v % n]) < 1e-5f);
}

void TestBenchmarkRunner::posesAreEvenlySpacedOverTheClip() {
    const Character arm = fixtures::loadArm();
    Report report;
    std::optional<Animation> clip = io::readAnimationFile(
        std::string(SKIN_TEST_DATA_DIR) + "/arm_bend.animation", arm.skeleton.jointCount(), report);
    QVERIFY2(clip, report.text().c_str());
    QCOMPARE(clip->frameCount(), 10);
    // 5 poses over a 10-key loop: keys 0, 2, 4, 6, 8.
    const std::vector<Pose> poses = benchPoses(arm, &*clip, 5);
    QCOMPARE(poses.size(), size_t(5));
    for (int i = 0; i < 5; ++i) {
        const Pose& key = clip->key(2 * i);
        for (int j = 0; j < arm.skeleton.jointCount(); ++j) {
            const size_t jj = static_cast<size_t>(j);
            QVERIFY(glm::length(poses[static_cast<size_t>(i)].positions[jj] - key.positions[jj]) <
                    1e-5f);
            QVERIFY(std::abs(glm::dot(poses[static_cast<size_t>(i)].orientations[jj],
                                      key.orientations[jj])) > 1.0f - 1e-5f);
        }
    }
}

void TestBenchmarkRunner::posesWithoutClipAreTheBindPose() {
    const Character arm = fixtures::loadArm();
    const std::vector<Pose> poses = benchPoses(arm, nullptr, 3);
    QCOMPARE(poses.size(), size_t(3));
    for (const Pose& p : poses) QVERIFY(p == arm.bindPose);
}

void TestBenchmarkRunner::runsBaselineFirstAndComputesRatios() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake-fast", log);
    addFake(registry, kBaselineBackend, log);
    BenchConfig config = smallConfig({"fake-fast"});
    config.vertexCounts = {0, 250};
    const BenchMachine machine = fakeMachine();
    std::vector<std::pair<int, int>> progress;
    BenchCallbacks callbacks;
    callbacks.progress = [&](int done, int total, const BenchResult&) {
        progress.push_back({done, total});
    };

    const Character arm = fixtures::loadArm();
    const std::vector<BenchResult> results =
        runBenchmark(config, arm, nullptr, registry, machine, callbacks);
    QCOMPARE(results.size(), size_t(4));
    const char* names[] = {kBaselineBackend, "fake-fast", kBaselineBackend, "fake-fast"};
    const size_t sizes[] = {106, 106, 250, 250};
    for (size_t i = 0; i < 4; ++i) {
        const BenchResult& r = results[i];
        QCOMPARE(r.backend, std::string(names[i]));
        QCOMPARE(r.vertices, sizes[i]);
        QVERIFY2(r.error.empty(), r.error.c_str());
        QCOMPARE(r.simdTarget, std::string("FAKE"));
        QCOMPARE(r.runs, 2);
        QCOMPARE(r.frames, 3);
        QVERIFY(r.msPerFrameMin <= r.msPerFrame && r.msPerFrame <= r.msPerFrameMax);
        QVERIFY(r.verticesPerSecond > 0);
        QVERIFY(qFuzzyCompare(r.verticesPerSecond * r.msPerFrame / 1000.0, double(r.vertices)));
        QCOMPARE(r.boundVerticesPerSecond, 1.0e10 / 100.0);
        QVERIFY(qFuzzyCompare(r.ratioToBound, r.verticesPerSecond / r.boundVerticesPerSecond));
        const BenchResult& baseline = results[i & ~size_t(1)];
        QVERIFY(qFuzzyCompare(r.ratioToBaseline, r.verticesPerSecond / baseline.verticesPerSecond));
    }
    QCOMPARE(results[0].ratioToBaseline, 1.0);
    // Four cases of 4 warm-up + 2 x 3 timed frames each.
    QCOMPARE(log.prepared, 4);
    QCOMPARE(log.deformCalls, 4 * (4 + 2 * 3));
    QCOMPARE(progress, (std::vector<std::pair<int, int>>{{1, 4}, {2, 4}, {3, 4}, {4, 4}}));
}

void TestBenchmarkRunner::positionsOnlyAndThreadsReachTheBackend() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake", log);
    BenchConfig config = smallConfig({"fake"});
    config.normals = false;
    config.threads = 3;
    BenchMachine machine = fakeMachine();
    machine.copyBandwidths = {{1, 1.0e10}, {3, 1.2e10}};
    const std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, machine);
    QCOMPARE(results.size(), size_t(1));
    QCOMPARE(log.threadsAsked, 3);
    QCOMPARE(results[0].threads, 3);
    QVERIFY(!log.lastWithNormals);
    QVERIFY(!results[0].normals);
    QCOMPARE(results[0].boundVerticesPerSecond,
             1.2e10 / 40.0);  // 3 threads' bandwidth, positions' bytes
}

void TestBenchmarkRunner::normalLengthReachesTheBackend() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake", log);
    BenchConfig config = smallConfig({"fake"});
    QCOMPARE(config.normalLength, NormalLength::Unnormalised);  // what a renderer draws
    std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine());
    QCOMPARE(log.lastLength, NormalLength::Unnormalised);
    QCOMPARE(results[0].normalLength, NormalLength::Unnormalised);
    config.normalLength = NormalLength::Unit;
    results = runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine());
    QCOMPARE(log.lastLength, NormalLength::Unit);
    QCOMPARE(results[0].normalLength, NormalLength::Unit);
}

void TestBenchmarkRunner::bandwidthForAThreadCount() {
    BenchMachine machine = fakeMachine();
    QCOMPARE(machine.copyBytesPerSecondFor(1), 1.0e10);  // copyBytesPerSecond alone
    QCOMPARE(machine.copyBytesPerSecondFor(2), 0.0);
    machine.copyBandwidths = {{1, 2.0e10}, {2, 3.0e10}, {4, 5.0e10}};
    QCOMPARE(machine.copyBytesPerSecondFor(1), 2.0e10);  // the measured entry wins
    QCOMPARE(machine.copyBytesPerSecondFor(2), 3.0e10);
    QCOMPARE(machine.copyBytesPerSecondFor(4), 5.0e10);
    QCOMPARE(machine.copyBytesPerSecondFor(3), 0.0);  // not measured: no bound
}

void TestBenchmarkRunner::boundUsesTheResultsThreadCount() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake", log);
    BenchMachine machine = fakeMachine();
    machine.copyBandwidths = {{1, 1.0e10}, {2, 1.6e10}};
    BenchConfig config = smallConfig({"fake"});
    for (const int threads : {1, 2, 3}) {
        config.threads = threads;
        const std::vector<BenchResult> results =
            runBenchmark(config, fixtures::loadArm(), nullptr, registry, machine);
        QCOMPARE(results.size(), size_t(1));
        const BenchResult& r = results[0];
        QCOMPARE(r.threads, threads);
        const double bandwidth = threads == 1 ? 1.0e10 : threads == 2 ? 1.6e10 : 0.0;
        QCOMPARE(r.copyBytesPerSecond, bandwidth);
        QCOMPARE(r.boundVerticesPerSecond, bandwidth / 100.0);  // the fake's 100 bytes with normals
        if (bandwidth > 0)
            QVERIFY(qFuzzyCompare(r.ratioToBound, r.verticesPerSecond / r.boundVerticesPerSecond));
        else
            QCOMPARE(r.ratioToBound, 0.0);
    }
}

void TestBenchmarkRunner::missingBaselineLeavesRatiosZero() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake", log);
    const BenchConfig config = smallConfig({"fake"});
    QVERIFY(config.includeBaseline);
    const std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine());
    QCOMPARE(results.size(), size_t(1));
    QCOMPARE(results[0].backend, std::string("fake"));
    QVERIFY(results[0].error.empty());
    QCOMPARE(results[0].ratioToBaseline, 0.0);
}

void TestBenchmarkRunner::failingCasesAreRecordedOthersRun() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "fake", log);
    addFake(registry, "fake-no-prepare", log, FakeBackend::Fail::Prepare);
    addFake(registry, "fake-no-deform", log, FakeBackend::Fail::Deform);
    int progressCalls = 0;
    BenchCallbacks callbacks;
    callbacks.progress = [&](int, int total, const BenchResult&) {
        ++progressCalls;
        QCOMPARE(total, 4);
    };
    const BenchConfig config =
        smallConfig({"no-such-backend", "fake-no-prepare", "fake-no-deform", "fake"});
    const std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine(), callbacks);
    QCOMPARE(results.size(), size_t(4));
    QCOMPARE(progressCalls, 4);
    QCOMPARE(results[0].error, std::string("unknown backend 'no-such-backend'"));
    QVERIFY2(results[1].error.find("prepare() failed") != std::string::npos,
             results[1].error.c_str());
    QVERIFY2(results[1].error.find("fake refuses") != std::string::npos, results[1].error.c_str());
    QCOMPARE(results[2].error, std::string("deformInPlace() failed"));
    QVERIFY(results[3].error.empty());
    QVERIFY(results[3].verticesPerSecond > 0);
    QCOMPARE(log.deformCalls, 4 + 2 * 3);
}

void TestBenchmarkRunner::cancelStopsBetweenFrames() {
    FakeLog log;
    BackendRegistry registry;
    addFake(registry, "a", log);
    addFake(registry, "b", log);
    // A case polls once per frame: 4 warm-up + 2 x 3 = 10. Cancel in the second case.
    int polls = 0;
    int progressCalls = 0;
    BenchCallbacks callbacks;
    callbacks.cancelled = [&] { return ++polls > 15; };
    callbacks.progress = [&](int, int, const BenchResult&) { ++progressCalls; };
    BenchConfig config = smallConfig({"a", "b"});
    config.vertexCounts = {0, 0};
    const std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine(), callbacks);
    QCOMPARE(results.size(), size_t(1));
    QCOMPARE(results[0].backend, std::string("a"));
    QCOMPARE(progressCalls, 1);
    QCOMPARE(log.deformCalls, 10 + 4);  // the second case stopped before its fifth frame
}

void TestBenchmarkRunner::realCpuBackendsRun() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    BenchConfig config = smallConfig({"cpu-rigid", "cpu-lbs-seed"});
    config.vertexCounts = {300};
    const std::vector<BenchResult> results =
        runBenchmark(config, fixtures::loadArm(), nullptr, registry, fakeMachine());
    QVERIFY(results.size() >= 2);  // plus the baseline where it is registered
    for (const BenchResult& r : results) {
        QVERIFY2(r.error.empty(), r.error.c_str());
        QCOMPARE(r.vertices, size_t(300));
        QVERIFY(r.verticesPerSecond > 0);
        QVERIFY(!r.simdTarget.empty());
        QVERIFY(r.boundVerticesPerSecond > 0);
    }
}

void TestBenchmarkRunner::csvHasHeaderAndOneRowPerResult() {
    BenchResult ok;
    ok.backend = "cpu-lbs-seed";
    ok.simdTarget = "scalar";
    ok.vertices = 1000;
    ok.msPerFrame = 0.5;
    ok.verticesPerSecond = 2.0e6;
    ok.threads = 2;
    ok.copyBytesPerSecond = 1.5e10;
    BenchResult failed;
    failed.backend = "gpu-x";
    failed.device = SkinningDevice::Gpu;
    failed.error = "prepare() failed: no context, sorry";
    failed.normalLength = NormalLength::Unit;
    BenchMachine machine = fakeMachine();
    machine.copyBandwidths = {{1, 1.0e10}, {2, 1.5e10}};
    machine.simdTarget = "AVX2";
    machine.simdForced = true;
    machine.loadAverageStart = "0.50 0.40 0.30";
    machine.loadAverageEnd = "1.00 0.60 0.35";
    const QString csv = QString::fromStdString(benchResultsToCsv(machine, {ok, failed}));
    QVERIFY(csv.endsWith('\n'));
    const QStringList lines = csv.trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    const QStringList header = csvFields(lines[0]);
    QCOMPARE(header.first(), QString("backend"));
    for (const char* column :
         {"simd_target", "vertices", "threads", "ms_per_frame_median", "ms_per_frame_min",
          "ms_per_frame_max", "vertices_per_second", "ratio_to_baseline", "ratio_to_bound", "error",
          "cpu_model", "copy_bytes_per_second"})
        QVERIFY2(header.contains(column), column);
    for (const char* column : {"normal_length", "copy_bandwidths", "simd_in_force",
                               "load_average_start", "load_average_end"})
        QVERIFY2(header.contains(column), column);
    const QStringList row1 = csvFields(lines[1]), row2 = csvFields(lines[2]);
    QCOMPARE(row1.size(), header.size());
    QCOMPARE(row2.size(), header.size());
    QCOMPARE(row1[header.indexOf("vertices")], QString("1000"));
    QCOMPARE(row1[header.indexOf("ms_per_frame_median")].toDouble(), 0.5);
    QCOMPARE(row1[header.indexOf("vertices_per_second")].toDouble(), 2.0e6);
    QCOMPARE(row1[header.indexOf("cpu_model")], QString("Test CPU, 2 cores \"fast\""));
    QCOMPARE(row1[header.indexOf("normal_length")], QString("unnormalised"));
    QCOMPARE(row2[header.indexOf("normal_length")], QString("unit"));
    QCOMPARE(row1[header.indexOf("copy_bytes_per_second")].toDouble(), 1.5e10);  // the row's own
    QCOMPARE(row1[header.indexOf("copy_bandwidths")], QString("1=1e+10;2=1.5e+10"));
    QCOMPARE(row1[header.indexOf("simd_in_force")], QString("AVX2 (forced)"));
    QCOMPARE(row1[header.indexOf("load_average_start")], QString("0.50 0.40 0.30"));
    QCOMPARE(row1[header.indexOf("load_average_end")], QString("1.00 0.60 0.35"));
    QCOMPARE(row2[header.indexOf("device")], QString("gpu"));
    QCOMPARE(row2[header.indexOf("error")], QString("prepare() failed: no context, sorry"));
}

void TestBenchmarkRunner::describeMachineFillsEveryField() {
    const BenchMachine machine = describeMachine();
    QVERIFY(!machine.cpuModel.empty());
    QVERIFY(machine.hardwareThreads >= 1);
    QVERIFY(machine.copyBytesPerSecond > 0);
    QVERIFY(!machine.simdTarget.empty());
    QVERIFY(!machine.loadAverageStart.empty());
    QVERIFY(machine.loadAverageEnd.empty());  // the caller's, after its run
    // By default 1 and 2 threads, the 1-thread figure also as copyBytesPerSecond.
    QCOMPARE(machine.copyBandwidths.size(), size_t(2));
    QCOMPARE(machine.copyBandwidths[0].threads, 1);
    QCOMPARE(machine.copyBandwidths[1].threads, 2);
    QCOMPARE(machine.copyBandwidths[0].bytesPerSecond, machine.copyBytesPerSecond);
    QVERIFY(machine.copyBandwidths[1].bytesPerSecond > 0);
}

void TestBenchmarkRunner::describeMachineMeasuresEachThreadCountOnce() {
    const BenchMachine none = describeMachine(false);
    QVERIFY(none.copyBandwidths.empty());
    QCOMPARE(none.copyBytesPerSecond, 0.0);
    // 0 is every hardware thread; 1 is always there; each count once, ascending.
    const BenchMachine machine = describeMachine(true, {3, 0, 3});
    std::vector<int> expected{1, 3, none.hardwareThreads};
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    std::vector<int> measured;
    for (const CopyBandwidth& b : machine.copyBandwidths) {
        measured.push_back(b.threads);
        QVERIFY(b.bytesPerSecond > 0);
    }
    QCOMPARE(measured, expected);
    QVERIFY(measureCopyBandwidth(2) > 0);
}

void TestBenchmarkRunner::describeMachineNamesTheSimdTarget() {
    const std::vector<std::string> names = simd::supportedKernelTargetNames();
    BenchMachine machine = describeMachine(false);
    QCOMPARE(machine.simdTarget, names.front());
    QVERIFY(!machine.simdForced);
    QVERIFY(simd::forceKernelTarget(names.back(), nullptr));
    machine = describeMachine(false);
    simd::resetKernelTarget();
    QCOMPARE(machine.simdTarget, names.back());
    QVERIFY(machine.simdForced);
}

void TestBenchmarkRunner::loadAverageIsThreeNumbers() {
    // /proc/loadavg: "0.52 0.58 0.59 1/123 4567"; the first three fields only.
    const QString load = QString::fromStdString(readLoadAverage());
    QVERIFY2(QRegularExpression("^\\d+\\.\\d+ \\d+\\.\\d+ \\d+\\.\\d+$").match(load).hasMatch(),
             qPrintable(load));
}

void TestBenchmarkRunner::laterThreadPassesRunOnlyThreadedBackends() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    BenchConfig base;
    // The SIMD kernels split over threads; the scalar loops and rigid skinning do not.
    base.backends = {"cpu-lbs-seed-scalar", "cpu-lbs-palette", "cpu-lbs-glm-scalar",
                     "cpu-lbs-seed"};
    base.frames = 3;

    const std::vector<BenchConfig> passes = benchPasses(base, {1, 2, 0}, registry);
    QCOMPARE(passes.size(), size_t(3));
    QCOMPARE(passes[0].threads, 1);
    QCOMPARE(passes[0].backends, base.backends);
    QCOMPARE(passes[0].frames, 3);
    for (size_t i = 1; i < passes.size(); ++i)
        QCOMPARE(passes[i].backends, (std::vector<std::string>{"cpu-lbs-palette", "cpu-lbs-seed"}));
    QCOMPARE(passes[1].threads, 2);
    QCOMPARE(passes[2].threads, 0);

    // Nothing multi-threaded: only the first pass remains.
    base.backends = {"cpu-lbs-seed-scalar", "cpu-rigid"};
    const std::vector<BenchConfig> single = benchPasses(base, {2, 1}, registry);
    QCOMPARE(single.size(), size_t(1));
    QCOMPARE(single[0].threads, 2);
    QVERIFY(benchPasses(base, {}, registry).empty());
}

QTEST_APPLESS_MAIN(TestBenchmarkRunner)
#include "tst_benchmark_runner.moc"
