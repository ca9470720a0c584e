// Regenerating the shipped character gives the committed files byte for byte.
// The generator (tools/character_generator) path comes from SKIN_CHARACTER_GENERATOR.
#include <QtTest>

#include "test_config.h"

class TestGeneratorOutput : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase() {
#ifndef SKIN_CHARACTER_GENERATOR
        QSKIP("built without the generator target (tools/ not configured)");
#else
        QVERIFY(m_dir.isValid());
        QProcess gen;
        gen.setProcessChannelMode(QProcess::MergedChannels);
        gen.start(QStringLiteral(SKIN_CHARACTER_GENERATOR), {m_dir.path()});
        QVERIFY2(gen.waitForFinished(280000), "the generator did not finish within 280 s");
        const QByteArray log = gen.readAll();
        QVERIFY2(gen.exitStatus() == QProcess::NormalExit && gen.exitCode() == 0, log.constData());
        qInfo("%s", log.constData());
#endif
    }

    void sameBytes_data() {
        QTest::addColumn<QString>("file");
        for (const char* f : {"mesh/body.basemesh", "mesh/body.skeleton",
                              "anim/bind_pose.animation", "anim/walk.animation",
                              "anim/run.animation", "anim/wave.animation", "anim/jump.animation",
                              "anim/idle.animation", "anim/twist.animation", "texture/texture.png"})
            QTest::newRow(f) << f;
    }
    void sameBytes() {
        QFETCH(QString, file);
        QFile shipped(QStringLiteral(SKIN_SHIPPED_DATA_DIR "/") + file);
        QFile fresh(m_dir.filePath(file));
        QVERIFY2(shipped.open(QIODevice::ReadOnly), qPrintable(shipped.fileName()));
        QVERIFY2(fresh.open(QIODevice::ReadOnly), qPrintable(fresh.fileName()));
        const QByteArray a = shipped.readAll(), b = fresh.readAll();
        QCOMPARE(b.size(), a.size());
        QVERIFY2(a == b, qPrintable(file + " differs: regenerate data_skinning/ with "
                                           "skinspect-generate-character data_skinning"));
    }

    // Nothing but the ten files is written.
    void noOtherFiles() {
        QDirIterator it(m_dir.path(), QDir::Files, QDirIterator::Subdirectories);
        int count = 0;
        while (it.hasNext()) {
            it.next();
            ++count;
        }
        QCOMPARE(count, 10);
    }
};

QTEST_GUILESS_MAIN(TestGeneratorOutput)
#include "tst_generator_output.moc"
