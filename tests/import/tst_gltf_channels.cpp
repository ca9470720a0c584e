// glTF animation samplers that Assimp 5.2.5 reads wrong, read by the importer itself: STEP,
// CUBICSPLINE (tangents), normalised SHORT rotations, and scale channels (uniform and not)
// flowing to the palette and dual quaternion backends. The files are written here (JSON
// with a base64 buffer, a .bin beside it, a .glb); the expected values are worked out by
// hand from the glTF 2.0 specification (Appendix C for the spline) in the comments.
//
// The rig: "hip" at the origin with an unnamed child (Assimp calls it "nodes[1]") at
// (0, 1, 0). Vertex A (0, 0.5, 0) follows hip, B (0, 1.5, 0) and C (1, 1, 0) the child.
#include <QtTest>

#include <cmath>

#include "core/sampling.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "gltf_buffer.h"
#include "import/import_scene.h"
#include "import/internal/gltf_animation.h"
#include "import/isolated_import.h"

namespace {

using gltf_test::Buffer;

constexpr double kS = 0.70710678118654752;  // sin 45 degrees

// The rig, its mesh and five animations (see the test functions for their expectations).
// `bufferJson` is the "buffers" entry; `bin` receives the buffer's bytes.
QByteArray rigGltf(const QString& bufferJson, QByteArray& bin, bool brokenCubic = false) {
    Buffer b;
    const int pos = b.floats({0, 0.5f, 0, 0, 1.5f, 0, 1, 1, 0}, "VEC3", 3);
    const int joints = b.bytes({0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4", 3);
    const int weights = b.floats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4", 3);
    const int ibm = b.floats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,
                              1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                             "MAT4", 2);
    const int t01 = b.floats({0, 1}, "SCALAR", 2), t02 = b.floats({0, 2}, "SCALAR", 2);
    const int step = b.floats({0, 0, 0, 2, 0, 0}, "VEC3", 2);
    // in-tangent, value, out-tangent per key: x goes 0 -> 1 leaving key 0 at 3 units/s.
    const int cubicT =
        brokenCubic ? b.floats({0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 1, 0, 0}, "VEC3", 5)
                    : b.floats({0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3", 6);
    const float s = float(kS);
    const int cubicR = b.floats(
        {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, s, s, 0, 0, 0, 0}, "VEC4", 6);
    const int hipScale = b.floats({1, 1, 1, 2, 2, 2}, "VEC3", 2),
              kneeScale = b.floats({1, 1, 1, 1, 3, 1}, "VEC3", 2);
    const int shortR = b.shorts({0, 0, 0, 32767, 0, 0, 23170, 23170}, "VEC4", 2);
    auto sampler = [](int in, int out, const char* interpolation) {
        return QString("{\"input\": %1, \"output\": %2, \"interpolation\": \"%3\"}")
            .arg(in)
            .arg(out)
            .arg(interpolation);
    };
    auto channel = [](int samplerIndex, int node, const char* path) {
        return QString("{\"sampler\": %1, \"target\": {\"node\": %2, \"path\": \"%3\"}}")
            .arg(samplerIndex)
            .arg(node)
            .arg(path);
    };
    const QString animations =
        QString("[{\"name\": \"step\", \"samplers\": [%1], \"channels\": [%2]},")
            .arg(sampler(t01, step, "STEP"), channel(0, 0, "translation")) +
        QString("{\"name\": \"cubic\", \"samplers\": [%1, %2], \"channels\": [%3, %4]},")
            .arg(sampler(t02, cubicT, "CUBICSPLINE"), sampler(t02, cubicR, "CUBICSPLINE"),
                 channel(0, 0, "translation"), channel(1, 1, "rotation")) +
        QString("{\"name\": \"scale\", \"samplers\": [%1, %2], \"channels\": [%3, %4]},")
            .arg(sampler(t01, hipScale, "LINEAR"), sampler(t01, kneeScale, "LINEAR"),
                 channel(0, 0, "scale"), channel(1, 1, "scale")) +
        QString("{\"name\": \"short\", \"samplers\": [%1], \"channels\": [%2]}]")
            .arg(sampler(t01, shortR, "LINEAR"), channel(0, 1, "rotation"));
    bin = b.bin;
    return QString(R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
 "nodes": [{"name": "hip", "children": [1]}, {"translation": [0, 1, 0]}, {"name": "body", "mesh": 0, "skin": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": %1, "JOINTS_0": %2, "WEIGHTS_0": %3}}]}],
 "skins": [{"joints": [0, 1], "inverseBindMatrices": %4}],
 "animations": %5, "buffers": [%6], "bufferViews": [%7], "accessors": [%8]})")
        .arg(pos)
        .arg(joints)
        .arg(weights)
        .arg(ibm)
        .arg(animations, QString(bufferJson).replace("LENGTH", QString::number(bin.size())),
             b.views(), b.accessors())
        .toUtf8();
}

bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// The rig as .gltf with a data URI.
QString writeEmbedded(const QTemporaryDir& dir, bool brokenCubic = false) {
    QByteArray bin;
    rigGltf("", bin, brokenCubic);  // first pass: the buffer's bytes
    const QString uri =
        "{\"byteLength\": LENGTH, \"uri\": \"data:application/octet-stream;base64," +
        QString::fromLatin1(bin.toBase64()) + "\"}";
    const QString path = dir.filePath("rig.gltf");
    return writeFile(path, rigGltf(uri, bin, brokenCubic)) ? path : QString();
}

// The rig as .gltf with its buffer in "rig_data.bin" beside it.
QString writeExternal(const QTemporaryDir& dir) {
    QByteArray bin;
    const QByteArray json = rigGltf("{\"byteLength\": LENGTH, \"uri\": \"rig_data.bin\"}", bin);
    const QString path = dir.filePath("external.gltf");
    return writeFile(dir.filePath("rig_data.bin"), bin) && writeFile(path, json) ? path : QString();
}

// The rig as .glb: JSON chunk, BIN chunk (buffer 0 without uri).
QString writeGlb(const QTemporaryDir& dir) {
    QByteArray bin;
    QByteArray json = rigGltf("{\"byteLength\": LENGTH}", bin);
    while (json.size() % 4) json.append(' ');
    auto u32 = [](quint32 v) { return QByteArray(reinterpret_cast<const char*>(&v), 4); };
    const QByteArray glb = u32(0x46546C67) + u32(2) +
                           u32(quint32(12 + 8 + json.size() + 8 + bin.size())) +
                           u32(quint32(json.size())) + u32(0x4E4F534A) + json +
                           u32(quint32(bin.size())) + u32(0x004E4942) + bin;
    const QString path = dir.filePath("rig.glb");
    return writeFile(path, glb) ? path : QString();
}

const core::Animation* clipNamed(const import::ImportedScene& s, const char* name) {
    for (const core::Animation& c : s.clips)
        if (c.name() == name) return &c;
    return nullptr;
}

core::Pose poseAt(const core::Animation& clip, double t) {
    core::Pose p;
    core::sample(clip, t, {false}, p);
    return p;
}

bool near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-6f) {
    return glm::length(a - b) <= tolerance;
}

// The mesh deformed by `backend` for `pose`.
std::vector<glm::vec3> deform(const char* backend, const core::Character& c,
                              const core::Pose& pose) {
    core::BackendRegistry registry;
    core::registerCpuBackends(registry);
    core::Report report;
    std::unique_ptr<core::SkinningBackend> b = registry.create(backend);
    std::vector<glm::vec3> out(size_t(c.mesh.vertexCount()));
    if (!b || !b->prepare(c, report) || !b->skin(pose, out, {})) out.clear();
    return out;
}

}  // namespace

class TestGltfChannels : public QObject {
    Q_OBJECT
private slots:
    void stepHoldsUntilTheNextKey();
    void cubicSplineUsesTangents_data();
    void cubicSplineUsesTangents();
    void scaleReachesPaletteAndDqs();
    void normalisedShortRotations();
    void brokenSamplerKeepsAssimpsKeys();
    void hostileSamplerData_data();
    void hostileSamplerData();
    void unreadableContainer();
    void throughTheWorker();
};

// STEP: x = 0 until t = 1, then 2 (Assimp alone would give 1 at t = 0.5).
void TestGltfChannels::stepHoldsUntilTheNextKey() {
    QTemporaryDir dir;
    core::Report report;
    const auto s = import::importScene(writeEmbedded(dir).toStdString(), {}, report);
    QVERIFY2(s && s->character, report.text().c_str());
    QVERIFY2(!report.hasWarnings(), report.text().c_str());
    const core::Animation* clip = clipNamed(*s, "step");
    QVERIFY(clip);
    QVERIFY(near(poseAt(*clip, 0.5).positions[0], glm::vec3(0, 0, 0)));
    QVERIFY(near(poseAt(*clip, 0.99).positions[0], glm::vec3(0, 0, 0)));
    QVERIFY(near(poseAt(*clip, 1.0).positions[0], glm::vec3(2, 0, 0)));
    const import::ClipReport& r = s->report.clips[0];
    QCOMPARE(r.stepChannels, 1);
    QCOMPARE(r.channelsReadFromFile, 1);
    const std::vector<glm::vec3> v = deform("cpu-lbs-palette", *s->character, poseAt(*clip, 0.5));
    QVERIFY(!v.empty() && near(v[0], glm::vec3(0, 0.5f, 0)));
}

void TestGltfChannels::cubicSplineUsesTangents_data() {
    QTest::addColumn<int>("container");  // 0 data URI, 1 external .bin, 2 .glb
    QTest::newRow("data-uri") << 0;
    QTest::newRow("external-bin") << 1;
    QTest::newRow("glb") << 2;
}

// Translation, keys at 0 and 2 s: p0 = 0, out-tangent 3/s, p1 = 1, in-tangent 0. With the
// interval 2 s, m0 = 6, m1 = 0, and p(u) = h00 p0 + h10 m0 + h01 p1 + h11 m1:
//   u = 0.25 (t = 0.5): h10 = 0.140625, h01 = 0.15625  ->  x = 0.84375 + 0.15625 = 1.0
//   u = 0.5  (t = 1.0): h10 = 0.125,    h01 = 0.5      ->  x = 0.75 + 0.5 = 1.25
// Rotation of the child, 0 to 90 degrees about z with zero tangents: q(u) = normalize(h00 q0
// + h01 q1), at u = 0.25 an angle of 2 atan2(h01 sin45, h00 + h01 cos45) with h00 = 0.84375
// (13.2 degrees; slerp would give 22.5), at u = 0.5 exactly 45.
void TestGltfChannels::cubicSplineUsesTangents() {
    QFETCH(int, container);
    QTemporaryDir dir;
    const QString path = container == 0   ? writeEmbedded(dir)
                         : container == 1 ? writeExternal(dir)
                                          : writeGlb(dir);
    core::Report report;
    const auto s = import::importScene(path.toStdString(), {}, report);
    QVERIFY2(s && s->character, report.text().c_str());
    QVERIFY2(!report.hasWarnings(), report.text().c_str());
    const core::Animation* clip = clipNamed(*s, "cubic");
    QVERIFY(clip);
    QCOMPARE(s->report.clips[1].cubicSplineChannels, 2);
    QVERIFY(near(poseAt(*clip, 0.5).positions[0], glm::vec3(1.0f, 0, 0)));
    QVERIFY(near(poseAt(*clip, 1.0).positions[0], glm::vec3(1.25f, 0, 0)));
    const double angle = 2.0 * std::atan2(0.15625 * kS, 0.84375 + 0.15625 * kS);
    const core::Pose p = poseAt(*clip, 0.5);
    QVERIFY2(std::abs(glm::angle(p.orientations[1]) - angle) < 1e-6,
             qPrintable(QString::number(glm::angle(p.orientations[1]))));
    QVERIFY(std::abs(glm::angle(poseAt(*clip, 1.0).orientations[1]) - M_PI / 4) < 1e-6);
    // B sits 0.5 above the child, which sits at hip + (0, 1, 0) = (1, 1, 0).
    const glm::vec3 b(1.0 - 0.5 * std::sin(angle), 1.0 + 0.5 * std::cos(angle), 0.0);
    for (const char* backend : {"cpu-lbs-palette", "cpu-dqs"}) {
        const std::vector<glm::vec3> v = deform(backend, *s->character, p);
        QVERIFY2(!v.empty() && near(v[1], b, 1e-5f), backend);
    }
}

// Scale keys 1 -> 2 (hip, uniform) and (1, 1, 1) -> (1, 3, 1) (child): at t = 0.5 the hip
// scales by 1.5 and the child's world scale is diag(1.5, 3, 1.5). So A = 1.5 (0, 0.5, 0),
// the child sits at 1.5 (0, 1, 0), B = (0, 1.5, 0) + diag(1.5, 3, 1.5) (0, 0.5, 0) =
// (0, 3, 0) and C = (0, 1.5, 0) + diag(...) (1, 0, 0) = (1.5, 1.5, 0). Seed-formula
// backends refuse the clip.
void TestGltfChannels::scaleReachesPaletteAndDqs() {
    QTemporaryDir dir;
    core::Report report;
    const auto s = import::importScene(writeEmbedded(dir).toStdString(), {}, report);
    QVERIFY2(s && s->character, report.text().c_str());
    const core::Animation* clip = clipNamed(*s, "scale");
    QVERIFY(clip && clip->hasScale());
    const import::ClipReport& r = s->report.clips[2];
    QCOMPARE(r.scaledNodes, 2);
    QCOMPARE(r.firstScaledNode, std::string("hip"));
    QVERIFY(r.nonUniformScale);
    QCOMPARE(r.channelsReadFromFile, 0);  // LINEAR float samplers: Assimp's keys
    const core::Pose p = poseAt(*clip, 0.5);
    QVERIFY(p.hasScale());
    for (int c = 0; c < 3; ++c) {
        glm::vec3 axis(0.0f);
        axis[c] = 1.0f;
        QVERIFY(near(p.scales[0][c], 1.5f * axis));
        QVERIFY(near(p.scales[1][c], (c == 1 ? 3.0f : 1.5f) * axis));
    }
    for (const char* backend : {"cpu-lbs-palette", "cpu-dqs"}) {
        const std::vector<glm::vec3> v = deform(backend, *s->character, p);
        QVERIFY2(v.size() == 3, backend);
        QVERIFY2(near(v[0], {0, 0.75f, 0}, 1e-5f) && near(v[1], {0, 3, 0}, 1e-5f) &&
                     near(v[2], {1.5f, 1.5f, 0}, 1e-5f),
                 backend);
    }
    core::Report refused;
    QVERIFY(!core::acceptsClip(core::kLbsSeedMethod, *s->character, *clip, refused));
}

// Rotation output as normalised SHORT (0, 0, 23170, 23170) / 32767: 90 degrees about z at
// t = 1, 45 at t = 0.5 (slerp); B = (0, 1, 0) + (-0.5, 0, 0) at t = 1. Assimp alone copies
// the integers' bytes as floats.
void TestGltfChannels::normalisedShortRotations() {
    QTemporaryDir dir;
    core::Report report;
    const auto s = import::importScene(writeEmbedded(dir).toStdString(), {}, report);
    QVERIFY2(s && s->character, report.text().c_str());
    const core::Animation* clip = clipNamed(*s, "short");
    QVERIFY(clip);
    QCOMPARE(s->report.clips[3].channelsReadFromFile, 1);
    QVERIFY(std::abs(glm::angle(poseAt(*clip, 1.0).orientations[1]) - M_PI / 2) < 1e-4);
    QVERIFY(std::abs(glm::angle(poseAt(*clip, 0.5).orientations[1]) - M_PI / 4) < 1e-4);
    const std::vector<glm::vec3> v = deform("cpu-lbs-palette", *s->character, poseAt(*clip, 1.0));
    QVERIFY(!v.empty() && near(v[1], {-0.5f, 1, 0}, 1e-4f));
}

// A CUBICSPLINE output with 5 values for 2 keys (6 needed): not read, one warning, and the
// clip keeps Assimp's keys (the values 0 and 1, linear: x = 0.5 at t = 1).
void TestGltfChannels::brokenSamplerKeepsAssimpsKeys() {
    QTemporaryDir dir;
    core::Report report;
    const auto s = import::importScene(writeEmbedded(dir, true).toStdString(), {}, report);
    QVERIFY2(s && s->character, report.text().c_str());
    QVERIFY2(QString::fromStdString(report.text())
                 .contains("cannot be read from the file (first: animation 1 'cubic', "
                           "channel 0 (node 'hip', translation): output has 5 values, "
                           "expected 6)"),
             report.text().c_str());
    const core::Animation* clip = clipNamed(*s, "cubic");
    QVERIFY(clip);
    QVERIFY(near(poseAt(*clip, 1.0).positions[0], glm::vec3(0.5f, 0, 0)));
    QCOMPARE(s->report.clips[1].cubicSplineChannels, 1);  // the rotation is still read
}

// The reader on its own, on one STEP channel whose data are damaged one way per row: every
// check answers with a problem (one warning, the channel left out) and nothing is read out
// of bounds (the ASan build runs this too). Times: accessor 0 (2 floats, bytes 0-7);
// values: accessor 1 (2 VEC3, bytes 8-31).
void TestGltfChannels::hostileSamplerData_data() {
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<QString>("problem");
    QTest::newRow("intact") << QByteArray() << QByteArray() << QString();
    QTest::newRow("count-1e18") << QByteArray("\"count\": 2, \"type\": \"VEC3\"")
                                << QByteArray("\"count\": 1000000000000000000, \"type\": \"VEC3\"")
                                << "do not fit";
    QTest::newRow("offset-2^63") << QByteArray(
                                        "\"componentType\": 5126, \"count\": 2, \"type\": \"VEC3\"")
                                 << QByteArray(
                                        "\"byteOffset\": 9223372036854775808, \"componentType\": "
                                        "5126, \"count\": 2, \"type\": \"VEC3\"")
                                 << "do not fit";
    QTest::newRow("view-out-of-range")
        << QByteArray("\"bufferView\": 1") << QByteArray("\"bufferView\": 99") << "is invalid";
    QTest::newRow("view-past-buffer")
        << QByteArray("\"byteOffset\": 8, \"byteLength\": 24")
        << QByteArray("\"byteOffset\": 8, \"byteLength\": 25") << "do not fit";
    QTest::newRow("stride-too-small")
        << QByteArray("\"byteLength\": 24}") << QByteArray("\"byteLength\": 24, \"byteStride\": 4}")
        << "do not fit";
    QTest::newRow("buffer-short") << QByteArray("\"byteLength\": 32")
                                  << QByteArray("\"byteLength\": 64") << "holds 32 bytes";
    QTest::newRow("not-base64") << QByteArray(";base64,") << QByteArray(";base64,@@")
                                << "not base64";
    QTest::newRow("other-scheme") << QByteArray("data:application/octet-stream;base64,")
                                  << QByteArray("http://example.invalid/") << "URI scheme";
    QTest::newRow("sampler-missing")
        << QByteArray("\"sampler\": 0") << QByteArray("\"sampler\": 7") << "invalid";
    QTest::newRow("unknown-interpolation")
        << QByteArray("\"STEP\"") << QByteArray("\"SMOOTH\"") << "invalid";
    QTest::newRow("sparse") << QByteArray("\"bufferView\": 1,")
                            << QByteArray("\"bufferView\": 1, \"sparse\": {},") << "sparse";
    QTest::newRow("int-translation")
        << QByteArray("\"bufferView\": 1, \"componentType\": 5126")
        << QByteArray("\"bufferView\": 1, \"componentType\": 5123") << "VEC3 FLOAT";
}

void TestGltfChannels::hostileSamplerData() {
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(QString, problem);
    QByteArray bin;
    for (float f : {0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 2.0f, 0.0f, 0.0f})
        bin.append(reinterpret_cast<const char*>(&f), 4);
    QByteArray json = R"({"asset": {"version": "2.0"}, "nodes": [{"name": "hip"}],
 "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": "STEP"}],
                 "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}],
 "buffers": [{"byteLength": 32, "uri": "data:application/octet-stream;base64,BIN"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8}, {"buffer": 0, "byteOffset": 8, "byteLength": 24}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR"},
               {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}]})";
    json.replace("BIN", bin.toBase64());
    if (!from.isEmpty()) {
        QVERIFY2(json.contains(from), from.constData());
        json.replace(json.lastIndexOf(from), from.size(), to);
    }
    QTemporaryDir dir;
    QVERIFY(writeFile(dir.filePath("hostile.gltf"), json));
    core::Report report;
    const auto channels = import::internal::readGltfChannels(
        dir.filePath("hostile.gltf").toStdString(), report, "hostile.gltf");
    QVERIFY(channels && channels->size() == 1);
    if (problem.isEmpty()) {
        QCOMPARE((*channels)[0].size(), size_t(1));
        QCOMPARE((*channels)[0][0].vector.values[1], glm::dvec3(2, 0, 0));
        QVERIFY(!report.hasWarnings());
        return;
    }
    QVERIFY((*channels)[0].empty());
    QVERIFY2(QString::fromStdString(report.text()).contains(problem), report.text().c_str());
}

