// exportGltf(): a character and its clips written to glTF 2.0 through Assimp's exporter
// and read back with importScene() give the same joints, weights, bind pose and deformed
// vertices at clip times (within 1e-5 of the model size).
#include <QtTest>

#include <map>

#include <sys/resource.h>

#include "core/io/animation_io.h"
#include "core/io/atomic_file.h"
#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "import/export_gltf.h"
#include "import/import_scene.h"
#include "test_config.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// Per vertex: joint name -> weight (non-zero slots).
std::map<std::string, float> weightsOf(const core::Character& c, int v) {
    std::map<std::string, float> out;
    for (const core::Influence& in : c.mesh.influences(v))
        if (in.weight > 0.0f) out[c.skeleton.name(int(in.joint))] = in.weight;
    return out;
}

// The pose of `back`'s joints taken from `pose` of `front`'s joints, by name.
core::Pose byName(const core::Skeleton& from, const core::Pose& pose, const core::Skeleton& to) {
    core::Pose out(to.jointCount());
    for (int j = 0; j < to.jointCount(); ++j) {
        const int k = from.findJoint(to.name(j));
        out.positions[size_t(j)] = pose.positions[size_t(k)];
        out.orientations[size_t(j)] = pose.orientations[size_t(k)];
    }
    return out;
}

double maxDistance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b) {
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
    return d;
}

std::optional<import::ImportedScene> exportAndRead(const core::Character& c,
                                                   std::span<const core::Animation> clips,
                                                   const QString& out, core::Report& written) {
    if (!import::exportGltf(out.toStdString(), c, clips, written)) return std::nullopt;
    core::Report readBack;
    auto back = import::importScene(out.toStdString(), {}, readBack);
    if (!back) qWarning("%s", readBack.text().c_str());
    return back;
}

}  // namespace

