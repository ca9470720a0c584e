// .basemesh reader and writer: every bad input of the issue (tests/data/bad/*.basemesh)
// gives an error naming file and line and no mesh; warnings give a normalised mesh;
// accepted variants (CR, CRLF, BOM, tabs, counts on the magic line) give the same mesh;
// write -> read is bit-exact.

#include <QtTest>

#include <cfloat>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/io/basemesh_io.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

using fixtures::dataFile;

std::optional<SkinnedMesh> readData(const QString& relative, int jointCount, Report& report) {
    const std::string name = relative.section('/', -1).toStdString();
    return io::readBasemesh(dataFile(relative), name, jointCount, report);
}

template <class T>
bool sameBits(std::span<const T> a, std::span<const T> b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

}  // namespace

class TestBasemeshIo : public QObject {
    Q_OBJECT
private slots:
    // validity
    void rejectsBadInput_data();
    void rejectsBadInput();
    void warnsAndFixes_data();
    void warnsAndFixes();
    // results
    void readsQuad();
    void acceptsVariants_data();
    void acceptsVariants();
    void roundTripIsBitExact();
    void fileFunctions();
    // edge cases
    void loneCrCountsLines();
    void veryLongLines();
    void jointCountUnknownUsesMaxJoints();
    void influencesPerVertexOtherThanFour();
    void numberSyntax_data();
    void numberSyntax();
};

void TestBasemeshIo::rejectsBadInput_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("jointCount");
    QTest::addColumn<QString>("expected");
    auto row = [](const char* name, const char* file, int joints, const char* expected) {
        QTest::newRow(name) << QString("bad/") + file << joints << QString(expected);
    };
    row("empty-file", "empty.basemesh", 4, "empty.basemesh:1: expected magic 'AOFF', got no data");
    row("only-comments", "only_comments.basemesh", 4,
        "only_comments.basemesh:1: expected magic 'AOFF', got no data");
    row("wrong-magic", "wrong_magic.basemesh", 4,
        "wrong_magic.basemesh:1: expected magic 'AOFF', got 'OFF'");
    row("counts-larger-vertices", "truncated_vertices.basemesh", 4,
        "truncated_vertices.basemesh:6: the file ends after 3 of the 4 vertices");
    row("counts-larger-faces", "truncated_faces.basemesh", 4,
        "truncated_faces.basemesh:10: the file ends after 2 of the 3 faces");
    row("counts-smaller", "extra_lines.basemesh", 4,
        "extra_lines.basemesh:10: unexpected data after the last face (header declares 1 faces)");
    row("huge-vertex-count", "huge_vertex_count.basemesh", 4,
        "huge_vertex_count.basemesh:2: header declares 2000000000 vertices but the file has only "
        "26 bytes");
    row("huge-face-count", "huge_face_count.basemesh", 4,
        "huge_face_count.basemesh:3: header declares 900000000 faces but the file has only");
    row("negative-count", "negative_count.basemesh", 4,
        "negative_count.basemesh:3: vertex count -5 outside");
    row("influences-17", "bad_influence_count.basemesh", 4,
        "bad_influence_count.basemesh:3: influences per vertex 17 outside 1..16");
    row("truncated-line", "too_few_numbers.basemesh", 4,
        "too_few_numbers.basemesh:6: vertex 2: expected 25 numbers, got 24");
    row("extra-tokens", "too_many_numbers.basemesh", 4,
        "too_many_numbers.basemesh:7: vertex 3: expected 25 numbers, got 26");
    row("non-number", "not_a_number.basemesh", 4,
        "not_a_number.basemesh:5: vertex 1, y: expected a number, got 'x'");
    row("line-continuation", "line_continuation.basemesh", 4,
        "line_continuation.basemesh:5: vertex 1, influence 1 joint: expected a number, got '\\'");
    row("nan", "nan.basemesh", 4, "nan.basemesh:4: vertex 0, z: not a finite number: 'nan'");
    row("inf", "inf.basemesh", 4,
        "inf.basemesh:4: vertex 0, influence 0 weight: not a finite number: 'inf'");
    row("1e999", "overflow.basemesh", 4,
        "overflow.basemesh:8: vertex 4, influence 0 local x: not a finite number: '1e999'");
    row("decimal-comma", "decimal_comma.basemesh", 4,
        "decimal_comma.basemesh:5: vertex 1, influence 0 weight: decimal commas are not allowed");
    row("utf16-bom", "utf16.basemesh", 4,
        "utf16.basemesh:1: UTF-16/binary text is not supported, save as UTF-8");
    row("nul-byte", "nul_byte.basemesh", 4,
        "nul_byte.basemesh:5: UTF-16/binary text is not supported, save as UTF-8");
    row("negative-joint-index", "joint_negative.basemesh", 4,
        "joint_negative.basemesh:5: vertex 1, influence 0: joint index -1 outside 0..3");
    row("joint-index-out-of-range", "joint_out_of_range.basemesh", 4,
        "joint_out_of_range.basemesh:5: vertex 1, influence 2: joint index 75 outside 0..3");
    row("joint-index-not-integer", "joint_not_integer.basemesh", 4,
        "joint_not_integer.basemesh:5: vertex 1, influence 1 joint: expected an integer, got "
        "'1.0'");
    row("face-index-negative", "face_index_negative.basemesh", 4,
        "face_index_negative.basemesh:10: face 1: vertex index -4 outside 0..4");
    row("face-index-out-of-range", "face_index_out_of_range.basemesh", 4,
        "face_index_out_of_range.basemesh:10: face 1: vertex index 5 outside 0..4");
    row("face-2-vertices", "face_two_vertices.basemesh", 4,
        "face_two_vertices.basemesh:10: face 1: 2 vertices, a face needs at least 3");
    row("face-token-count", "face_token_count.basemesh", 4,
        "face_token_count.basemesh:10: face 1: expected 4 numbers (the count 3, then the indices), "
        "got 5");
    row("negative-weight", "weight_negative.basemesh", 4,
        "weight_negative.basemesh:5: vertex 1, influence 0: negative weight -0.5");
    row("all-zero-weights", "weights_zero.basemesh", 4,
        "weights_zero.basemesh:6: vertex 2: all weights are zero");
    row("same-joint-twice", "same_joint_twice.basemesh", 4,
        "same_joint_twice.basemesh:5: vertex 1, influence 1: joint 0 is already used by influence "
        "0");
}

