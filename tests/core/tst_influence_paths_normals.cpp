// Normals of the CPU linear blend backends (the influence-count paths, their padded variants
// and the scalar backends of both methods) in both NormalLength modes, on characters mixing
// influence counts (influence_fixture.h), under every kernel target and at 1 and 2 threads.
// NormalLength::Unnormalised: the direction is the reference's and the length that of the
// blend itself, computed here in double from the Pose independently of the core's helpers:
//   palette method  |sum_k w_k L_k n_bind|, L_k the 3x3 part of pose_j * inverse(bind_j),
//                   i.e. R(q_j) Scale_j R(q_bind,j)^T (scaled poses included);
//   seed method     |sum_k w_k R(q_j conj(q_bind,j)) n_bind| (rigid poses: the same matrix).
// NormalLength::Unit (also on scaled poses, where the blend is not unit): unit normals.

#include <QtTest>

#include "influence_fixture.h"

using namespace core;
using influence::MeshSpec;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct MeshCase {
    const char* name;
    MeshSpec spec;
};

MeshSpec spec(int maxCount, int joints, std::vector<int> groups, std::vector<int> tail = {},
              int randomVertices = 0) {
    MeshSpec s;
    s.maxCount = s.slotCount = maxCount;
    s.joints = joints;
    s.groups = std::move(groups);
    s.tail = std::move(tail);
    s.randomVertices = randomVertices;
    return s;
}

const std::vector<MeshCase>& meshes() {
    static const std::vector<MeshCase> cases = {
        {"packed/groups-63-65-1023-1025", spec(4, 12, {63, 65, 1023, 1025})},
        {"packed/single-3-at-end", spec(4, 12, {65, 63, 0, 7}, {3})},
        {"wide/groups-1-3-5-7-63-65-1023-1025", spec(8, 12, {1, 3, 5, 7, 63, 65, 1023, 1025})},
        {"wide/single-8-at-end", spec(8, 12, {64, 64, 64, 64, 64, 64, 64}, {8})},
        {"wide-joints/groups-5-63-1-1025", spec(4, 300, {5, 63, 1, 1025})},
        {"large/packed-12289", spec(4, 12, {}, {}, 12289)},
        {"large/wide-10007", spec(8, 12, {}, {}, 10007)},
    };
    return cases;
}

// R(q) of q normalised, column-major (m[column][row]), written out from the quaternion.
glm::dmat3 rotationMatrix(const glm::quat& qf) {
    const double len = std::sqrt(double(qf.w) * qf.w + double(qf.x) * qf.x + double(qf.y) * qf.y +
                                 double(qf.z) * qf.z);
    const double w = qf.w / len, x = qf.x / len, y = qf.y / len, z = qf.z / len;
    glm::dmat3 m;
    m[0] = {1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)};
    m[1] = {2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x)};
    m[2] = {2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)};
    return m;
}

// The 3x3 part of pose_j * inverse(bind_j) with pose_j = [R(q_j) Scale_j | p_j] and
// bind_j = [R(q_bind,j) | p_bind,j] (the bind pose has no scale: checked by the caller).
// For a rigid pose it is R(q_j) R(q_bind,j)^T = R(q_j conj(q_bind,j)), the seed's matrix.
glm::dmat3 linearPart(const Pose& bind, const Pose& pose, size_t j) {
    const glm::dmat3 scale(pose.scale(int(j)));
    return rotationMatrix(pose.orientations[j]) * scale *
           glm::transpose(rotationMatrix(bind.orientations[j]));
}

// |sum_k w_k L_k n_bind| of every vertex.
std::vector<double> blendLengths(const Character& c, const Pose& pose) {
    std::vector<glm::dmat3> l(size_t(c.skeleton.jointCount()));
    for (size_t j = 0; j < l.size(); ++j) l[j] = linearPart(c.bindPose, pose, j);
    std::vector<double> lengths;
    for (int v = 0; v < c.mesh.vertexCount(); ++v) {
        const glm::dvec3 nb(c.mesh.normals()[size_t(v)]);
        glm::dvec3 sum(0.0);
        for (const Influence& in : c.mesh.influences(v))
            sum += double(in.weight) * (l[in.joint] * nb);
        lengths.push_back(glm::length(sum));
    }
    return lengths;
}

struct Expected {
    influence::Reference ref;
    std::vector<double> lengths;  // of the Unnormalised normals
};

