// The GPU-free half of the conformance test (tests/render/tst_backend_conformance.cpp has
// every backend): every CPU backend the core registers, on random characters whose local
// positions agree with their bind pose (1 to 8 influences, 12 and 300 joints: both palette
// layouts, odd vertex counts), on the arm fixture and on the shipped character with two of
// its clips, against its method module's double-precision reference, at 1 and 2 threads.

#include <QtTest>
#include <random>

#include "conformance.h"
#include "core/io/animation_io.h"
#include "core/sampling.h"
#include "core/skinning_backend.h"
#include "test_config.h"
#include "test_fixtures.h"

using namespace core;

namespace {

const BackendRegistry& cpuBackends() {
    static const BackendRegistry registry = [] {
        BackendRegistry r;
        registerCpuBackends(r);
        return r;
    }();
    return registry;
}

void checkWithin(const conformance::Deviation& d, double size, const QString& where) {
    QVERIFY2(d.skinned, qPrintable(where + ": skin() failed"));
    QVERIFY2(d.position <= 1e-5 * size,
             qPrintable(where + QString(": position %1 x size").arg(d.position / size)));
    QVERIFY2(d.normal <= 1e-5, qPrintable(where + QString(": normal %1").arg(d.normal)));
    QVERIFY2(d.unitLength <= 1e-5, qPrintable(where + QString(": |n| - 1 = %1").arg(d.unitLength)));
}

}  // namespace

class TestCpuConformance : public QObject {
    Q_OBJECT
private slots:
    void randomCharacters_data();
    void randomCharacters();
    void shippedClips_data();
    void shippedClips();
};

void TestCpuConformance::randomCharacters_data() {
    QTest::addColumn<QString>("backend");
    QTest::addColumn<int>("influences");
    QTest::addColumn<int>("joints");
    for (const BackendInfo& info : cpuBackends().list())
        for (int influences : {1, 2, 3, 4, 8})
            for (int joints : {12, 300})
                QTest::addRow("%s/%d-influences/%d-joints", info.name.c_str(), influences, joints)
                    << QString::fromStdString(info.name) << influences << joints;
}

void TestCpuConformance::randomCharacters() {
    QFETCH(QString, backend);
    QFETCH(int, influences);
    QFETCH(int, joints);
    std::mt19937 rng(static_cast<unsigned>(influences * 1000 + joints));
    const Character c = fixtures::consistentCharacter(rng, 1001, joints, influences);
    for (int threads : {1, 2}) {
        auto b = cpuBackends().create(backend.toStdString());
        b->setThreadCount(threads);
        Report report;
        QVERIFY2(b->prepare(c, report), report.text().c_str());
        for (int trial = 0; trial < 3; ++trial)
            checkWithin(conformance::deviation(*b, c, fixtures::randomPose(rng, joints)),
                        c.mesh.size(), QString("%1 thread(s), pose %2").arg(threads).arg(trial));
    }
}

void TestCpuConformance::shippedClips_data() {
    QTest::addColumn<QString>("backend");
    for (const BackendInfo& info : cpuBackends().list())
        QTest::newRow(info.name.c_str()) << QString::fromStdString(info.name);
}

void TestCpuConformance::shippedClips() {
    QFETCH(QString, backend);
    const struct {
        const char* mesh;
        const char* clip;
    } cases[] = {
        {SKIN_TEST_DATA_DIR "/arm.basemesh", SKIN_TEST_DATA_DIR "/arm_bend.animation"},
        {SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh", SKIN_SHIPPED_DATA_DIR "/anim/walk.animation"},
        {SKIN_SHIPPED_DATA_DIR "/mesh/body.basemesh",
         SKIN_SHIPPED_DATA_DIR "/anim/twist.animation"}};
    for (const auto& k : cases) {
        Report report;
        std::optional<Character> c = loadCharacter(k.mesh, report);
        QVERIFY2(c, report.text().c_str());
        std::optional<Animation> clip =
            io::readAnimationFile(k.clip, c->skeleton.jointCount(), report);
        QVERIFY2(clip, report.text().c_str());
        auto b = cpuBackends().create(backend.toStdString());
        QVERIFY2(b->prepare(*c, report), report.text().c_str());
        Pose pose;
        for (double f : {0.0, 0.31, 0.5, 0.83}) {
            sample(*clip, f * clip->duration(true), {}, pose);
            checkWithin(conformance::deviation(*b, *c, pose), c->mesh.size(),
                        QString("%1 at %2").arg(QString::fromStdString(clip->name())).arg(f));
        }
    }
}

QTEST_APPLESS_MAIN(TestCpuConformance)
#include "tst_cpu_conformance.moc"
