#pragma once
// Fakes for the benchmark runner's tests (tst_benchmark_runner.cpp): a backend that deforms
// nothing and counts what it is asked, a machine with a known bandwidth, a small config.

#include <memory>
#include <string>
#include <vector>

#include "core/benchmark_runner.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"

namespace bench_fakes {

using namespace core;

// What the fake backends saw, shared by every instance of one registry.
struct FakeLog {
    int deformCalls = 0;
    int prepared = 0;
    bool lastWithNormals = true;
    NormalLength lastLength = NormalLength::Unit;
    int threadsAsked = -1;
};

// A backend that deforms nothing; it counts calls and can be told to fail.
class FakeBackend final : public SkinningBackend {
public:
    enum class Fail { Never, Prepare, Deform };
    FakeBackend(BackendInfo info, FakeLog& log, Fail fail)
        : m_info(std::move(info)), m_log(log), m_fail(fail) {}
    const BackendInfo& info() const override { return m_info; }
    bool prepare(const Character& character, Report& report) override {
        if (m_fail == Fail::Prepare) {
            report.error(character.name, 0, "fake refuses");
            return false;
        }
        ++m_log.prepared;
        m_joints = character.skeleton.jointCount();
        return true;
    }
    bool skin(const Pose&, std::span<glm::vec3>, std::span<glm::vec3>, NormalLength) override {
        return false;
    }
    bool deformInPlace(const Pose& pose, bool withNormals, NormalLength length) override {
        if (m_fail == Fail::Deform || pose.jointCount() != m_joints) return false;
        ++m_log.deformCalls;
        m_log.lastWithNormals = withNormals;
        m_log.lastLength = length;
        return true;
    }
    void setThreadCount(int threads) override {
        m_log.threadsAsked = threads;
        m_threads = threads;
    }
    int threadCount() const override { return m_threads; }
    std::size_t bytesPerVertex(bool withNormals) const override { return withNormals ? 100 : 40; }
    std::string simdTarget() const override { return "FAKE"; }

private:
    BackendInfo m_info;
    FakeLog& m_log;
    Fail m_fail;
    int m_joints = 0;
    int m_threads = 1;
};

inline void addFake(BackendRegistry& registry, const std::string& name, FakeLog& log,
                    FakeBackend::Fail fail = FakeBackend::Fail::Never) {
    BackendInfo info{name, name, &kLbsSeedMethod, SkinningDevice::Cpu, "fake"};
    registry.add(info,
                 [info, &log, fail] { return std::make_unique<FakeBackend>(info, log, fail); });
}

// 1e10 B/s with 1 thread (copyBytesPerSecond alone), nothing measured for other counts.
inline BenchMachine fakeMachine() {
    BenchMachine machine;
    machine.cpuModel = "Test CPU, 2 cores \"fast\"";
    machine.hardwareThreads = 2;
    machine.copyBytesPerSecond = 1.0e10;
    return machine;
}

inline BenchConfig smallConfig(std::vector<std::string> backends) {
    BenchConfig config;
    config.backends = std::move(backends);
    config.vertexCounts = {0};
    config.warmupFrames = 4;
    config.frames = 3;
    config.runs = 2;
    config.poseCount = 5;
    return config;
}

}  // namespace bench_fakes
