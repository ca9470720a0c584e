// The character's own texture: embedded compressed (a glTF data URI, written here),
// embedded texels (Half-Life MDL), an external file beside the model (glTF, SMD), and a
// missing file (a warning); through the worker process too. Expectations are read with
// Assimp directly or come from the bytes the test wrote.
#include <QtTest>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "import/import_scene.h"
#include "import/isolated_import.h"

namespace {

QString modelPath(const QString& rel) {
    return QStringLiteral(SKIN_ASSIMP_MODELS_DIR "/") + rel;
}

// A 2x1 PNG (one red, one blue texel).
QByteArray png() {
    return QByteArray::fromBase64(
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAIAAAB7QOjdAAAADUlEQVR4nGP4zwAE/wEHAAH/"
        "4iOeWQAAAABJRU5ErkJggg==");
}

// A glTF triangle skinned to one joint, with UVs and a base colour texture given as a data
// URI image.
QByteArray texturedGltf() {
    QByteArray bin;
    auto floats = [&](std::initializer_list<float> fs) {
        for (float f : fs) bin.append(reinterpret_cast<const char*>(&f), 4);
    };
    floats({0, 0, 0, 1, 0, 0, 0, 1, 0});                          // positions, 36 bytes
    floats({0, 0, 1, 0, 0, 1});                                   // uvs, 24 bytes
    bin.append(QByteArray::fromHex("000000000000000000000000"));  // joints, 12 bytes
    floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});                 // weights, 48 bytes
    floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});     // IBM, 64 bytes
    return QString(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],
 "nodes": [{"mesh": 0, "skin": 0}, {"name": "root"}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1, "JOINTS_0": 2, "WEIGHTS_0": 3},
                              "material": 0}]}],
 "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
 "textures": [{"source": 0}],
 "images": [{"uri": "data:image/png;base64,%1"}],
 "skins": [{"joints": [1], "inverseBindMatrices": 4}],
 "buffers": [{"byteLength": %2, "uri": "data:application/octet-stream;base64,%3"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                 {"buffer": 0, "byteOffset": 60, "byteLength": 12}, {"buffer": 0, "byteOffset": 72, "byteLength": 48},
                 {"buffer": 0, "byteOffset": 120, "byteLength": 64}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
               {"bufferView": 2, "componentType": 5121, "count": 3, "type": "VEC4"},
               {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4"},
               {"bufferView": 4, "componentType": 5126, "count": 1, "type": "MAT4"}]})")
        .arg(QString::fromLatin1(png().toBase64()))
        .arg(bin.size())
        .arg(QString::fromLatin1(bin.toBase64()))
        .toUtf8();
}

std::optional<import::ImportedScene> load(const QString& path, core::Report& report) {
    return import::importScene(path.toStdString(), {}, report);
}

}  // namespace

class TestImportTextures : public QObject {
    Q_OBJECT

private slots:
    void embeddedCompressed() {
        QTemporaryDir dir;
        const QString path = dir.filePath("textured.gltf");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(texturedGltf());
        f.close();
        core::Report report;
        const auto scene = load(path, report);
        QVERIFY2(scene && scene->character, report.text().c_str());
        QVERIFY(scene->texture);
        const QByteArray expected = png();
        QCOMPARE(QByteArray(reinterpret_cast<const char*>(scene->texture->encoded.data()),
                            qsizetype(scene->texture->encoded.size())),
                 expected);
        QCOMPARE(scene->texture->formatHint, std::string("png"));
        QVERIFY(scene->texture->file.empty() && scene->texture->rgba.empty());
        QCOMPARE(scene->report.texture, "embedded '" + scene->texture->reference + "' (png, " +
                                            std::to_string(expected.size()) + " bytes)");
        QCOMPARE(scene->character->mesh.uvs()[1].x, 1.0f);
        // The worker carries it byte for byte.
        core::Report isolatedReport;
        import::WorkerOptions w;
        w.worker = SKIN_IMPORT_WORKER;
        const auto isolated =
            import::importSceneIsolated(path.toStdString(), {}, isolatedReport, w);
        QVERIFY(isolated && isolated->texture);
        QVERIFY(isolated->texture->encoded == scene->texture->encoded);
        QCOMPARE(isolated->texture->reference, scene->texture->reference);
    }

