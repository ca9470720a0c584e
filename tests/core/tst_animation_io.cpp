// .animation reader and writer: bad inputs give an error with file and line and no clip;
// the joint count comes from the header, the caller or lines / frames; non-unit
// quaternions are normalised with one warning; write -> read is bit-exact.

#include <QtTest>

#include <fstream>
#include <sstream>

#include "core/io/animation_io.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

using fixtures::dataFile;

std::optional<Animation> readData(const QString& relative, int jointCount, Report& report) {
    return io::readAnimation(dataFile(relative), relative.section('/', -1).toStdString(), "clip",
                             jointCount, report);
}

}  // namespace

class TestAnimationIo : public QObject {
    Q_OBJECT
private slots:
    void rejectsBadInput_data();
    void rejectsBadInput();
    void normalisesQuaternions();
    void readsKeys();
    void jointCountSources_data();
    void jointCountSources();
    void roundTripIsBitExact();
    void fileFunctions();
};

void TestAnimationIo::rejectsBadInput_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("jointCount");
    QTest::addColumn<QString>("expected");
    auto row = [](const char* name, const char* file, int joints, const char* expected) {
        QTest::newRow(name) << QString("bad/") + file << joints << QString(expected);
    };
    row("empty", "empty.animation", 0,
        "empty.animation:1: expected the header 'frames [joints [keyRate]]'");
    row("zero-frames", "zero_frames.animation", 0,
        "zero_frames.animation:1: animation has 0 frames");
    row("frames-not-integer", "frames_not_integer.animation", 0,
        "frames_not_integer.animation:1: frame count: expected an integer, got '2.5'");
    row("negative-key-rate", "bad_key_rate.animation", 0,
        "bad_key_rate.animation:1: key rate -5 must be > 0");
    row("huge-frame-count", "huge_frames.animation", 62,
        "huge_frames.animation:2: expected 124000000000 key lines (2000000000 frames x 62 joints), "
        "found 1");
    row("zero-quaternion", "zero_quaternion.animation", 0,
        "zero_quaternion.animation:3: frame 0, joint 1: zero quaternion");
    row("fewer-lines-than-frames", "too_few_lines.animation", 0,
        "too_few_lines.animation:7: expected 9 key lines (3 frames x 3 joints), found 6");
    row("more-lines-than-frames", "too_many_lines.animation", 0,
        "too_many_lines.animation:5: expected 3 key lines (1 frames x 3 joints), found 6; this is "
        "the first extra line");
    row("joint-count-mismatch", "sixty_joints.animation", 62,
        "sixty_joints.animation:1: animation has 60 joints per frame, the character has 62");
    row("lines-not-dividing", "not_dividing.animation", 0,
        "not_dividing.animation:7: 6 key lines do not divide into 4 frames");
    row("caller-joints-not-matching-lines", "not_dividing.animation", 3,
        "not_dividing.animation:7: expected 12 key lines (4 frames x 3 joints), found 6");
    row("nan", "nan.animation", 0,
        "nan.animation:4: frame 0, joint 2, py: not a finite number: 'nan'");
    row("inf", "inf.animation", 0,
        "inf.animation:5: frame 1, joint 0, px: not a finite number: 'inf'");
    row("six-numbers", "six_numbers.animation", 0,
        "six_numbers.animation:7: frame 1, joint 2: expected 7 numbers (px py pz qx qy qz qw), got "
        "6");
    row("decimal-comma", "decimal_comma.animation", 0,
        "decimal_comma.animation:5: frame 1, joint 0, px: decimal commas are not allowed");
}

