// importSceneIsolated(): the import in skinspect-import-worker gives exactly what the
// in-process import gives (scene, report, diagnostics); a file that exhausts Assimp's
// memory, a worker that crashes, hangs or writes garbage, and a cancel all end in one clean
// error; a missing worker falls back to the in-process import with a warning.
#include <QtTest>

#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "import/import_scene.h"
#include "import/isolated_import.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// `::import`: clang-format 14 takes a line that starts with `import` for a C++20 import.
::import::WorkerOptions workerOptions() {
    import::WorkerOptions w;
    w.worker = SKIN_IMPORT_WORKER;
    return w;
}

void compareSkeletons(const core::Skeleton& a, const core::Skeleton& b) {
    QCOMPARE(a.jointCount(), b.jointCount());
    for (int j = 0; j < a.jointCount(); ++j) {
        QCOMPARE(a.name(j), b.name(j));
        QCOMPARE(a.parent(j), b.parent(j));
    }
}

// Bit-for-bit equality: the archive carries floats as they are.
void compareScenes(const import::ImportedScene& a, const import::ImportedScene& b) {
    QCOMPARE(a.character.has_value(), b.character.has_value());
    if (a.character) {
        const core::Character& x = *a.character;
        const core::Character& y = *b.character;
        QCOMPARE(x.name, y.name);
        compareSkeletons(x.skeleton, y.skeleton);
        QVERIFY(x.bindPose == y.bindPose);
        QVERIFY(y.bindPoseSource == core::BindPoseSource::Imported);
        QCOMPARE(x.mesh.influencesPerVertex(), y.mesh.influencesPerVertex());
        QVERIFY(std::ranges::equal(x.mesh.positions(), y.mesh.positions()));
        QVERIFY(std::ranges::equal(x.mesh.uvs(), y.mesh.uvs()));
        QVERIFY(std::ranges::equal(x.mesh.influences(), y.mesh.influences()));
        QVERIFY(std::ranges::equal(x.mesh.faceSizes(), y.mesh.faceSizes()));
        QVERIFY(std::ranges::equal(x.mesh.faceIndices(), y.mesh.faceIndices()));
    }
    compareSkeletons(a.animationSkeleton, b.animationSkeleton);
    QVERIFY(a.animationRestPose == b.animationRestPose);
    QCOMPARE(a.clips.size(), b.clips.size());
    for (size_t i = 0; i < a.clips.size(); ++i) {
        QCOMPARE(a.clips[i].name(), b.clips[i].name());
        QCOMPARE(a.clips[i].keyRate(), b.clips[i].keyRate());
        QCOMPARE(a.clips[i].frameCount(), b.clips[i].frameCount());
        for (int k = 0; k < a.clips[i].frameCount(); ++k)
            QVERIFY(a.clips[i].key(k) == b.clips[i].key(k));
        // The channels themselves: times, values, interpolation and rest transforms.
        const core::RawClip x = a.clips[i].toRawClip(), y = b.clips[i].toRawClip();
        QCOMPARE(x.duration, y.duration);
        QCOMPARE(x.ticksPerSecond, y.ticksPerSecond);
        QCOMPARE(x.jointNodes, y.jointNodes);
        QCOMPARE(x.nodes.size(), y.nodes.size());
        for (size_t n = 0; n < x.nodes.size(); ++n) {
            QCOMPARE(x.nodes[n].name, y.nodes[n].name);
            QCOMPARE(x.nodes[n].parent, y.nodes[n].parent);
            QVERIFY(x.nodes[n].rest == y.nodes[n].rest);
            QVERIFY(x.nodes[n].translation == y.nodes[n].translation &&
                    x.nodes[n].rotation == y.nodes[n].rotation &&
                    x.nodes[n].scale == y.nodes[n].scale);
        }
    }
    QCOMPARE(a.texture.has_value(), b.texture.has_value());
    QCOMPARE(import::formatImportReport(a.report), import::formatImportReport(b.report));
}

// A shell script standing in for the worker.
QString fakeWorker(const QTemporaryDir& dir, const QByteArray& body) {
    const QString path = dir.filePath("worker.sh");
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return {};
    f.write("#!/bin/sh\n" + body + "\n");
    f.close();
    f.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    return path;
}

// True when this process has no child left (every worker was reaped).
bool noChildren() {
    int status = 0;
    return waitpid(-1, &status, WNOHANG) < 0 && errno == ECHILD;
}

}  // namespace

