// Forcing the SIMD target by name (core/simd/kernel_target.h): every supported name,
// spelled in any case, reaches the dispatcher and the backends; unknown names are refused
// with the available ones listed and change nothing; SKINSPECT_SIMD does the same.

#include <QtTest>

#include <cstdlib>
#include <memory>

#include "core/simd/kernel_target.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning_backend.h"

using namespace core;

class TestKernelTarget : public QObject {
    Q_OBJECT
private slots:
    void cleanup();
    void unknownNamesAreRefusedAndChangeNothing_data();
    void unknownNamesAreRefusedAndChangeNothing();
    void everySupportedNameIsForcedInAnyCase();
    void namesListedWhateverIsForced();
    void resetGoesBackToTheBest();
    void environmentVariable();
};

void TestKernelTarget::cleanup() {
    simd::resetKernelTarget();
    unsetenv(simd::kKernelTargetVariable);
}

void TestKernelTarget::unknownNamesAreRefusedAndChangeNothing_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("made up") << "AVX9";
    QTest::newRow("empty") << "";
    QTest::newRow("prefix") << "AVX";
    QTest::newRow("trailing space") << "AVX2 ";
    QTest::newRow("not x86") << "NEON";
}

void TestKernelTarget::unknownNamesAreRefusedAndChangeNothing() {
    QFETCH(QString, name);
    const std::vector<std::string> names = simd::supportedKernelTargetNames();
    QVERIFY(!names.empty());
    // Something forced first: a refused name must leave it in force.
    const std::string last = names.back();
    QVERIFY(simd::forceKernelTarget(last, nullptr));
    std::string error;
    QVERIFY(!simd::forceKernelTarget(name.toStdString(), &error));
    QVERIFY2(error.find("'" + name.toStdString() + "'") != std::string::npos, error.c_str());
    for (const std::string& n : names) QVERIFY2(error.find(n) != std::string::npos, error.c_str());
    QCOMPARE(simd::dispatchedTargetName(), last);
    QCOMPARE(simd::forcedKernelTarget(), last);
    QVERIFY(!simd::forceKernelTarget(name.toStdString(), nullptr));  // no error text asked for
}

void TestKernelTarget::everySupportedNameIsForcedInAnyCase() {
    BackendRegistry registry;
    registerCpuBackends(registry);
    const std::unique_ptr<SkinningBackend> palette = registry.create("cpu-lbs-palette");
    for (const std::string& name : simd::supportedKernelTargetNames()) {
        const QString lower = QString::fromStdString(name).toLower();
        QVERIFY2(simd::forceKernelTarget(lower.toStdString(), nullptr), qPrintable(lower));
        QCOMPARE(simd::dispatchedTargetName(), name);
        QCOMPARE(simd::forcedKernelTarget(), name);  // Highway's spelling, not the input's
        QCOMPARE(palette->simdTarget(), name);       // what the backends run and report
        QCOMPARE(simd::availableKernelTargets().size(), size_t(1));
    }
}

void TestKernelTarget::namesListedWhateverIsForced() {
    std::vector<std::string> expected;
    for (const simd::KernelTarget& t : simd::availableKernelTargets()) expected.push_back(t.name);
    QVERIFY(!expected.empty());
    QCOMPARE(simd::supportedKernelTargetNames(), expected);
    QVERIFY(simd::forceKernelTarget(expected.back(), nullptr));
    QCOMPARE(simd::supportedKernelTargetNames(), expected);
    QCOMPARE(simd::dispatchedTargetName(), expected.back());  // listing does not un-force
}

void TestKernelTarget::resetGoesBackToTheBest() {
    const std::vector<std::string> names = simd::supportedKernelTargetNames();
    QVERIFY(simd::forceKernelTarget(names.back(), nullptr));
    simd::resetKernelTarget();
    QCOMPARE(simd::forcedKernelTarget(), std::string());
    QCOMPARE(simd::dispatchedTargetName(), names.front());
    QCOMPARE(simd::availableKernelTargets().size(), names.size());
}

void TestKernelTarget::environmentVariable() {
    const std::vector<std::string> names = simd::supportedKernelTargetNames();
    std::string error;
    unsetenv(simd::kKernelTargetVariable);
    QVERIFY(simd::applyKernelTargetFromEnvironment(&error));
    QCOMPARE(simd::forcedKernelTarget(), std::string());
    setenv(simd::kKernelTargetVariable, "", 1);  // empty: as unset
    QVERIFY(simd::applyKernelTargetFromEnvironment(&error));
    QCOMPARE(simd::dispatchedTargetName(), names.front());

    setenv(simd::kKernelTargetVariable,
           QString::fromStdString(names.back()).toLower().toUtf8().constData(), 1);
    QVERIFY(simd::applyKernelTargetFromEnvironment(&error));
    QCOMPARE(simd::dispatchedTargetName(), names.back());

    simd::resetKernelTarget();
    setenv(simd::kKernelTargetVariable, "bogus", 1);
    QVERIFY(!simd::applyKernelTargetFromEnvironment(&error));
    QVERIFY2(error.find("SKINSPECT_SIMD") != std::string::npos, error.c_str());
    QVERIFY2(error.find("'bogus'") != std::string::npos, error.c_str());
    QVERIFY2(error.find(names.front()) != std::string::npos, error.c_str());
    QCOMPARE(simd::dispatchedTargetName(), names.front());  // the best stays
}

QTEST_APPLESS_MAIN(TestKernelTarget)
#include "tst_kernel_target.moc"