void TestBasemeshIo::rejectsBadInput() {
    QFETCH(QString, file);
    QFETCH(int, jointCount);
    QFETCH(QString, expected);
    Report report;
    const std::optional<SkinnedMesh> mesh = readData(file, jointCount, report);
    QVERIFY(!mesh);
    QVERIFY(report.hasErrors());
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
}

void TestBasemeshIo::warnsAndFixes_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");
    QTest::newRow("weights-sum-0.5")
        << "bad/weights_half.basemesh"
        << "weights_half.basemesh:5: warning: weights of 2 vertices did not sum to 1 and were "
           "renormalised (first: vertex 1)";
    QTest::newRow("zero-weight-padding-out-of-range")
        << "bad/padding_out_of_range.basemesh"
        << "padding_out_of_range.basemesh:6: warning: 1 vertices have zero-weight influences "
           "with a joint outside 0..3, reset to joint 0";
}

void TestBasemeshIo::warnsAndFixes() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    Report report;
    const std::optional<SkinnedMesh> mesh = readData(file, 4, report);
    QVERIFY2(mesh, report.text().c_str());
    QVERIFY(!report.hasErrors());
    QCOMPARE(report.items().size(), size_t(1));  // one warning, not one per vertex
    const QString text = QString::fromStdString(report.text());
    QVERIFY2(text.contains(expected), qPrintable(text));
    if (file.contains("weights_half")) {
        QCOMPARE(mesh->influences(1)[0].weight, 0.5f);
        QCOMPARE(mesh->influences(1)[1].weight, 0.5f);
        QCOMPARE(mesh->influences(3)[0].weight, 0.25f);
        QCOMPARE(mesh->influences(3)[1].weight, 0.75f);
        QCOMPARE(mesh->influences(0)[0].weight, 1.0f);  // untouched
    } else {
        QCOMPARE(mesh->influences(2)[3].joint, 0u);
        QCOMPARE(mesh->influences(2)[3].weight, 0.0f);
    }
}