class TestExportGltf : public QObject {
    Q_OBJECT

private slots:
    void roundTrip_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("extension");
        QTest::newRow("x-gltf") << "X/Testwuson.X"
                                << "gltf";
        QTest::newRow("x-glb") << "X/BCN_Epileptic.X"
                               << "glb";
        QTest::newRow("gltf") << "glTF2/simple_skin/simple_skin.gltf"
                              << "gltf";
        QTest::newRow("fbx") << "FBX/animation_with_skeleton.fbx"
                             << "glb";
        QTest::newRow("fbx-2") << "FBX/huesitos.fbx"
                               << "gltf";
        QTest::newRow("collada") << "Collada/box_nested_animation.dae"
                                 << "gltf";
        QTest::newRow("mdl") << "MDL/MDL (HL1)/man.mdl"
                             << "glb";
        QTest::newRow("static") << "FBX/box.fbx"
                                << "gltf";
    }
    void roundTrip() {
        QFETCH(QString, file);
        QFETCH(QString, extension);
        core::Report report;
        const auto source = import::importScene(modelPath(file).toStdString(), {}, report);
        QVERIFY2(source && source->character, report.text().c_str());
        const core::Character& a = *source->character;
        QTemporaryDir dir;
        const std::string out = dir.filePath("out." + extension).toStdString();
        core::Report written;
        QVERIFY2(import::exportGltf(out, a, source->clips, written), written.text().c_str());
        core::Report readBack;
        const auto back = import::importScene(out, {}, readBack);
        QVERIFY2(back && back->character, readBack.text().c_str());
        const core::Character& b = *back->character;

        QCOMPARE(b.skeleton.jointCount(), a.skeleton.jointCount());
        for (int j = 0; j < a.skeleton.jointCount(); ++j) {
            const int k = b.skeleton.findJoint(a.skeleton.name(j));
            QVERIFY2(k >= 0, a.skeleton.name(j).c_str());
            const int pa = a.skeleton.parent(j), pb = b.skeleton.parent(k);
            QCOMPARE(pb < 0 ? std::string() : b.skeleton.name(pb),
                     pa < 0 ? std::string() : a.skeleton.name(pa));
        }
        QCOMPARE(b.mesh.vertexCount(), a.mesh.vertexCount());
        QCOMPARE(b.mesh.triangleCount(), a.mesh.triangleCount());
        const double size = a.mesh.size(), tolerance = 1e-5 * size;
        double weightError = 0.0, positionError = 0.0;
        for (int v = 0; v < a.mesh.vertexCount(); ++v) {
            positionError = std::max(
                positionError, double(glm::length(a.mesh.positions()[v] - b.mesh.positions()[v])));
            const auto wa = weightsOf(a, v), wb = weightsOf(b, v);
            QCOMPARE(wb.size(), wa.size());
            for (const auto& [name, w] : wa)
                weightError = std::max(weightError, double(std::abs(wb.at(name) - w)));
        }
        QVERIFY2(positionError <= tolerance, qPrintable(QString::number(positionError)));
        QVERIFY2(weightError <= 1e-6, qPrintable(QString::number(weightError)));
        const core::Pose bind = byName(a.skeleton, a.bindPose, b.skeleton);
        for (int j = 0; j < b.skeleton.jointCount(); ++j) {
            QVERIFY(glm::length(bind.positions[size_t(j)] - b.bindPose.positions[size_t(j)]) <=
                    tolerance);
            QVERIFY(std::abs(glm::dot(bind.orientations[size_t(j)],
                                      b.bindPose.orientations[size_t(j)])) > 1 - 1e-6);
        }

        QCOMPARE(back->clips.size(), source->clips.size());
        double deformError = 0.0;
        for (size_t i = 0; i < source->clips.size(); ++i) {
            const core::Animation& ca = source->clips[i];
            const core::Animation& cb = back->clips[i];
            QCOMPARE(cb.name(), ca.name());
            // The export writes the clip's world poses on its key-rate grid.
            QCOMPARE(cb.frameCount(), int(ca.toRaw().keys.size()));
            QCOMPARE(cb.keyRate(), ca.keyRate());
            const double end = ca.duration(false);
            for (double t : {0.0, 0.37 * end, 0.5 * end, end}) {
                core::Pose pa, pb;
                core::sample(ca, t, {false}, pa);
                core::sample(cb, t, {false}, pb);
                std::vector<glm::dvec3> ya, yb;
                core::referenceSkinLbs(a.mesh, pa, ya);
                core::referenceSkinLbs(b.mesh, pb, yb);
                deformError = std::max(deformError, maxDistance(ya, yb));
            }
        }
        qInfo("%s: size %g, bind positions %.3g, weights %.3g, deformed %.3g (relative %.3g)",
              qPrintable(file), size, positionError, weightError, deformError, deformError / size);
        QVERIFY2(deformError <= tolerance, qPrintable(QString::number(deformError / size)));
    }

    // The shipped character (seed files, bind pose from its .skeleton) and its walk.
    void seedCharacter() {
        core::Report report;
        const auto c = core::loadCharacter(SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", report);
        QVERIFY2(c, report.text().c_str());
        auto walk = core::io::readAnimationFile(SKIN_SHIPPED_DATA_DIR "/anim/walk.animation",
                                                c->skeleton.jointCount(), report);
        QVERIFY2(walk, report.text().c_str());
        QTemporaryDir dir;
        core::Report written;
        const auto back =
            exportAndRead(*c, std::span(&*walk, 1), dir.filePath("body.glb"), written);
        QVERIFY(back && back->character);
        QCOMPARE(back->character->skeleton.jointCount(), c->skeleton.jointCount());
        QCOMPARE(back->character->mesh.vertexCount(), c->mesh.vertexCount());
        QCOMPARE(back->clips.size(), size_t(1));
        QCOMPARE(back->clips[0].frameCount(), walk->frameCount());
        QCOMPARE(back->clips[0].keyRate(), walk->keyRate());
        // glTF has one bind position per vertex: the seed's per-influence local positions
        // are replaced by conj(q_bind)(x - p_bind), so the error is the bind residual.
        const double size = c->mesh.size();
        const double residual = core::bindResidual(*c);
        core::Pose pa, pb;
        core::sample(*walk, 0.4, {}, pa);
        core::sample(back->clips[0], 0.4, {}, pb);
        std::vector<glm::dvec3> ya, yb;
        core::referenceSkinLbs(c->mesh, pa, ya);
        core::referenceSkinLbs(back->character->mesh, pb, yb);
        const double error = maxDistance(ya, yb);
        qInfo("seed character: size %g, bind residual %g, deformed %g", size, residual, error);
        QVERIFY(error <= 1e-5 * size + 2.0 * residual);
    }

    // More than 4 influences: the file keeps the 4 largest, renormalised (with a warning).
    void moreThanFourInfluences() {
        import::ImportOptions all;
        all.maxInfluences = core::kMaxInfluences;
        core::Report report;
        const auto source = import::importScene(
            modelPath("FBX/animation_with_skeleton.fbx").toStdString(), all, report);
        QVERIFY(source && source->character && source->character->mesh.influencesPerVertex() == 6);
        const core::Character& a = *source->character;
        QTemporaryDir dir;
        core::Report written;
        const auto back = exportAndRead(a, source->clips, dir.filePath("six.gltf"), written);
        QVERIFY(back && back->character);
        QVERIFY2(
            written.text().find("1515 vertices have more than 4 influences") != std::string::npos,
            written.text().c_str());
        for (int v = 0; v < a.mesh.vertexCount(); ++v) {
            std::vector<std::pair<float, std::string>> w;
            for (const auto& [name, weight] : weightsOf(a, v)) w.push_back({weight, name});
            std::sort(w.rbegin(), w.rend());
            if (w.size() > 4) w.resize(4);
            float sum = 0.0f;
            for (const auto& e : w) sum += e.first;
            const auto wb = weightsOf(*back->character, v);
            QCOMPARE(wb.size(), w.size());
            for (const auto& [weight, name] : w)
                QVERIFY(std::abs(wb.at(name) - weight / sum) < 1e-6f);
        }
    }

    // Clip names Assimp's exporter cannot take as they are (a joint's name, another clip's
    // name plus "_2", quotes) come back unchanged and in order.
    void clipNames() {
        core::Report report;
        const auto source =
            import::importScene(modelPath("MDL/MDL (HL1)/man.mdl").toStdString(), {}, report);
        QVERIFY(source && source->clips.size() >= 4);
        const std::vector<std::string> names = {"Spine", "wave", "wave_2", "say \"hi\"\\"};
        std::vector<core::Animation> clips;
        for (size_t i = 0; i < names.size(); ++i) {
            core::RawAnimation raw = source->clips[i].toRaw();
            raw.name = names[i];
            clips.push_back(*core::buildAnimation(std::move(raw), report));
        }
        QTemporaryDir dir;
        for (const QString& file : {QStringLiteral("names.gltf"), QStringLiteral("names.glb")}) {
            core::Report written;
            const auto back = exportAndRead(*source->character, clips, dir.filePath(file), written);
            QVERIFY2(back, written.text().c_str());
            QCOMPARE(back->clips.size(), names.size());
            for (size_t i = 0; i < names.size(); ++i) QCOMPARE(back->clips[i].name(), names[i]);
        }
    }

    void exportPaths() {
        QVERIFY(import::isGltfExportPath("a.gltf"));
        QVERIFY(import::isGltfExportPath("a.GLB"));
        QVERIFY(!import::isGltfExportPath("a.basemesh"));
    }

    void unwritablePath() {
        core::Report report;
        const auto source =
            import::importScene(modelPath("X/Testwuson.X").toStdString(), {}, report);
        core::Report written;
        QVERIFY(!import::exportGltf("/nonexistent/dir/out.gltf", *source->character, source->clips,
                                    written));
        QVERIFY2(written.firstError().rfind("out.gltf: ", 0) == 0, written.text().c_str());
        QVERIFY2(written.firstError().find("ENOENT") != std::string::npos, written.text().c_str());
    }

    // A failed export (here past the file size limit, `ulimit -f`) leaves the files that
    // were there as they were, and nothing else: Assimp writes into a staging folder, the
    // finished files are renamed over the targets.
    void failedExportKeepsTheOldFiles_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("glb") << "out.glb";
        QTest::newRow("gltf") << "out.gltf";
    }

    void failedExportKeepsTheOldFiles() {
        QFETCH(QString, name);
        core::Report report;
        const auto source =
            import::importScene(modelPath("X/Testwuson.X").toStdString(), {}, report);
        QVERIFY2(source && source->character, report.text().c_str());
        QTemporaryDir dir;
        const std::filesystem::path out = dir.filePath(name).toStdString();
        QVERIFY2(import::exportGltf(out, *source->character, source->clips, report),
                 report.text().c_str());
        auto bytes = [](const std::filesystem::path& p) {
            QFile f(QString::fromStdString(p.string()));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const QByteArray before = bytes(out);
        const QStringList filesBefore =
            QDir(dir.path())
                .entryList(QDir::Files | QDir::Hidden | QDir::Dirs | QDir::NoDotAndDotDot);
        {
            core::io::ignoreFileSizeSignal();
            rlimit old{};
            getrlimit(RLIMIT_FSIZE, &old);
            rlimit low = old;
            low.rlim_cur = 4096;
            setrlimit(RLIMIT_FSIZE, &low);
            core::Report failed;
            const bool ok = import::exportGltf(out, *source->character, source->clips, failed);
            setrlimit(RLIMIT_FSIZE, &old);
            QVERIFY(!ok);
            QVERIFY2(failed.hasErrors(), failed.text().c_str());
        }
        QCOMPARE(bytes(out), before);
        QCOMPARE(QDir(dir.path())
                     .entryList(QDir::Files | QDir::Hidden | QDir::Dirs | QDir::NoDotAndDotDot),
                 filesBefore);
    }
};

QTEST_GUILESS_MAIN(TestExportGltf)
#include "tst_export_gltf.moc"
