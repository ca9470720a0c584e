// The influence-count paths of the CPU linear blend backends (cpu-lbs-palette, cpu-lbs-seed
// and their influencePaths=false variants, with the scalar backends of both methods beside
// them), through the public backend API only: on characters whose vertices mix 1..4 (Packed4)
// and 1..8 (Wide) non-zero influences in shuffled order with zero-weight padding, at odd
// group sizes and on meshes large enough for two threads, under every kernel target this
// machine runs, against the method module's double-precision reference, vertex by vertex.
// Unnormalised normals: tst_influence_paths_normals.cpp.

#include <QtTest>

#include "influence_fixture.h"

using namespace core;
using influence::MeshSpec;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct MeshCase {
    QString name;
    MeshSpec spec;
};

MeshSpec packed() {
    return {};
}
MeshSpec wide() {
    MeshSpec s;
    s.maxCount = 8;
    s.slotCount = 8;
    return s;
}

// Vertex counts and group sizes around SIMD widths and thread ranges, a count with exactly
// one vertex (last in the mesh), Wide by influence count and by joint count, and 10,000+
// vertices so that two threads split the mesh.
std::vector<MeshCase> meshCases() {
    std::vector<MeshCase> cases;
    auto add = [&](const QString& name, MeshSpec s) { cases.push_back({name, std::move(s)}); };
    for (int n : {1, 3, 5, 7, 63, 65, 1023, 1025, 4097}) {
        MeshSpec s = packed();
        s.randomVertices = n;
        add(QString("packed/vertices-%1").arg(n), s);
    }
    const std::vector<std::vector<int>> packedGroups = {
        {1, 3, 5, 7}, {63, 65, 1023, 1025}, {4097, 1, 7, 63}, {0, 0, 0, 7}};
    for (const std::vector<int>& g : packedGroups) {
        MeshSpec s = packed();
        s.groups = g;
        add(QString("packed/groups-%1-%2-%3-%4").arg(g[0]).arg(g[1]).arg(g[2]).arg(g[3]), s);
    }
    MeshSpec s = packed();
    s.groups = {65, 63, 0, 1025};
    s.tail = {3};
    add("packed/single-3-at-end", s);
    s.groups = {0, 64, 64, 64};
    s.tail = {1};
    add("packed/single-1-at-end", s);
    s.slotCount = 6;
    s.groups = {5, 63, 65, 7};
    s.tail = {};
    add("packed/6-slots", s);
    for (int n : {1, 7, 65, 1025}) {
        s = wide();
        s.randomVertices = n - 1;
        s.tail = {5};  // at least one vertex with more than 4 influences: the Wide layout
        add(QString("wide/vertices-%1").arg(n), s);
    }
    s = wide();
    s.groups = {1, 3, 5, 7, 63, 65, 1023, 1025};
    add("wide/groups-1-3-5-7-63-65-1023-1025", s);
    s.groups = {64, 64, 64, 64, 64, 64, 64, 0};
    s.tail = {8};
    add("wide/single-8-at-end", s);
    s.groups = {7, 0, 0, 63, 0, 0, 0, 65};
    s.tail = {5};
    add("wide/single-5-at-end", s);
    s = wide();
    s.slotCount = 10;
    s.randomVertices = 1025;
    add("wide/10-slots", s);
    s = packed();
    s.joints = 300;  // more than 256 joints: Wide with at most 4 influences
    s.groups = {5, 63, 1, 1025};
    add("wide-joints/groups-5-63-1-1025", s);
    s = packed();
    s.randomVertices = 12289;
    add("large/packed-12289", s);
    s = wide();
    s.randomVertices = 10007;
    add("large/wide-10007", s);
    return cases;
}

const std::vector<MeshCase>& meshes() {
    static const std::vector<MeshCase> cases = meshCases();
    return cases;
}

std::vector<glm::vec3> nanFilled(const Character& c) {
    return std::vector<glm::vec3>(static_cast<size_t>(c.mesh.vertexCount()), glm::vec3(kNaN));
}

