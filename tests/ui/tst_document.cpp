// ui::Document without a display and without an editor: asynchronous loading that is all
// or nothing (a failed request changes nothing), clips added and replaced by file, a newer
// request winning over an older one, reload, the texture beside the mesh, and imports.

#include <QSignalSpy>
#include <QtTest>

#include "test_config.h"
#include "ui/document.h"
#include "ui/document_files.h"

class TestDocument : public QObject {
    Q_OBJECT
private slots:
    // Validity: a fresh document.
    void emptyDocument();
    // Loading.
    void openCharacterAsync();
    void badMeshKeepsEverything_data();
    void badMeshKeepsEverything();
    void mismatchedAnimationKeepsClips();
    void animationWithoutCharacterFails();
    void openAnimationsAddsAndReplaces();
    void newerRequestWins();
    void reloadReadsAgain();
    void textureBesideMesh();
#if SKIN_HAVE_IMPORT
    // Imported files (skinspect_import).
    void brokenImportKeepsCharacter_data();
    void brokenImportKeepsCharacter();
    void cancelledImportKeepsCharacter();
    void motionAppliedByJointName();
    void hostileImportIsAnError();
    void importedTexture();
#endif
};

void TestDocument::emptyDocument() {
    ui::Document document;
    QVERIFY(!document.hasCharacter());
    QVERIFY(document.clips().empty());
    QVERIFY(!document.animation(0));
    QVERIFY(!document.isLoading());
    QVERIFY(document.texture().isNull());
    QCOMPARE(document.loadProgress(), -1.0);
    QSignalSpy started(&document, &ui::Document::loadStarted);
    document.reload();  // nothing to read again
    QCOMPARE(started.count(), 0);
}

void TestDocument::openCharacterAsync() {
    ui::Document document;
    QStringList order;  // the content changes before the request is said to have succeeded
    connect(&document, &ui::Document::characterChanged, this, [&] { order << "character"; });
    connect(&document, &ui::Document::loadSucceeded, this, [&] { order << "succeeded"; });
    QSignalSpy loading(&document, &ui::Document::loadingChanged);
    document.openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    QVERIFY(document.isLoading());
    QVERIFY(!document.hasCharacter());  // nothing changes until the worker is done
    QVERIFY(document.waitForIdle());
    QCOMPARE(loading.count(), 2);
    QCOMPARE(order, QStringList({"character", "succeeded"}));
    QCOMPARE(document.character()->skeleton.jointCount(), 3);
    QCOMPARE(int(document.clips().size()), 1);
    QCOMPARE(document.animation(0), document.clips().front().animation.get());
    QCOMPARE(document.animation(0)->jointCount(), 3);
    QVERIFY(!document.animation(1));
    QVERIFY(document.characterPath().endsWith(QStringLiteral("arm.basemesh")));
    QVERIFY(QFileInfo(document.characterPath()).isAbsolute());
    QVERIFY(document.clips().front().path.endsWith(QStringLiteral("arm_bend.animation")));
}

void TestDocument::badMeshKeepsEverything_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");  // part of the reader's message
    QTest::newRow("face-index") << "bad/face_index_out_of_range.basemesh"
                                << "face_index_out_of_range.basemesh:";
    QTest::newRow("not-a-number") << "bad/not_a_number.basemesh"
                                  << "not_a_number.basemesh:";
    QTest::newRow("wrong-magic") << "bad/wrong_magic.basemesh"
                                 << "wrong_magic.basemesh:1";
    QTest::newRow("missing") << "no_such_file.basemesh"
                             << "no_such_file.basemesh";
}

void TestDocument::badMeshKeepsEverything() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    ui::Document document;
    QVERIFY(openArm(document));
    const auto before = document.character();
    const auto clipBefore = document.clips().front().animation;
    const QString pathBefore = document.characterPath();
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    QSignalSpy changed(&document, &ui::Document::characterChanged);
    QSignalSpy clips(&document, &ui::Document::clipsChanged);
    document.openCharacter(data(file.toUtf8().constData()), {data("arm_bend.animation")});
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.front().at(0).toString().endsWith(file.section('/', -1)));
    QVERIFY2(failed.front().at(1).toString().contains(expected),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(clips.count(), 0);
    QCOMPARE(document.character(), before);
    QCOMPARE(document.clips().front().animation, clipBefore);
    QCOMPARE(document.characterPath(), pathBefore);
}

