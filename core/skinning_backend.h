#pragma once
// One interface for every way of deforming a character: method (a module of
// core/skinning/, method_module.h) x device (CPU, GPU). Backends are created by name from a
// BackendRegistry; the core registers its CPU backends, render/ adds the GPU ones to the
// same registry (render::allBackends() is the application's one registry). Each backend
// names its method module: its precondition, per-joint data and double-precision
// reference, which the conformance test compares every registered backend with.
//
// Lifecycle: prepare() once per character (load-time conversion; may allocate), then
// skin() per frame (no allocation). Every backend, GPU ones included, can write deformed
// positions and normals to CPU memory through skin(): that is what export, picking and the
// CPU-vs-GPU tests use. GPU backends additionally draw from their own buffers (render/).

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"
#include "core/report.h"
#include "core/skinning/method_module.h"

namespace core {

enum class SkinningDevice { Cpu, Gpu };

const char* toString(SkinningDevice device);

// What length deformed normals must have (SkinningBackend::skin(), deformInPlace()).
enum class NormalLength {
    Unit,          // renormalised: export, picking, tests
    Unnormalised,  // the blend's own length (never renormalised): drawing, whose shader normalises
};

const char* toString(NormalLength length);

struct BackendInfo {
    std::string name;   // stable identifier used on command lines, e.g. "cpu-lbs-seed"
    std::string label;  // for menus, e.g. "CPU linear blend (seed formula)"
    const MethodModule* module = nullptr;  // the method it computes (never null once registered)
    SkinningDevice device = SkinningDevice::Cpu;
    std::string description;  // one sentence for tooltips and `skinspect-cli backends`

    SkinningMethod method() const { return module->family; }
};

class SkinningBackend {
public:
    virtual ~SkinningBackend() = default;
    virtual const BackendInfo& info() const = 0;

    // Converts `character` into this backend's form. The backend keeps no reference to it:
    // whatever it needs is copied. False with a message in `report` when it cannot.
    virtual bool prepare(const Character& character, Report& report) = 0;

    // Deforms the prepared character for `pose` (the character's joint count).
    // positions: vertexCount entries. normals: vertexCount entries, or empty to skip them;
    // NormalLength::Unit gives unit normals (what export, picking and tests read),
    // NormalLength::Unnormalised the blend's own length (what a renderer whose shader
    // normalises needs; backends that cannot save the work give unit normals there too).
    // Returns false, writing nothing, when not prepared or a size is wrong. Allocates nothing.
    virtual bool skin(const Pose& pose, std::span<glm::vec3> positions,
                      std::span<glm::vec3> normals, NormalLength length) = 0;
    // skin() with unit normals.
    bool skin(const Pose& pose, std::span<glm::vec3> positions, std::span<glm::vec3> normals) {
        return skin(pose, positions, normals, NormalLength::Unit);
    }

    // Deforms the prepared character for `pose` into the backend's own storage, without
    // copying the result out: what a renderer draws from and what benchmarks time. GPU
    // backends run their skinning pass into their output buffer and wait for the GPU to
    // finish (glFinish); CPU backends skin into internal buffers sized at prepare().
    // withNormals=false deforms positions only where the backend can; `length` as skin().
    // False when not prepared or the pose has the wrong joint count. Allocates nothing.
    virtual bool deformInPlace(const Pose& pose, bool withNormals, NormalLength length) = 0;
    // deformInPlace() as a renderer draws: normals not renormalised.
    bool deformInPlace(const Pose& pose, bool withNormals) {
        return deformInPlace(pose, withNormals, NormalLength::Unnormalised);
    }

    // Worker threads skin() / deformInPlace() may use: 1 = the calling thread only,
    // 0 = every hardware thread. Single-threaded backends ignore it (threadCount() == 1).
    virtual void setThreadCount(int threads) { (void)threads; }
    virtual int threadCount() const { return 1; }

    // Bytes of memory traffic one vertex needs at least in this backend's data layout
    // (inputs read + outputs written, per frame), for the bandwidth bound that benchmarks
    // report. 0 when not meaningful (GPU backends).
    virtual std::size_t bytesPerVertex(bool withNormals) const {
        (void)withNormals;
        return 0;
    }

    // Vertices of the last skin() / deformInPlace() whose method fell back to a simpler
    // one (dual quaternion skinning: a blend with a near-zero real part, done by linear
    // blend instead). 0 for methods without a fallback and for backends that cannot count.
    virtual std::size_t lastFallbackCount() const { return 0; }

    // The SIMD instruction set the backend's kernel runs with on this machine, e.g.
    // "AVX3", "AVX2", "SSE4", "SSE2", "scalar"; "" for GPU backends.
    virtual std::string simdTarget() const { return "scalar"; }
};

class BackendRegistry {
public:
    using Factory = std::function<std::unique_ptr<SkinningBackend>()>;

    // Adds a backend; a name already present or a missing module is a programmer error.
    void add(BackendInfo info, Factory factory);
    // In registration order.
    std::vector<BackendInfo> list() const;
    // Info for `name`, or nullptr.
    const BackendInfo* find(std::string_view name) const;
    // A new unprepared backend, or nullptr for an unknown name.
    std::unique_ptr<SkinningBackend> create(std::string_view name) const;

private:
    struct Entry {
        BackendInfo info;
        Factory factory;
    };
    std::vector<Entry> m_entries;
};

// Registers, in this order, cpu-rigid, cpu-lbs-seed (SIMD), cpu-lbs-seed-scalar
// (skinning/seed_form.h), cpu-lbs-palette, cpu-lbs-glm-scalar (skinning/lbs_palette.h) and
// cpu-dqs (skinning/dqs.h): the one list of CPU backends.
void registerCpuBackends(BackendRegistry& registry);

}  // namespace core