void TestBasemeshIo::readsQuad() {
    Report report;
    const std::optional<SkinnedMesh> mesh = readData("good/quad.basemesh", 4, report);
    QVERIFY2(mesh, report.text().c_str());
    QVERIFY(report.items().empty());
    QCOMPARE(mesh->vertexCount(), 5);
    QCOMPARE(mesh->faceCount(), 2);
    QCOMPARE(mesh->triangleCount(), 3);
    QCOMPARE(mesh->influencesPerVertex(), 4);
    QCOMPARE(mesh->jointCountUsed(), 3);
    QCOMPARE(mesh->positions()[4], glm::vec3(2, 0, 0));
    QCOMPARE(mesh->uvs()[4], glm::vec2(0.5f, 0.5f));
    const Influence expected{1, 0.75f, glm::vec3(-1, 1, 0)};
    QCOMPARE(mesh->influences(3)[1], expected);
    const std::vector<std::uint32_t> tris{0, 1, 2, 0, 2, 3, 1, 4, 2};
    QVERIFY(
        std::equal(tris.begin(), tris.end(), mesh->triangles().begin(), mesh->triangles().end()));
    QCOMPARE(mesh->faceOffsets()[2], 7u);
    for (const glm::vec3& n : mesh->normals()) QCOMPARE(n, glm::vec3(0, 0, 1));
}

void TestBasemeshIo::acceptsVariants_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("counts-on-magic-line-no-final-newline") << "good/quad_counts_on_magic.basemesh";
    QTest::newRow("crlf") << "good/quad_crlf.basemesh";
    QTest::newRow("lone-cr") << "good/quad_cr.basemesh";
    QTest::newRow("utf8-bom") << "good/quad_bom.basemesh";
    QTest::newRow("tabs-runs-comments-plus") << "good/quad_tabs.basemesh";
}

void TestBasemeshIo::acceptsVariants() {
    QFETCH(QString, file);
    Report refReport, report;
    const std::optional<SkinnedMesh> ref = readData("good/quad.basemesh", 4, refReport);
    const std::optional<SkinnedMesh> mesh = readData(file, 4, report);
    QVERIFY2(ref && mesh, report.text().c_str());
    QVERIFY(report.items().empty());
    QCOMPARE(io::writeBasemesh(*mesh), io::writeBasemesh(*ref));
}

void TestBasemeshIo::roundTripIsBitExact() {
    const float tricky[] = {0.1f,    1e-8f,    -0.0f,       1e-40f /* denormal */, FLT_MIN,
                            FLT_MAX, -3.4e38f, 123456.789f, 1.0f / 3.0f,           -2.5e-12f};
    RawMesh raw;
    raw.influencesPerVertex = 4;
    for (int v = 0; v < 10; ++v) {
        const float a = tricky[v], b = tricky[(v + 3) % 10], c = tricky[(v + 7) % 10];
        raw.positions.push_back({a, b, c});
        raw.uvs.push_back({c, a});
        raw.influences.push_back({std::uint32_t(v % 3), 0.1f, {b, c, a}});
        raw.influences.push_back({std::uint32_t(v % 3 + 3), 0.7f, {c, a, b}});
        raw.influences.push_back({std::uint32_t(v % 3 + 6), 0.2f, {a, a, c}});
        raw.influences.push_back({0, 0.0f, {0.0f, -0.0f, 0.0f}});
    }
    raw.faceSizes = {3, 5};
    raw.faceIndices = {0, 1, 2, 3, 4, 5, 6, 7};
    Report report;
    const std::optional<SkinnedMesh> mesh = buildMesh(raw, 9, report);
    QVERIFY2(mesh && report.items().empty(), report.text().c_str());
    const std::string text = io::writeBasemesh(*mesh);
    QVERIFY(text.starts_with("AOFF\n10 2 0\n"));
    const std::optional<SkinnedMesh> back = io::readBasemesh(text, "rt.basemesh", 9, report);
    QVERIFY2(back && report.items().empty(), report.text().c_str());
    QVERIFY(sameBits(mesh->positions(), back->positions()));
    QVERIFY(sameBits(mesh->uvs(), back->uvs()));
    QVERIFY(sameBits(mesh->influences(), back->influences()));
    QVERIFY(sameBits(mesh->faceIndices(), back->faceIndices()));
    QVERIFY(sameBits(mesh->faceSizes(), back->faceSizes()));
    QCOMPARE(io::writeBasemesh(*back), text);
    // The seed data read and written again is unchanged too (values in shortest form).
    const std::optional<SkinnedMesh> quad = readData("good/quad.basemesh", 4, report);
    QVERIFY(quad);
    QVERIFY(io::writeBasemesh(*quad).find("0 1 0 2 0.25 0 1 0 1 0.75 -1 1 0") != std::string::npos);
}