void TestDocument::mismatchedAnimationKeepsClips() {
    ui::Document document;
    QVERIFY(openArm(document));
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    QSignalSpy clips(&document, &ui::Document::clipsChanged);
    // A good clip and a 60-joint one in one request: all or nothing.
    document.openAnimations(
        {data("good/two_frames.animation"), data("bad/sixty_joints.animation")});
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.front().at(0).toString().endsWith(QStringLiteral("sixty_joints.animation")));
    QVERIFY2(failed.front().at(1).toString().contains(QStringLiteral("60")),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(clips.count(), 0);
    QCOMPARE(int(document.clips().size()), 1);
}

void TestDocument::animationWithoutCharacterFails() {
    ui::Document document;
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    document.openAnimations({data("arm_bend.animation")});
    QCOMPARE(failed.count(), 1);
    QVERIFY(!document.isLoading());
}

void TestDocument::openAnimationsAddsAndReplaces() {
    ui::Document document;
    QVERIFY(openArm(document));
    QSignalSpy clips(&document, &ui::Document::clipsChanged);
    QSignalSpy character(&document, &ui::Document::characterChanged);
    document.openAnimations({data("good/two_frames.animation")});
    QVERIFY(document.waitForIdle());
    QCOMPARE(int(document.clips().size()), 2);
    QCOMPARE(clips.count(), 1);
    QCOMPARE(clips.back().at(0).toInt(), 1);  // the new clip went last
    const auto bend = document.clips().front().animation;
    document.openAnimations({data("arm_bend.animation")});  // already loaded: replaced in place
    QVERIFY(document.waitForIdle());
    QCOMPARE(int(document.clips().size()), 2);
    QCOMPARE(clips.count(), 2);
    QCOMPARE(clips.back().at(0).toInt(), 0);
    QVERIFY(document.clips().front().animation != bend);  // read again
    QVERIFY(document.clips().front().path.endsWith(QStringLiteral("arm_bend.animation")));
    QVERIFY(document.clips().back().path.endsWith(QStringLiteral("two_frames.animation")));
    QCOMPARE(character.count(), 0);
}

// Two character requests in flight: only the later one's result is applied.
void TestDocument::newerRequestWins() {
    ui::Document document;
    QSignalSpy character(&document, &ui::Document::characterChanged);
    QSignalSpy ok(&document, &ui::Document::loadSucceeded);
    document.openCharacter(data("arm.basemesh"), {data("arm_bend.animation")});
    document.openCharacter(data("good/quad.basemesh"));
    QVERIFY(document.waitForIdle());
    QCOMPARE(character.count(), 1);
    QCOMPARE(ok.count(), 1);
    QVERIFY(document.characterPath().endsWith(QStringLiteral("quad.basemesh")));
    QVERIFY(document.clips().empty());
}

void TestDocument::reloadReadsAgain() {
    ui::Document document;
    QVERIFY(openArm(document));
    document.openAnimations({data("good/two_frames.animation")});
    QVERIFY(document.waitForIdle());
    const auto before = document.character();
    QStringList order;
    connect(&document, &ui::Document::characterChanged, this, [&] { order << "character"; });
    connect(&document, &ui::Document::loadSucceeded, this, [&] { order << "succeeded"; });
    document.reload([&] { order << "after"; });
    QVERIFY(document.waitForIdle());
    QCOMPARE(order, QStringList({"character", "succeeded", "after"}));
    QVERIFY(document.character() != before);  // read again, the same file
    QCOMPARE(document.character()->mesh.vertexCount(), before->mesh.vertexCount());
    QCOMPARE(int(document.clips().size()), 2);  // every clip read again with it
    QVERIFY(document.clips().back().path.endsWith(QStringLiteral("two_frames.animation")));
}

void TestDocument::textureBesideMesh() {
    // The shipped layout: mesh/<stem>.basemesh and texture/texture.png.
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("mesh")) &&
            QDir(dir.path()).mkpath(QStringLiteral("texture")));
    for (const char* file : {"arm.basemesh", "arm.skeleton"})
        QVERIFY(
            QFile::copy(data(file), dir.filePath(QStringLiteral("mesh/")) + QLatin1String(file)));
    QImage image(4, 4, QImage::Format_RGB32);
    image.fill(Qt::red);
    QVERIFY(image.save(dir.filePath(QStringLiteral("texture/texture.png"))));
    ui::Document document;
    document.openCharacter(dir.filePath(QStringLiteral("mesh/arm.basemesh")));
    QVERIFY(document.waitForIdle());
    QCOMPARE(document.texturePath(),
             QDir::cleanPath(dir.filePath(QStringLiteral("texture/texture.png"))));
    QCOMPARE(document.texture().size(), QSize(4, 4));
    // No image anywhere: a null texture (the viewport draws its checker).
    document.openCharacter(data("arm.basemesh"));
    QVERIFY(document.waitForIdle());
    QVERIFY(document.texture().isNull());
    QVERIFY(document.texturePath().isEmpty());
}