// Positions as the reference; normals of direction ref.normals and, for Unnormalised, of
// length e.lengths (relative 1e-5), for Unit of length 1. NaN fails.
QString checkNormals(const Character& c, const Expected& e, std::span<const glm::vec3> positions,
                     std::span<const glm::vec3> normals, NormalLength length) {
    const double tolerance = 1e-5 * influence::modelSize(c);
    QString error = influence::compareWithReference(c, e.ref, positions, {}, tolerance);
    if (!error.isEmpty()) return error;
    for (size_t v = 0; v < normals.size(); ++v) {
        const glm::dvec3 n(normals[v]);
        const double got = glm::length(n);
        const double want = length == NormalLength::Unit ? 1.0 : e.lengths[v];
        if (!(std::abs(got / want - 1.0) <= 1e-5))
            return influence::vertexName(c, v) +
                   QString(": |normal| %1, expected %2").arg(got, 0, 'g', 9).arg(want, 0, 'g', 9);
        if (!(glm::length(n / got - e.ref.normals[v]) <= 1e-5))
            return influence::vertexName(c, v) + ": direction " + influence::vec(n / got) +
                   ", reference " + influence::vec(e.ref.normals[v]);
    }
    return {};
}

}  // namespace

class TestInfluencePathsNormals : public QObject {
    Q_OBJECT
private slots:
    void unnormalisedRefusesBadSizes();
    void normalLengths_data();
    void normalLengths();
    void cancellingBlendsKeepTheBindNormal_data();
    void cancellingBlendsKeepTheBindNormal();
};

// The Unnormalised mode keeps skin()'s contract: wrong sizes give false and no writes.
void TestInfluencePathsNormals::unnormalisedRefusesBadSizes() {
    const Character c = influence::mixedCharacter(meshes()[3].spec, 9);  // wide/single-8-at-end
    const size_t n = size_t(c.mesh.vertexCount());
    for (const influence::BackendKind& kind : influence::backends()) {
        std::unique_ptr<SkinningBackend> b = kind.make();
        Report report;
        QVERIFY2(b->prepare(c, report), report.text().c_str());
        const glm::vec3 sentinel(42.0f);
        std::vector<glm::vec3> positions(n, sentinel), normals(n - 1, sentinel);
        QVERIFY(!b->skin(c.bindPose, positions, normals, NormalLength::Unnormalised));
        normals.resize(n + 1, sentinel);
        QVERIFY(!b->skin(c.bindPose, positions, normals, NormalLength::Unnormalised));
        for (const glm::vec3& p : positions) QCOMPARE(p, sentinel);
        for (const glm::vec3& nrm : normals) QCOMPARE(nrm, sentinel);
    }
}

void TestInfluencePathsNormals::normalLengths_data() {
    QTest::addColumn<int>("backend");
    QTest::addColumn<int>("mesh");
    QTest::addColumn<bool>("scaled");
    for (size_t b = 0; b < influence::backends().size(); ++b)
        for (size_t m = 0; m < meshes().size(); ++m)
            for (bool scaled : {false, true})
                if (!scaled || !influence::backends()[b].rigidOnly)  // the seed formula is rigid
                    QTest::addRow("%s/%s/%s", influence::backends()[b].label, meshes()[m].name,
                                  scaled ? "scaled" : "rigid")
                        << int(b) << int(m) << scaled;
}