// Not a glTF container at all: one warning, no channels (the clip keeps Assimp's keys).
void TestGltfChannels::unreadableContainer() {
    QTemporaryDir dir;
    for (const QByteArray& bytes :
         {QByteArray("{\"asset\": "), QByteArray("glTF\x02\0\0\0\xff\xff\xff\xff", 12)}) {
        QVERIFY(writeFile(dir.filePath("broken.glb"), bytes));
        core::Report report;
        QVERIFY(!import::internal::readGltfChannels(dir.filePath("broken.glb").toStdString(),
                                                    report, "broken.glb"));
        QVERIFY2(QString::fromStdString(report.text()).contains("cannot be read"),
                 report.text().c_str());
    }
}

// The worker's archive carries the channels bit for bit: interpolation, times, values
// and tangents, rest transforms, the bind pose.
void TestGltfChannels::throughTheWorker() {
    QTemporaryDir dir;
    const std::string path = writeEmbedded(dir).toStdString();
    core::Report a, b;
    const auto here = import::importScene(path, {}, a);
    import::WorkerOptions w;
    w.worker = SKIN_IMPORT_WORKER;
    const auto there = import::importSceneIsolated(path, {}, b, w);
    QVERIFY2(here && there, b.text().c_str());
    QVERIFY(here->character->bindPose == there->character->bindPose);
    QCOMPARE(there->clips.size(), here->clips.size());
    for (size_t i = 0; i < here->clips.size(); ++i) {
        const core::RawClip x = here->clips[i].toRawClip(), y = there->clips[i].toRawClip();
        QCOMPARE(y.name, x.name);
        QCOMPARE(y.duration, x.duration);
        QCOMPARE(y.keyRate, x.keyRate);
        QCOMPARE(y.ticksPerSecond, x.ticksPerSecond);
        QCOMPARE(y.jointNodes, x.jointNodes);
        QCOMPARE(y.nodes.size(), x.nodes.size());
        for (size_t n = 0; n < x.nodes.size(); ++n) {
            QCOMPARE(y.nodes[n].name, x.nodes[n].name);
            QCOMPARE(y.nodes[n].parent, x.nodes[n].parent);
            QVERIFY(y.nodes[n].rest == x.nodes[n].rest);
            QVERIFY(y.nodes[n].translation == x.nodes[n].translation);
            QVERIFY(y.nodes[n].rotation == x.nodes[n].rotation);
            QVERIFY(y.nodes[n].scale == x.nodes[n].scale);
        }
    }
    QCOMPARE(import::formatImportReport(there->report), import::formatImportReport(here->report));
}

QTEST_APPLESS_MAIN(TestGltfChannels)
#include "tst_gltf_channels.moc"