#if SKIN_HAVE_IMPORT
void TestDocument::brokenImportKeepsCharacter_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("empty-x") << "invalid/empty.x";
    QTest::newRow("malformed-obj") << "invalid/malformed.obj";
    QTest::newRow("empty-smd") << "invalid/empty.smd";
}

void TestDocument::brokenImportKeepsCharacter() {
    QFETCH(QString, file);
    ui::Document document;
    QVERIFY(openArm(document));
    const auto before = document.character();
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    QSignalSpy changed(&document, &ui::Document::characterChanged);
    document.openCharacter(model(file));
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.front().at(1).toString().contains(file.section('/', -1)),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(document.character(), before);
    QCOMPARE(int(document.clips().size()), 1);
}

void TestDocument::cancelledImportKeepsCharacter() {
    ui::Document document;
    QVERIFY(openArm(document));
    const auto before = document.character();
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    document.openCharacter(model("X/Testwuson.X"));
    document.cancelLoading();  // before the conversion (at worst after it: dropped the same)
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.front().at(1).toString().contains("import cancelled"),
             qPrintable(failed.front().at(1).toString()));
    QCOMPARE(document.character(), before);
    QCOMPARE(int(document.clips().size()), 1);
    QCOMPARE(document.loadProgress(), -1.0);
}

void TestDocument::motionAppliedByJointName() {
    const QString bvh = model("BVH/01_01.bvh");
    ui::Document document;
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    document.openAnimations({bvh});  // no character: refused at once
    QCOMPARE(failed.count(), 1);
    // The arm has none of the BVH's joints: an error, the clips stay.
    QVERIFY(openArm(document));
    document.openAnimations({bvh});
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 2);
    QCOMPARE(int(document.clips().size()), 1);
    // BVH opened as a character (Assimp's stick figure), then applied to it: all match.
    document.openCharacter(bvh);
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 2);
    const int clips = int(document.clips().size());
    QVERIFY(clips >= 1);
    QSignalSpy ok(&document, &ui::Document::loadSucceeded);
    document.openAnimations({bvh});  // the same path: its clips are replaced, not added
    QVERIFY(document.waitForIdle());
    QCOMPARE(ok.count(), 1);
    QCOMPARE(int(document.clips().size()), clips);
    QCOMPARE(document.clips().front().animation->jointCount(),
             document.character()->skeleton.jointCount());
}

// invalid/OutOfMemory.off makes Assimp ask for ~16 GB: the import worker process hits its
// memory limit and the load fails with that message; the character stays.
void TestDocument::hostileImportIsAnError() {
    qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);  // not beside the test executable
    ui::Document document;
    QVERIFY(openArm(document));
    const auto before = document.character();
    QSignalSpy failed(&document, &ui::Document::loadFailed);
    document.openCharacter(model("invalid/OutOfMemory.off"));
    QVERIFY(document.waitForIdle());
    QCOMPARE(failed.count(), 1);
    const QString message = failed.front().at(1).toString();
    QVERIFY2(message.contains("the importer ran out of memory (limit ") &&
                 message.contains("reading OutOfMemory.off"),
             qPrintable(message));
    QCOMPARE(document.character(), before);
}

// An imported model's own texture replaces the checker (man.mdl embeds its texels).
void TestDocument::importedTexture() {
    qputenv("SKINSPECT_IMPORT_WORKER", SKIN_IMPORT_WORKER);
    ui::Document document;
    QSignalSpy ok(&document, &ui::Document::loadSucceeded);
    document.openCharacter(model("MDL/MDL (HL1)/man.mdl"));
    QVERIFY(document.waitForIdle());
    QCOMPARE(ok.count(), 1);
    QVERIFY(!document.texture().isNull());
    QCOMPARE(document.texture().size(), QSize(28, 32));
    QVERIFY2(document.texturePath().contains("Material2.bmp"), qPrintable(document.texturePath()));
}

#endif

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