void TestAnimationIo::rejectsBadInput() {
    QFETCH(QString, file);
    QFETCH(int, jointCount);
    QFETCH(QString, expected);
    Report report;
    QVERIFY(!readData(file, jointCount, report));
    QVERIFY(report.hasErrors());
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

void TestAnimationIo::normalisesQuaternions() {
    Report report;
    const std::optional<Animation> a = readData("bad/non_unit_quaternion.animation", 3, report);
    QVERIFY2(a, report.text().c_str());
    QCOMPARE(report.items().size(), size_t(1));
    QVERIFY2(QString::fromStdString(report.text())
                 .contains("non_unit_quaternion.animation:6: warning: 1 non-unit quaternions "
                           "were normalised"),
             report.text().c_str());
    QCOMPARE(a->key(1).orientations[1], glm::quat(0.5f, 0.5f, 0.5f, 0.5f));
}

void TestAnimationIo::readsKeys() {
    Report report;
    const std::optional<Animation> a = readData("good/two_frames.animation", 3, report);
    QVERIFY2(a, report.text().c_str());
    QVERIFY(report.items().empty());
    QCOMPARE(a->name(), std::string("clip"));
    QCOMPARE(a->frameCount(), 2);
    QCOMPARE(a->jointCount(), 3);
    QCOMPARE(a->keyRate(), 25.0f);
    QCOMPARE(a->key(1).positions[2], glm::vec3(-0.25f, 2.0f, 1e-8f));
    // "0 -1 0 0" is x y z w: y = -1, w = 0 (glm::quat takes w first).
    QCOMPARE(a->key(1).orientations[2], glm::quat(0.0f, 0.0f, -1.0f, 0.0f));
    QCOMPARE(a->key(0).orientations[1].z, 0.70710677f);
}

void TestAnimationIo::jointCountSources_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("jointCount");
    QTest::addColumn<float>("keyRate");
    QTest::newRow("header") << "good/two_frames.animation" << 0 << 25.0f;
    QTest::newRow("header-and-caller-agree") << "good/two_frames.animation" << 3 << 25.0f;
    QTest::newRow("caller") << "good/no_joint_count.animation" << 3 << 25.0f;
    QTest::newRow("lines-over-frames") << "good/no_joint_count.animation" << 0 << 25.0f;
    QTest::newRow("key-rate-30") << "good/key_rate.animation" << 3 << 30.0f;
}

void TestAnimationIo::jointCountSources() {
    QFETCH(QString, file);
    QFETCH(int, jointCount);
    QFETCH(float, keyRate);
    Report report;
    const std::optional<Animation> a = readData(file, jointCount, report);
    QVERIFY2(a, report.text().c_str());
    QCOMPARE(a->frameCount(), 2);
    QCOMPARE(a->jointCount(), 3);
    QCOMPARE(a->keyRate(), keyRate);
}

void TestAnimationIo::roundTripIsBitExact() {
    RawAnimation raw;
    raw.name = "rt";
    raw.keyRate = 29.97f;
    const float tricky[] = {0.1f, 1e-8f, -0.0f, 1e-40f, 3.4e38f, -123.456f};
    for (int f = 0; f < 3; ++f) {
        Pose key(2);
        for (int j = 0; j < 2; ++j) {
            key.positions[size_t(j)] = {tricky[(f + j) % 6], tricky[(f + j + 2) % 6],
                                        tricky[(f + 4) % 6]};
            key.orientations[size_t(j)] =
                glm::normalize(glm::quat(0.3f + float(f), 0.1f, -0.7f, 0.2f * float(j)));
        }
        raw.keys.push_back(key);
    }
    Report report;
    const std::optional<Animation> a = buildAnimation(raw, report);
    QVERIFY2(a && report.items().empty(), report.text().c_str());
    const std::string text = io::writeAnimation(*a);
    QVERIFY(text.starts_with("3 2 29.97\n"));
    const std::optional<Animation> back = io::readAnimation(text, "rt.animation", "rt", 2, report);
    QVERIFY2(back && report.items().empty(), report.text().c_str());
    QCOMPARE(back->keyRate(), a->keyRate());
    for (int f = 0; f < 3; ++f) {
        QVERIFY(std::memcmp(back->key(f).positions.data(), a->key(f).positions.data(),
                            2 * sizeof(glm::vec3)) == 0);
        QVERIFY(std::memcmp(back->key(f).orientations.data(), a->key(f).orientations.data(),
                            2 * sizeof(glm::quat)) == 0);
    }
    QCOMPARE(io::writeAnimation(*back), text);
    const std::optional<Animation> two = readData("good/two_frames.animation", 3, report);
    QVERIFY(io::writeAnimation(*two).starts_with("2 3\n0 0 0 0 0 0 1\n"));  // no rate when 25
}

void TestAnimationIo::fileFunctions() {
    Report report;
    QVERIFY(!io::readAnimationFile("/nonexistent/walk.animation", 0, report));
    QVERIFY(QString::fromStdString(report.text()).contains("/nonexistent/walk.animation"));
    QTemporaryDir dir;
    const std::filesystem::path path = dir.filePath("walk.animation").toStdString();
    Report ok;
    const std::optional<Animation> a = readData("good/two_frames.animation", 3, ok);
    QVERIFY(a && io::writeAnimationFile(path, *a, ok));
    const std::optional<Animation> back = io::readAnimationFile(path, 3, ok);
    QVERIFY2(back && ok.items().empty(), ok.text().c_str());
    QCOMPARE(back->name(), std::string("walk"));
}

QTEST_APPLESS_MAIN(TestAnimationIo)
#include "tst_animation_io.moc"