// Skins `pose` into NaN-filled outputs, with and without normals, and compares every vertex
// with `ref`.
QString skinMatches(SkinningBackend& b, const Character& c, const Pose& pose,
                    const influence::Reference& ref) {
    std::vector<glm::vec3> positions = nanFilled(c), normals = nanFilled(c);
    if (!b.skin(pose, positions, normals)) return "skin() returned false";
    const double tolerance = 1e-5 * influence::modelSize(c);
    QString error = influence::compareWithReference(c, ref, positions, normals, tolerance);
    if (!error.isEmpty()) return error;
    positions = nanFilled(c);
    if (!b.skin(pose, positions, {})) return "skin() without normals returned false";
    error = influence::compareWithReference(c, ref, positions, {}, tolerance);
    return error.isEmpty() ? error : "without normals: " + error;
}

void addBackendRows(const std::vector<MeshCase>& cases) {
    QTest::addColumn<int>("backend");
    QTest::addColumn<int>("mesh");
    for (size_t b = 0; b < influence::backends().size(); ++b)
        for (size_t m = 0; m < cases.size(); ++m)
            QTest::addRow("%s/%s", influence::backends()[b].label, qPrintable(cases[m].name))
                << int(b) << int(m);
}

std::vector<MeshCase> tinyCases() {
    MeshSpec p = packed(), w = wide();
    p.tinyWeights = w.tinyWeights = true;
    p.groups = {65, 63, 1023, 7};
    w.groups = {7, 5, 63, 65, 3, 1, 1023, 1};
    return {{"packed", p}, {"wide", w}};
}

}  // namespace

class TestInfluencePaths : public QObject {
    Q_OBJECT
private slots:
    void refusesBadCalls_data();
    void refusesBadCalls();
    void matchesReference_data();
    void matchesReference();
    void tinyWeightsCount_data();
    void tinyWeightsCount();
    void pathsAgreeWithPadded_data();
    void pathsAgreeWithPadded();
    void deformInPlaceThenSkin_data();
    void deformInPlaceThenSkin();
};

void TestInfluencePaths::refusesBadCalls_data() {
    QTest::addColumn<int>("backend");
    QTest::addColumn<QString>("problem");
    for (size_t b = 0; b < influence::backends().size(); ++b)
        for (const char* problem :
             {"not-prepared", "pose-too-small", "pose-too-large", "positions-too-small",
              "positions-too-large", "normals-too-small", "normals-too-large"})
            QTest::addRow("%s/%s", influence::backends()[b].label, problem) << int(b) << problem;
}

// False and nothing written (every entry keeps its sentinel), for both normal lengths;
// deformInPlace() refuses an unprepared backend and a pose of the wrong size.
void TestInfluencePaths::refusesBadCalls() {
    QFETCH(int, backend);
    QFETCH(QString, problem);
    MeshSpec spec = wide();
    spec.groups = {5, 6, 7, 8, 9, 10, 11, 12};
    const Character c = influence::mixedCharacter(spec, 3);
    std::unique_ptr<SkinningBackend> b = influence::backends()[size_t(backend)].make();
    Report report;
    if (problem != "not-prepared") QVERIFY2(b->prepare(c, report), report.text().c_str());
    const size_t n = size_t(c.mesh.vertexCount());
    Pose pose = c.bindPose;
    if (problem == "pose-too-small") pose.resize(c.skeleton.jointCount() - 1);
    if (problem == "pose-too-large") pose.resize(c.skeleton.jointCount() + 1);
    const glm::vec3 sentinel(42.0f);
    std::vector<glm::vec3> positions(n, sentinel), normals(n, sentinel);
    if (problem == "positions-too-small") positions.resize(n - 1);
    if (problem == "positions-too-large") positions.resize(n + 1, sentinel);
    if (problem == "normals-too-small") normals.resize(n - 1);
    if (problem == "normals-too-large") normals.resize(n + 1, sentinel);
    QVERIFY(!b->skin(pose, positions, normals));
    QVERIFY(!b->skin(pose, positions, normals, NormalLength::Unnormalised));
    if (problem == "not-prepared" || problem.startsWith("pose")) {
        QVERIFY(!b->skin(pose, positions, {}));
        QVERIFY(!b->deformInPlace(pose, true));
        QVERIFY(!b->deformInPlace(pose, false, NormalLength::Unit));
    }
    for (const glm::vec3& p : positions) QCOMPARE(p, sentinel);
    for (const glm::vec3& nrm : normals) QCOMPARE(nrm, sentinel);
}

void TestInfluencePaths::matchesReference_data() {
    addBackendRows(meshes());
}