void TestBasemeshIo::fileFunctions() {
    Report report;
    QVERIFY(!io::readBasemeshFile("/nonexistent/dir/body.basemesh", 0, report));
    QVERIFY(QString::fromStdString(report.text()).contains("/nonexistent/dir/body.basemesh"));
    QTemporaryDir dir;
    const std::filesystem::path path = dir.filePath("quad.basemesh").toStdString();
    Report ok;
    const std::optional<SkinnedMesh> quad = readData("good/quad.basemesh", 4, ok);
    QVERIFY(quad && io::writeBasemeshFile(path, *quad, ok));
    const std::optional<SkinnedMesh> back = io::readBasemeshFile(path, 4, ok);
    QVERIFY2(back && ok.items().empty(), ok.text().c_str());
    QCOMPARE(io::writeBasemesh(*back), io::writeBasemesh(*quad));
    Report bad;
    QVERIFY(!io::writeBasemeshFile("/nonexistent/dir/x.basemesh", *quad, bad));
    QVERIFY(bad.hasErrors());
    Report directory;  // a directory opens as a stream on Linux; it must not be read
    QVERIFY(!io::readBasemeshFile(dir.path().toStdString(), 0, directory));
    QVERIFY(QString::fromStdString(directory.text()).contains("not a regular file"));
}

void TestBasemeshIo::loneCrCountsLines() {
    // A lone CR is a line break: the error on physical line 6 says 6.
    std::string text = dataFile("bad/too_few_numbers.basemesh");
    std::replace(text.begin(), text.end(), '\n', '\r');
    Report report;
    QVERIFY(!io::readBasemesh(text, "cr.basemesh", 4, report));
    QVERIFY2(QString::fromStdString(report.text()).contains("cr.basemesh:6: vertex 2"),
             report.text().c_str());
}

void TestBasemeshIo::veryLongLines() {
    // No fixed buffers: 200 kB of blanks inside a line and a 100 kB comment are fine, and a
    // 100 kB junk token is quoted shortened.
    std::string text = dataFile("good/quad.basemesh");
    const size_t at = text.find("1 0 0  0 0.5");
    text.insert(at + 1, std::string(200000, ' '));
    text.insert(0, "# " + std::string(100000, 'c') + "\n");
    Report report;
    std::optional<SkinnedMesh> mesh = io::readBasemesh(text, "long.basemesh", 4, report);
    QVERIFY2(mesh, report.text().c_str());
    text.insert(text.find("AOFF") + 5, std::string(100000, 'z'));
    QVERIFY(!io::readBasemesh(text, "long.basemesh", 4, report));
    QVERIFY(report.text().size() < 400);
}

void TestBasemeshIo::jointCountUnknownUsesMaxJoints() {
    std::string text = dataFile("bad/joint_out_of_range.basemesh");  // joint 75
    Report report;
    std::optional<SkinnedMesh> mesh = io::readBasemesh(text, "j.basemesh", 0, report);
    QVERIFY2(mesh, report.text().c_str());
    QCOMPARE(mesh->jointCountUsed(), 76);
    const size_t at = text.find("75 0.25");
    text.replace(at, 2, "65535");
    QVERIFY(!io::readBasemesh(text, "j.basemesh", 0, report));
    QVERIFY(QString::fromStdString(report.text()).contains("joint index 65535 outside 0..65534"));
}

