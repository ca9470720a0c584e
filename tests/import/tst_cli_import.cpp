// skinspect-cli on imported files, end to end: a hostile file is one clean error (the
// import runs in skinspect-import-worker), and `convert` writes glTF 2.0 that re-imports
// with the character and its clips.
#include <QProcess>
#include <QtTest>

#include "import/import_scene.h"
#include "scaled_gltf.h"
#include "test_config.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

struct Result {
    int exitCode = -1;
    QString out, err;
};

Result runCli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(SKIN_CLI_PATH), args);
    Result r;
    if (!p.waitForFinished(120000)) return r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

}  // namespace

class TestCliImport : public QObject {
    Q_OBJECT

private slots:
    void outOfMemoryIsAnError() {
        for (const QString& command : {QStringLiteral("check"), QStringLiteral("info")}) {
            const Result r = runCli({command, modelPath("invalid/OutOfMemory.off")});
            QCOMPARE(r.exitCode, 2);
            const QString text = r.out + r.err;  // check reports on stdout, info on stderr
            QVERIFY2(text.contains("OutOfMemory.off: the importer ran out of memory (limit ") &&
                         text.contains(" GiB) reading OutOfMemory.off"),
                     qPrintable(text));
        }
        const Result skin =
            runCli({"skin", "--mesh", modelPath("invalid/OutOfMemory.off"), "--out", "x.obj"});
        QCOMPARE(skin.exitCode, 2);
        QVERIFY2(skin.err.contains("ran out of memory"), qPrintable(skin.err));
    }

    // A skin joint that no scene holds (bone 'loose' names no node of Assimp's hierarchy):
    // `check` prints the import's warning naming it and exits 1 (warnings only).
    void checkNamesAJointOutsideTheSkeleton() {
        QJsonObject gltf = QJsonDocument::fromJson(scaled_gltf::scaledTriangleGltf()).object();
        QJsonArray nodes = gltf["nodes"].toArray();
        nodes.append(QJsonObject{{"name", "loose"}});
        gltf["nodes"] = nodes;
        QJsonArray skins = gltf["skins"].toArray();
        QJsonObject skin = skins[0].toObject();
        skin["joints"] = QJsonArray{2};
        skins[0] = skin;
        gltf["skins"] = skins;
        QJsonArray meshes = gltf["meshes"].toArray();
        QJsonObject mesh = meshes[0].toObject();
        mesh["name"] = "tri";
        meshes[0] = mesh;
        gltf["meshes"] = meshes;
        gltf.remove("animations");
        QTemporaryDir dir;
        const QString path = dir.filePath("loose.gltf");
        QVERIFY(scaled_gltf::writeFile(path, QJsonDocument(gltf).toJson()));
        const Result r = runCli({"check", path});
        QVERIFY2(r.out.contains(
                     "loose.gltf: warning: 1 bones name no node; first: joint 'loose' of mesh "
                     "'tri': kept as roots that stay in the bind pose"),
                 qPrintable(r.out + r.err));
        QCOMPARE(r.exitCode, 1);
    }

    void convertToGltf_data() {
        QTest::addColumn<QString>("extension");
        QTest::newRow("gltf") << "gltf";
        QTest::newRow("glb") << "glb";
    }
    void convertToGltf() {
        QFETCH(QString, extension);
        QTemporaryDir dir;
        const QString out = dir.filePath("wuson." + extension);
        const Result r = runCli({"convert", modelPath("X/Testwuson.X"), out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("wrote " + out + " (37 joints, 3205 vertices, 3 clips)"),
                 qPrintable(r.out));
        QVERIFY(QFileInfo::exists(out));
        if (extension == "gltf") QVERIFY(QFileInfo::exists(dir.filePath("wuson.bin")));
        core::Report report;
        const auto back = import::importScene(out.toStdString(), {}, report);
        QVERIFY2(back && back->character, report.text().c_str());
        QCOMPARE(back->character->skeleton.jointCount(), 37);
        QCOMPARE(back->clips.size(), size_t(3));
        QCOMPARE(back->clips[1].name(), std::string("Wuson_Walk"));
    }

    // A seed character with seed animations added.
    void convertSeedWithAnimations() {
        QTemporaryDir dir;
        const QString out = dir.filePath("body.glb");
        const Result r = runCli({"convert", SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh",
                                 SKIN_SHIPPED_DATA_DIR "/anim/walk.animation",
                                 SKIN_SHIPPED_DATA_DIR "/anim/run.animation", out});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        core::Report report;
        const auto back = import::importScene(out.toStdString(), {}, report);
        QVERIFY2(back && back->character, report.text().c_str());
        QCOMPARE(back->clips.size(), size_t(2));
        QCOMPARE(back->clips[0].name(), std::string("walk"));
        QCOMPARE(back->clips[1].name(), std::string("run"));
    }

    void convertErrors() {
        const Result bvh = runCli({"convert", SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh",
                                   modelPath("BVH/01_01.bvh"), "x.gltf"});
        QCOMPARE(bvh.exitCode, 2);
        QVERIFY2(bvh.err.contains("only seed .animation files can be added"), qPrintable(bvh.err));
        const Result anim =
            runCli({"convert", SKIN_SHIPPED_DATA_DIR "/anim/walk.animation", "x.gltf"});
        QCOMPARE(anim.exitCode, 2);
        QVERIFY2(anim.err.contains("is not a character"), qPrintable(anim.err));
    }
};

QTEST_GUILESS_MAIN(TestCliImport)
#include "tst_cli_import.moc"