    // Half-Life MDL keeps texels (aiTexture with a height): RGBA in file order; man.mdl's
    // meshes use three textures, of which the first is shown (a warning says so).
    void embeddedTexels() {
        const QString path = modelPath("MDL/MDL (HL1)/man.mdl");
        core::Report report;
        const auto scene = load(path, report);
        QVERIFY(scene && scene->texture);
        Assimp::Importer importer;
        const aiScene* ai = importer.ReadFile(path.toStdString(), 0);
        QVERIFY(ai);
        const aiTexture* t = ai->GetEmbeddedTexture(scene->texture->reference.c_str());
        QVERIFY(t && t->mHeight > 0);
        QCOMPARE(scene->texture->width, int(t->mWidth));
        QCOMPARE(scene->texture->height, int(t->mHeight));
        const std::vector<std::uint8_t>& rgba = scene->texture->rgba;
        QCOMPARE(rgba.size(), size_t(t->mWidth) * t->mHeight * 4);
        for (size_t i = 0; i < size_t(t->mWidth) * t->mHeight; ++i) {
            QCOMPARE(rgba[4 * i], t->pcData[i].r);
            QCOMPARE(rgba[4 * i + 1], t->pcData[i].g);
            QCOMPARE(rgba[4 * i + 2], t->pcData[i].b);
            QCOMPARE(rgba[4 * i + 3], t->pcData[i].a);
        }
        QVERIFY2(report.text().find("the meshes use 3 textures") != std::string::npos,
                 report.text().c_str());
        QVERIFY(scene->report.texture.find("(2 further textures not shown)") != std::string::npos);
    }

    void external_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("image");
        QTest::newRow("gltf-png") << "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf"
                                  << "glTF/CesiumMilkTruck/CesiumMilkTruck.png";
        QTest::newRow("smd-tga") << "SMD/holy_grailref.smd"
                                 << "SMD/holygrail.tga";
        // "..\LWO\LWO2\MappingModes\earthSpherical.jpg": Windows separators, relative.
        QTest::newRow("dae-backslashes") << "Collada/teapots.DAE"
                                         << "LWO/LWO2/MappingModes/earthSpherical.jpg";
    }
    void external() {
        QFETCH(QString, file);
        QFETCH(QString, image);
        core::Report report;
        const auto scene = load(modelPath(file), report);
        QVERIFY2(scene && scene->texture, report.text().c_str());
        QCOMPARE(
            QFileInfo(QString::fromStdString(scene->texture->file.string())).canonicalFilePath(),
            QFileInfo(modelPath(image)).canonicalFilePath());
        QVERIFY(scene->texture->encoded.empty() && scene->texture->rgba.empty());
        QVERIFY(scene->report.texture.find(scene->texture->file.string()) != std::string::npos);
    }

    void missing() {
        core::Report report;
        const auto scene = load(modelPath("SMD/WusonSMD.smd"), report);
        QVERIFY(scene && scene->character);
        QVERIFY(!scene->texture);
        QCOMPARE(scene->report.texture,
                 std::string("'default.bmp' not found: the checker is shown"));
        QVERIFY(report.text().find(
                    "WusonSMD.smd: warning: texture 'default.bmp' not found beside the file") !=
                std::string::npos);
        QVERIFY(
            import::formatImportReport(scene->report).find("texture: 'default.bmp' not found") !=
            std::string::npos);
    }

    void none() {
        core::Report report;
        const auto scene = load(modelPath("X/Testwuson.X"), report);
        QVERIFY(scene && !scene->texture);
        QVERIFY(scene->report.texture.empty());
    }
};

QTEST_GUILESS_MAIN(TestImportTextures)
#include "tst_import_textures.moc"