void TestBasemeshIo::influencesPerVertexOtherThanFour() {
    const std::string text =
        "AOFF 3 1 0 1\n0 0 0 0 1 0 0 0 0 0\n1 0 0 1 1 0 0 0 1 0\n"
        "0 1 0 2 1 0 0 0 0 1\n3 0 1 2";
    Report report;
    std::optional<SkinnedMesh> mesh = io::readBasemesh(text, "k1.basemesh", 3, report);
    QVERIFY2(mesh, report.text().c_str());
    QCOMPARE(mesh->influencesPerVertex(), 1);
    const std::string written = io::writeBasemesh(*mesh);
    QVERIFY(written.starts_with("AOFF\n3 1 0 1\n"));
    QVERIFY(io::readBasemesh(written, "k1.basemesh", 3, report));
}

void TestBasemeshIo::numberSyntax_data() {
    // Tokens replacing vertex 4's "u v" ("0.5 0.5"), the u read or the error.
    QTest::addColumn<QString>("token");
    QTest::addColumn<float>("value");
    QTest::addColumn<QString>("error");
    QTest::newRow("plus-sign") << "+0.25 0.5" << 0.25f << "";
    QTest::newRow("underflow-is-zero") << "1e-50 0.5" << 0.0f << "";
    QTest::newRow("denormal") << "1e-40 0.5" << 1e-40f << "";
    // Underflow past double's range too: still zero, whatever the number of digits, and
    // overflow written out in digits is still an error.
    const QString zeros(1000, '0');
    QTest::newRow("underflow-1000-zeros") << "0." + zeros + "1 0.5" << 0.0f << "";
    QTest::newRow("underflow-negative") << "-0." + zeros + "1 0.5" << -0.0f << "";
    QTest::newRow("underflow-exponent") << "0.001e-99999999999999999999 0.5" << 0.0f << "";
    QTest::newRow("underflow-digits-and-exponent") << "0.000" + zeros + "9e-400 0.5" << 0.0f << "";
    QTest::newRow("overflow-1000-digits") << "1" + zeros + " 0.5" << 0.0f << "not a finite number";
    QTest::newRow("overflow-despite-fraction")
        << "0." + zeros + "1e2000 0.5" << 0.0f << "not a finite number";
    QTest::newRow("leading-point") << ".5 0.5" << 0.5f << "";
    QTest::newRow("comment-glued") << "0.5 0.5#uv" << 0.5f << "";
    QTest::newRow("double-sign") << "+-1 0.5" << 0.0f
                                 << "vertex 4, u: expected a number, got '+-1'";
    QTest::newRow("dangling-exponent") << "1.5e 0.5" << 0.0f << "expected a number, got '1.5e'";
    QTest::newRow("hex") << "0x10 0.5" << 0.0f << "expected a number, got '0x10'";
    QTest::newRow("nan-payload") << "-nan(ind) 0.5" << 0.0f << "not a finite number: '-nan(ind)'";
    QTest::newRow("infinity-word") << "INFINITY 0.5" << 0.0f << "not a finite number";
    QTest::newRow("float-overflow") << "3.5e38 0.5" << 0.0f << "not a finite number: '3.5e38'";
}

void TestBasemeshIo::numberSyntax() {
    QFETCH(QString, token);
    QFETCH(float, value);
    QFETCH(QString, error);
    std::string text = dataFile("good/quad.basemesh");
    text.replace(text.find("0.5 0.5"), 7, token.toStdString());
    Report report;
    const std::optional<SkinnedMesh> mesh = io::readBasemesh(text, "n.basemesh", 4, report);
    if (error.isEmpty()) {
        QVERIFY2(mesh, report.text().c_str());
        QCOMPARE(mesh->uvs()[4].x, value);
    } else {
        QVERIFY(!mesh);
        QVERIFY2(QString::fromStdString(report.text()).contains(error), report.text().c_str());
        QVERIFY(QString::fromStdString(report.text()).startsWith("n.basemesh:8: vertex 4, u: "));
    }
}

QTEST_APPLESS_MAIN(TestBasemeshIo)
#include "tst_basemesh_io.moc"