void TestInfluencePathsNormals::normalLengths() {
    QFETCH(int, backend);
    QFETCH(int, mesh);
    QFETCH(bool, scaled);
    const influence::BackendKind& kind = influence::backends()[size_t(backend)];
    const Character c =
        influence::mixedCharacter(meshes()[size_t(mesh)].spec, 200u + unsigned(mesh));
    QVERIFY(!c.bindPose.hasScale());
    std::mt19937 rng(17u + unsigned(mesh));
    const Pose pose =
        scaled ? influence::scaledPose(rng, c.bindPose) : influence::nearPose(rng, c.bindPose);
    const Expected e{influence::reference(*kind.make(), c, pose), blendLengths(c, pose)};
    // Blends of differently turned joints are shorter than 1: unit normals would fail here.
    double offUnit = 0.0;
    for (double l : e.lengths) offUnit = std::max(offUnit, std::abs(l - 1.0));
    QVERIFY2(offUnit > 1e-2, qPrintable(QString("largest ||n| - 1| %1").arg(offUnit)));
    const QString error = influence::forEachConfiguration(kind, c, [&](SkinningBackend& b) {
        for (NormalLength length : {NormalLength::Unit, NormalLength::Unnormalised}) {
            std::vector<glm::vec3> positions(e.lengths.size(), glm::vec3(kNaN)),
                normals = positions;
            const bool done = length == NormalLength::Unit  // the 3-argument skin() means Unit
                                  ? b.skin(pose, positions, normals)
                                  : b.skin(pose, positions, normals, length);
            if (!done) return QString("skin() returned false");
            const QString err = checkNormals(c, e, positions, normals, length);
            if (!err.isEmpty()) return QString("%1 normals: %2").arg(toString(length)).arg(err);
        }
        return QString();
    });
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

void TestInfluencePathsNormals::cancellingBlendsKeepTheBindNormal_data() {
    QTest::addColumn<int>("backend");
    QTest::addColumn<int>("slotCount");
    for (size_t b = 0; b < influence::backends().size(); ++b)
        for (int slotCount : {4, 6})  // Packed4 and Wide
            QTest::addRow("%s/%d-slots", influence::backends()[b].label, slotCount)
                << int(b) << slotCount;
}

// 9000 isolated vertices (normal +Y, skinned_mesh.h; enough for two threads), in a repeating
// pattern of three kinds: half on joint 0 (unmoved) and half on joint 1 (turned 180 degrees
// about X, +Y -> -Y exactly), whose blended normal is exactly 0, so the unit normal is the
// bind normal; all on joint 2 (turned 30 degrees about Z); half on joints 0 and 2. The period
// of 7 puts the zero-length normals at every lane and every block and chunk position.
void TestInfluencePathsNormals::cancellingBlendsKeepTheBindNormal() {
    QFETCH(int, backend);
    QFETCH(int, slotCount);
    constexpr int kVertices = 9000;
    const auto kindOf = [](int v) { return v % 7 == 0 || v % 7 == 3 ? 0 : v % 7 < 3 ? 1 : 2; };
    const glm::vec3 joints[3] = {glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
                                 glm::vec3(1.0f, 0.0f, 0.0f)};
    RawMesh raw;
    raw.influencesPerVertex = slotCount;
    for (int v = 0; v < kVertices; ++v) {
        const glm::vec3 p(0.001f * float(v % 100), 0.5f + 0.001f * float(v / 100), -0.5f);
        raw.positions.push_back(p);
        raw.uvs.push_back({0.0f, 0.0f});
        const int kind = kindOf(v);
        const std::vector<std::pair<std::uint32_t, float>> used =
            kind == 0   ? std::vector<std::pair<std::uint32_t, float>>{{0, 0.5f}, {1, 0.5f}}
            : kind == 1 ? std::vector<std::pair<std::uint32_t, float>>{{2, 1.0f}}
                        : std::vector<std::pair<std::uint32_t, float>>{{0, 0.5f}, {2, 0.5f}};
        for (int k = 0; k < slotCount; ++k) {
            const auto [joint, weight] =
                k < int(used.size()) ? used[size_t(k)] : std::pair<std::uint32_t, float>{0, 0.0f};
            raw.influences.push_back({joint, weight, p - joints[joint]});
        }
    }
    Report report;
    std::optional<SkinnedMesh> mesh = buildMesh(std::move(raw), 3, report);
    QVERIFY2(mesh, report.text().c_str());
    Pose bind(3);
    bind.positions = {joints[0], joints[1], joints[2]};
    std::optional<Character> c =
        buildCharacter("cancelling", fixtures::chainSkeleton(3), std::move(*mesh), bind, report);
    QVERIFY2(c, report.text().c_str());
    const glm::dvec3 up(0.0, 1.0, 0.0);
    QCOMPARE(glm::dvec3(c->mesh.normals()[0]), up);
    Pose pose = bind;
    pose.orientations[1] = glm::quat(0.0f, 1.0f, 0.0f, 0.0f);  // w x y z: 180 degrees about X
    const double angle = std::numbers::pi / 6.0;
    pose.orientations[2] = glm::angleAxis(float(angle), glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::dvec3 turned(-std::sin(angle), std::cos(angle), 0.0);  // R_z(30) +Y
    const glm::dvec3 expected[3] = {up, turned, glm::normalize(up + turned)};
    const QString error = influence::forEachConfiguration(
        influence::backends()[size_t(backend)], *c, [&](SkinningBackend& b) {
            std::vector<glm::vec3> positions(kVertices, glm::vec3(kNaN)), normals = positions;
            if (!b.skin(pose, positions, normals, NormalLength::Unit))
                return QString("skin() returned false");
            for (int v = 0; v < kVertices; ++v) {
                const glm::dvec3 n(normals[size_t(v)]);
                if (!(glm::length(n - expected[kindOf(v)]) <= 1e-6))
                    return QString("vertex %1 (kind %2): unit normal %3, expected %4")
                        .arg(v)
                        .arg(kindOf(v))
                        .arg(influence::vec(n))
                        .arg(influence::vec(expected[kindOf(v)]));
            }
            if (!b.skin(pose, positions, normals, NormalLength::Unnormalised))
                return QString("skin() returned false");
            for (int v = 0; v < kVertices; v += 7)
                if (!(glm::length(glm::dvec3(normals[size_t(v)])) <= 1e-6))
                    return QString("vertex %1: unnormalised %2, expected 0")
                        .arg(v)
                        .arg(influence::vec(glm::dvec3(normals[size_t(v)])));
            return QString();
        });
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

QTEST_APPLESS_MAIN(TestInfluencePathsNormals)
#include "tst_influence_paths_normals.moc"