class TestIsolatedImport : public QObject {
    Q_OBJECT

private slots:
    void sameAsInProcess_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("maxInfluences");
        QTest::newRow("x") << "X/Testwuson.X" << 4;
        QTest::newRow("fbx-16") << "FBX/animation_with_skeleton.fbx" << 16;
        QTest::newRow("gltf") << "glTF2/simple_skin/simple_skin.gltf" << 4;
        QTest::newRow("collada") << "Collada/box_nested_animation.dae" << 4;
        QTest::newRow("bvh") << "BVH/01_01.bvh" << 4;
        QTest::newRow("mdl") << "MDL/MDL (HL1)/man.mdl" << 4;
        QTest::newRow("static") << "FBX/box.fbx" << 4;
        QTest::newRow("error-iqm") << "IQM/mrfixit.iqm" << 4;
        QTest::newRow("error-invalid") << "invalid/malformed.obj" << 4;
    }
    void sameAsInProcess() {
        QFETCH(QString, file);
        QFETCH(int, maxInfluences);
        const std::string path = modelPath(file).toStdString();
        import::ImportOptions options;
        options.maxInfluences = maxInfluences;
        core::Report direct, isolated;
        const auto a = import::importScene(path, options, direct);
        std::vector<float> progress;
        options.progress = [&](float f) {
            progress.push_back(f);
            return true;
        };
        const auto b = import::importSceneIsolated(path, options, isolated, workerOptions());
        QCOMPARE(QString::fromStdString(isolated.text()), QString::fromStdString(direct.text()));
        QCOMPARE(a.has_value(), b.has_value());
        if (a) compareScenes(*a, *b);
        if (a) {  // progress crossed the pipe, in order, up to the end
            QVERIFY(!progress.empty());
            QVERIFY(std::ranges::is_sorted(progress));
            QCOMPARE(progress.back(), 1.0f);
        }
        QVERIFY(noChildren());
    }

    // invalid/OutOfMemory.off makes Assimp 5.2.5 ask for ~16 GB: the worker hits its
    // address-space limit and the caller gets one error naming the file.
    void outOfMemoryIsAnError() {
        core::Report report;
        const auto t0 = std::chrono::steady_clock::now();
        const auto scene = import::importSceneIsolated(
            modelPath("invalid/OutOfMemory.off").toStdString(), {}, report, workerOptions());
        qInfo("OutOfMemory.off: %.3f s: %s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              report.text().c_str());
        QVERIFY(!scene);
        QCOMPARE(report.items().size(), size_t(1));
        const core::Diagnostic& d = report.items().front();
        QVERIFY(d.severity == core::Severity::Error);
        QCOMPARE(d.file, std::string("OutOfMemory.off"));
        QVERIFY2(d.message.rfind("the importer ran out of memory (limit ", 0) == 0,
                 d.message.c_str());
        QVERIFY(d.message.find(" GiB) reading OutOfMemory.off") != std::string::npos);
        QVERIFY(noChildren());
    }

    void smallMemoryLimit() {
        import::WorkerOptions w = workerOptions();
        w.memoryLimit = 1ull << 30;
        core::Report report;
        QVERIFY(!import::importSceneIsolated(modelPath("invalid/OutOfMemory.off").toStdString(), {},
                                             report, w));
        QVERIFY2(
            report.firstError().find("ran out of memory (limit 1 GiB) reading OutOfMemory.off") !=
                std::string::npos,
            report.text().c_str());
    }

    void defaultLimit() {
        QVERIFY(import::defaultMemoryLimit() <= (8ull << 30));
        QVERIFY(import::defaultMemoryLimit() >= (256ull << 20));
    }

    // A cancel kills the worker inside Assimp's parse of a large file (which in-process
    // cancellation cannot interrupt) and reaps it.
    void cancelKillsTheWorker() {
        QTemporaryDir dir;
        const QString path = dir.filePath("long.bvh");
        {
            QFile in(modelPath("BVH/01_01.bvh")), out(path);
            QVERIFY(in.open(QIODevice::ReadOnly) && out.open(QIODevice::WriteOnly));
            const QByteArray text = in.readAll();
            const qsizetype motion = text.indexOf("Frame Time:");
            const qsizetype firstFrame = text.indexOf('\n', motion) + 1;
            const QByteArray frames = text.mid(firstFrame);
            const int copies = 60;  // 165 120 frames: seconds of parsing
            QByteArray header = text.left(firstFrame);
            header.replace("Frames: 2752", "Frames: " + QByteArray::number(2752 * copies));
            out.write(header);
            for (int i = 0; i < copies; ++i) out.write(frames);
        }
        std::atomic<bool> cancel{false};
        import::ImportOptions options;
        options.cancel = &cancel;
        std::atomic<int> reports{0};
        options.progress = [&](float) {
            ++reports;
            return true;
        };
        std::thread canceller([&] {
            while (reports.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            cancel = true;
        });
        core::Report report;
        const auto t0 = std::chrono::steady_clock::now();
        const auto scene =
            import::importSceneIsolated(path.toStdString(), options, report, workerOptions());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        canceller.join();
        qInfo("cancelled after %.3f s", seconds);
        QVERIFY(!scene);
        QCOMPARE(report.firstError(), std::string("long.bvh: import cancelled"));
        QVERIFY(noChildren());
    }

    void crashIsAnError() {
        QTemporaryDir dir;
        const QString worker = fakeWorker(dir, "echo 'free(): invalid pointer' >&2\nkill -SEGV $$");
        import::WorkerOptions w;
        w.worker = worker.toStdString();
        core::Report report;
        QVERIFY(
            !import::importSceneIsolated(modelPath("X/Testwuson.X").toStdString(), {}, report, w));
        QCOMPARE(report.firstError(),
                 std::string("Testwuson.X: the importer crashed (signal 11, Segmentation "
                             "fault) reading Testwuson.X: free(): invalid pointer"));
    }

    void hangIsStopped() {
        QTemporaryDir dir;
        import::WorkerOptions w;
        w.worker = fakeWorker(dir, "exec sleep 60").toStdString();
        w.timeLimit = 0.3;
        core::Report report;
        QVERIFY(
            !import::importSceneIsolated(modelPath("X/Testwuson.X").toStdString(), {}, report, w));
        QCOMPARE(
            report.firstError(),
            std::string(
                "Testwuson.X: the importer took longer than 0.3 s reading Testwuson.X: stopped"));
        QVERIFY(noChildren());
    }

    void badExitAndGarbage() {
        QTemporaryDir dir;
        import::WorkerOptions w;
        w.worker = fakeWorker(dir, "exit 7").toStdString();
        core::Report report;
        QVERIFY(
            !import::importSceneIsolated(modelPath("X/Testwuson.X").toStdString(), {}, report, w));
        QCOMPARE(
            report.firstError(),
            std::string("Testwuson.X: the importer failed (exit status 7) reading Testwuson.X"));
        // Exit 0 with a truncated archive: the last argument is the archive path.
        w.worker =
            fakeWorker(dir, "for a; do out=$a; done; printf 'AKSS' > \"$out\"").toStdString();
        core::Report garbage;
        QVERIFY(
            !import::importSceneIsolated(modelPath("X/Testwuson.X").toStdString(), {}, garbage, w));
        QCOMPARE(
            garbage.firstError(),
            std::string(
                "Testwuson.X: the import worker's result is incomplete or of another version"));
    }

    void missingWorkerFallsBack() {
        import::WorkerOptions w;
        w.worker = "/nonexistent/skinspect-import-worker";
        core::Report report;
        const auto scene =
            import::importSceneIsolated(modelPath("X/Testwuson.X").toStdString(), {}, report, w);
        QVERIFY(scene && scene->character);
        QVERIFY(!report.hasErrors());
        QVERIFY(report.text().find("import worker (skinspect-import-worker) was not found") !=
                std::string::npos);
    }

    void missingFile() {
        core::Report report;
        QVERIFY(!import::importSceneIsolated("/nonexistent/a.gltf", {}, report, workerOptions()));
        QCOMPARE(report.firstError(),
                 std::string("a.gltf: cannot open '/nonexistent/a.gltf': not a readable file"));
    }

    void findsWorkerFromEnvironment() {
        qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);
        QCOMPARE(QString::fromStdString(import::findImportWorker().string()),
                 QStringLiteral(SKIN_IMPORT_WORKER));
        qunsetenv("SKINSPECT_IMPORT_WORKER");
    }
};

QTEST_GUILESS_MAIN(TestIsolatedImport)
#include "tst_isolated_import.moc"