// Every vertex against its own reference: bind positions are distinct and the posed
// references more than four tolerances apart (checked), so an output written to another
// vertex's index fails, and NaN-filled outputs show any vertex left unwritten.
void TestInfluencePaths::matchesReference() {
    QFETCH(int, backend);
    QFETCH(int, mesh);
    const influence::BackendKind& kind = influence::backends()[size_t(backend)];
    const Character c =
        influence::mixedCharacter(meshes()[size_t(mesh)].spec, 100u + unsigned(mesh));
    std::mt19937 rng(7u + unsigned(mesh));
    const Pose poses[] = {influence::nearPose(rng, c.bindPose),
                          influence::nearPose(rng, c.bindPose)};
    std::vector<influence::Reference> refs;
    for (const Pose& pose : poses) {
        refs.push_back(influence::reference(*kind.make(), c, pose));
        const double separation = influence::smallestSeparation(refs.back().positions);
        QVERIFY2(separation > 4e-5 * influence::modelSize(c),
                 qPrintable(QString("references only %1 apart").arg(separation)));
    }
    const QString error = influence::forEachConfiguration(kind, c, [&](SkinningBackend& b) {
        for (size_t p = 0; p < std::size(poses); ++p) {
            const QString e = skinMatches(b, c, poses[p], refs[p]);
            if (!e.isEmpty()) return QString("pose %1: %2").arg(p).arg(e);
        }
        return QString();
    });
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

void TestInfluencePaths::tinyWeightsCount_data() {
    addBackendRows(tinyCases());
}

// Influences of weight 1e-7 on a joint the pose moves 1e5 units shift their vertices by 1e-2
// (far above the tolerance): a partition that dropped them as zero would show.
void TestInfluencePaths::tinyWeightsCount() {
    QFETCH(int, backend);
    QFETCH(int, mesh);
    const influence::BackendKind& kind = influence::backends()[size_t(backend)];
    const MeshSpec spec = tinyCases()[size_t(mesh)].spec;
    const Character c = influence::mixedCharacter(spec, 55u + unsigned(mesh));
    std::mt19937 rng(5);
    const size_t far = size_t(influence::tinyJoint(spec));
    Pose pose = influence::nearPose(rng, c.bindPose), still = pose;
    pose.positions[far] = c.bindPose.positions[far] + glm::vec3(1e5f, 0.0f, 0.0f);
    still.positions[far] = c.bindPose.positions[far];
    still.orientations[far] = c.bindPose.orientations[far];
    const influence::Reference ref = influence::reference(*kind.make(), c, pose);
    const influence::Reference stillRef = influence::reference(*kind.make(), c, still);
    const double tolerance = 1e-5 * influence::modelSize(c);
    int tiny = 0;
    for (int v = 0; v < c.mesh.vertexCount(); ++v) {
        const std::span<const Influence> in = c.mesh.influences(v);
        if (std::none_of(in.begin(), in.end(),
                         [&](const Influence& k) { return k.joint == far && k.weight > 0.0f; }))
            continue;
        ++tiny;
        const double shift = glm::length(ref.positions[size_t(v)] - stillRef.positions[size_t(v)]);
        QVERIFY2(shift > 100.0 * tolerance, qPrintable(QString("vertex %1: %2").arg(v).arg(shift)));
    }
    QVERIFY(tiny > c.mesh.vertexCount() / 4);
    const QString error = influence::forEachConfiguration(
        kind, c, [&](SkinningBackend& b) { return skinMatches(b, c, pose, ref); });
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

void TestInfluencePaths::pathsAgreeWithPadded_data() {
    QTest::addColumn<QString>("method");
    QTest::addColumn<int>("mesh");
    for (const char* method : {"palette", "seed"})
        for (size_t m = 0; m < meshes().size(); ++m)
            QTest::addRow("%s/%s", method, qPrintable(meshes()[m].name)) << method << int(m);
}

// The registry's influence-path backend and its padded variant compute the same sums in
// float: they agree to float rounding (1e-6 x size), not just to the reference's tolerance.
void TestInfluencePaths::pathsAgreeWithPadded() {
    QFETCH(QString, method);
    QFETCH(int, mesh);
    const bool palette = method == "palette";
    const Character c =
        influence::mixedCharacter(meshes()[size_t(mesh)].spec, 100u + unsigned(mesh));
    std::mt19937 rng(11u + unsigned(mesh));
    const Pose pose = influence::nearPose(rng, c.bindPose);
    const double tolerance = 1e-6 * influence::modelSize(c);
    for (int threads : {1, 2}) {
        for (const simd::KernelTarget& t : simd::availableKernelTargets()) {
            simd::ScopedKernelTarget forced(t.bits);
            std::unique_ptr<SkinningBackend> paths =
                palette ? influence::fromRegistry("cpu-lbs-palette")
                        : influence::fromRegistry("cpu-lbs-seed");
            std::unique_ptr<SkinningBackend> padded =
                palette ? makeCpuLbsPaletteBackend(false) : makeCpuLbsSeedBackend(false);
            Report report;
            paths->setThreadCount(threads);
            padded->setThreadCount(threads);
            QVERIFY(paths->prepare(c, report) && padded->prepare(c, report));
            std::vector<glm::vec3> p0 = nanFilled(c), n0 = nanFilled(c), p1 = nanFilled(c),
                                   n1 = nanFilled(c);
            QVERIFY(paths->skin(pose, p0, n0) && padded->skin(pose, p1, n1));
            for (size_t v = 0; v < p0.size(); ++v) {
                const QString where = QString("%1 thread(s), %2, %3")
                                          .arg(threads)
                                          .arg(QString::fromStdString(t.name))
                                          .arg(influence::vertexName(c, v));
                QVERIFY2(glm::length(glm::dvec3(p0[v]) - glm::dvec3(p1[v])) <= tolerance,
                         qPrintable(where + ": " + influence::vec(p0[v]) + " vs " +
                                    influence::vec(p1[v])));
                QVERIFY2(glm::length(glm::dvec3(n0[v]) - glm::dvec3(n1[v])) <= 1e-6,
                         qPrintable(where + ": normal " + influence::vec(n0[v]) + " vs " +
                                    influence::vec(n1[v])));
            }
        }
    }
}

void TestInfluencePaths::deformInPlaceThenSkin_data() {
    QTest::addColumn<int>("backend");
    QTest::addColumn<int>("mesh");
    for (size_t b = 0; b < influence::backends().size(); ++b)
        for (size_t m = 0; m < meshes().size(); ++m)
            for (const char* name :
                 {"packed/groups-63-65-1023-1025", "wide/single-5-at-end", "large/wide-10007"})
                if (meshes()[m].name == name)
                    QTest::addRow("%s/%s", influence::backends()[b].label, name)
                        << int(b) << int(m);
}

// deformInPlace() has no output to read: it must succeed in every form, and skin() between
// and after such calls still match the reference (the in-place buffers do not leak into
// the caller's outputs or state).
void TestInfluencePaths::deformInPlaceThenSkin() {
    QFETCH(int, backend);
    QFETCH(int, mesh);
    const influence::BackendKind& kind = influence::backends()[size_t(backend)];
    const Character c =
        influence::mixedCharacter(meshes()[size_t(mesh)].spec, 100u + unsigned(mesh));
    std::mt19937 rng(13);
    const Pose a = influence::nearPose(rng, c.bindPose), b = influence::nearPose(rng, c.bindPose);
    const influence::Reference refA = influence::reference(*kind.make(), c, a);
    const influence::Reference refB = influence::reference(*kind.make(), c, b);
    const QString error = influence::forEachConfiguration(kind, c, [&](SkinningBackend& s) {
        if (!s.deformInPlace(a, true)) return QString("deformInPlace(a, true) failed");
        if (!s.deformInPlace(a, false)) return QString("deformInPlace(a, false) failed");
        if (!s.deformInPlace(a, true, NormalLength::Unit))
            return QString("deformInPlace(a, true, Unit) failed");
        QString e = skinMatches(s, c, b, refB);
        if (!e.isEmpty()) return "skin(b) after deformInPlace(a): " + e;
        if (!s.deformInPlace(b, true)) return QString("deformInPlace(b, true) failed");
        e = skinMatches(s, c, a, refA);
        return e.isEmpty() ? e : "skin(a) after deformInPlace(b): " + e;
    });
    QVERIFY2(error.isEmpty(), qPrintable(error));
}

QTEST_APPLESS_MAIN(TestInfluencePaths)
#include "tst_influence_paths.moc"
