// ImportOptions::convertToYUp: an FBX file that says Z up (written here: Assimp's FBX
// exporter on BCN_Epileptic.X, then its GlobalSettings edited) is rotated -90 degrees
// about X, exactly: positions, bind pose and clips; the deformed mesh is the rotated
// deformed mesh. Files that do not say Z up are left alone.
#include <QtTest>

#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include "core/sampling.h"
#include "core/skinning/reference_skinning.h"
#include "import/import_scene.h"
#include "import/isolated_import.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// (x, y, z) -> (x, z, -y): Z up becomes Y up.
glm::dvec3 toYUp(const glm::vec3& p) {
    return {p.x, p.z, -p.y};
}

// `model` as ASCII FBX saying Y up (as Assimp writes it) and the same file saying Z up.
bool writeFbxPair(const QString& model, const QString& yUp, const QString& zUp) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(model.toStdString(), 0);
    Assimp::Exporter exporter;
    if (!scene || exporter.Export(scene, "fbxa", yUp.toStdString()) != aiReturn_SUCCESS)
        return false;
    QFile in(yUp);
    if (!in.open(QIODevice::ReadOnly)) return false;
    QByteArray text = in.readAll();
    const QByteArray from = R"(P: "UpAxis", "int", "Integer", "", 1)",
                     to = R"(P: "UpAxis", "int", "Integer", "", 2)";
    if (!text.contains(from)) return false;
    text.replace(from, to);
    QFile out(zUp);
    return out.open(QIODevice::WriteOnly) && out.write(text) == text.size();
}

}  // namespace

class TestAxisConversion : public QObject {
    Q_OBJECT

private slots:
    void zUpFbx() {
        QTemporaryDir dir;
        const QString yFile = dir.filePath("y.fbx"), zFile = dir.filePath("z.fbx");
        QVERIFY(writeFbxPair(modelPath("X/BCN_Epileptic.X"), yFile, zFile));
        core::Report r1, r2;
        import::ImportOptions options;
        options.convertToYUp = true;
        const auto zUp = import::importScene(zFile.toStdString(), {}, r1);  // as stored
        const auto yUp = import::importScene(zFile.toStdString(), options, r2);
        QVERIFY2(zUp && yUp && zUp->character && yUp->character, (r1.text() + r2.text()).c_str());
        QCOMPARE(zUp->report.upAxis.value_or(-1), 2);
        const core::Character& a = *zUp->character;
        const core::Character& b = *yUp->character;
        const double tolerance = 1e-6 * a.mesh.size();
        for (int v = 0; v < a.mesh.vertexCount(); ++v)
            QVERIFY(glm::length(toYUp(a.mesh.positions()[v]) - glm::dvec3(b.mesh.positions()[v])) <=
                    tolerance);
        QVERIFY(std::ranges::equal(a.mesh.faceIndices(), b.mesh.faceIndices()));
        for (int k = 0; k < a.mesh.vertexCount() * a.mesh.influencesPerVertex(); ++k)
            QCOMPARE(b.mesh.influences()[k], a.mesh.influences()[k]);  // joint frames: unchanged
        QCOMPARE(yUp->clips.size(), zUp->clips.size());
        for (size_t c = 0; c < zUp->clips.size(); ++c) {
            // The last key and a time between keys: the rotated root channels give the
            // rotated motion everywhere, not only at keys.
            const core::Animation& clip = zUp->clips[c];
            for (const double t : {clip.duration(false), 0.37 * clip.duration(false)}) {
                core::Pose pa, pb;
                core::sample(clip, t, {false}, pa);
                core::sample(yUp->clips[c], t, {false}, pb);
                std::vector<glm::dvec3> ya, yb;
                core::referenceSkinLbs(a.mesh, pa, ya);
                core::referenceSkinLbs(b.mesh, pb, yb);
                for (size_t v = 0; v < ya.size(); ++v)
                    QVERIFY(glm::length(toYUp(glm::vec3(ya[v])) - yb[v]) <= tolerance);
            }
        }
        QCOMPARE(yUp->report.axisNote,
                 std::string("the file says Z+ up: rotated to Y up (-90 degrees about X)"));
        QVERIFY(zUp->report.axisNote.find("no conversion") != std::string::npos);
        // The same file saying Y up is not turned.
        core::Report r3;
        const auto stated = import::importScene(yFile.toStdString(), options, r3);
        QVERIFY(stated &&
                std::ranges::equal(stated->character->mesh.positions(), a.mesh.positions()));
    }

    void yUpFilesUnchanged_data() {
        QTest::addColumn<QString>("file");
        QTest::newRow("x") << "X/Testwuson.X";
        QTest::newRow("fbx-y-up") << "FBX/huesitos.fbx";
        QTest::newRow("collada-assimp-rotated") << "Collada/box_nested_animation.dae";
        QTest::newRow("mdl") << "MDL/MDL (HL1)/man.mdl";
    }
    void yUpFilesUnchanged() {
        QFETCH(QString, file);
        core::Report r1, r2;
        import::ImportOptions options;
        options.convertToYUp = true;
        const auto a = import::importScene(modelPath(file).toStdString(), {}, r1);
        const auto b = import::importScene(modelPath(file).toStdString(), options, r2);
        QVERIFY(a && b);
        QVERIFY(std::ranges::equal(a->character->mesh.positions(), b->character->mesh.positions()));
        QVERIFY(a->character->bindPose == b->character->bindPose);
        QCOMPARE(b->report.axisNote, a->report.axisNote);
    }

    // The option crosses to the worker process.
    void throughTheWorker() {
        QTemporaryDir dir;
        const QString yFile = dir.filePath("y.fbx"), zFile = dir.filePath("z.fbx");
        QVERIFY(writeFbxPair(modelPath("X/BCN_Epileptic.X"), yFile, zFile));
        import::ImportOptions options;
        options.convertToYUp = true;
        import::WorkerOptions w;
        w.worker = SKIN_IMPORT_WORKER;
        core::Report r1, r2;
        const auto direct = import::importScene(zFile.toStdString(), options, r1);
        const auto isolated = import::importSceneIsolated(zFile.toStdString(), options, r2, w);
        QVERIFY(direct && isolated);
        QVERIFY(std::ranges::equal(direct->character->mesh.positions(),
                                   isolated->character->mesh.positions()));
        QCOMPARE(isolated->report.axisNote, direct->report.axisNote);
    }
};

QTEST_GUILESS_MAIN(TestAxisConversion)
#include "tst_axis_conversion.moc"
