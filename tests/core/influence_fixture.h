#pragma once
// Helpers of the influence-count path tests (tst_influence_paths*.cpp): characters whose
// vertices mix non-zero influence counts in shuffled order, poses near their bind pose, the
// backends under test, and per-vertex comparisons with a method's double reference.
//
// Everything goes through the public backend API, so the tests hold whatever the kernels'
// internal partition and permutation are.

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/character.h"
#include "core/simd/skinning_kernels.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"
#include "core/skinning_backend.h"
#include "test_fixtures.h"

namespace influence {

// The weight of the "tiny" influences (MeshSpec::tinyWeights): non-zero, so it must count.
inline constexpr float kTinyWeight = 1e-7f;

// ---- backends -----------------------------------------------------------------------------

inline std::unique_ptr<core::SkinningBackend> fromRegistry(const char* name) {
    static const core::BackendRegistry registry = [] {
        core::BackendRegistry r;
        core::registerCpuBackends(r);
        return r;
    }();
    return registry.create(name);
}

struct BackendKind {
    const char* label;  // row name
    std::unique_ptr<core::SkinningBackend> (*make)();
    bool rigidOnly;  // seed method: exact only for rigid poses (MethodModule::rigidJointsOnly)
};

// The registry's influence-path backends, their padded (influencePaths=false) variants, and
// the scalar backends of both methods.
inline const std::vector<BackendKind>& backends() {
    static const std::vector<BackendKind> list = {
        {"cpu-lbs-palette", [] { return fromRegistry("cpu-lbs-palette"); }, false},
        {"cpu-lbs-palette-padded", [] { return core::makeCpuLbsPaletteBackend(false); }, false},
        {"cpu-lbs-glm-scalar", [] { return fromRegistry("cpu-lbs-glm-scalar"); }, false},
        {"cpu-lbs-seed", [] { return fromRegistry("cpu-lbs-seed"); }, true},
        {"cpu-lbs-seed-padded", [] { return core::makeCpuLbsSeedBackend(false); }, true},
        {"cpu-lbs-seed-scalar", [] { return fromRegistry("cpu-lbs-seed-scalar"); }, true},
    };
    return list;
}

// Calls check(backend, where) for backends of `kind` prepared for `character` at 1 and 2
// threads under every kernel target this machine runs (prepare() runs under the forced target
// too). Stops at the first non-empty message and returns it with the configuration.
template <class Check>
QString forEachConfiguration(const BackendKind& kind, const core::Character& character,
                             Check&& check) {
    for (int threads : {1, 2}) {
        for (const core::simd::KernelTarget& t : core::simd::availableKernelTargets()) {
            core::simd::ScopedKernelTarget forced(t.bits);
            std::unique_ptr<core::SkinningBackend> b = kind.make();
            b->setThreadCount(threads);
            const QString where =
                QString("%1 thread(s), %2").arg(threads).arg(QString::fromStdString(t.name));
            core::Report report;
            if (!b->prepare(character, report))
                return where + ": prepare failed: " + QString::fromStdString(report.text());
            const int used = b->threadCount();
            if (used != 1 && used != threads)
                return where + QString(": threadCount() %1").arg(used);
            const QString error = check(*b);
            if (!error.isEmpty()) return where + ": " + error;
        }
    }
    return {};
}

// ---- characters ---------------------------------------------------------------------------

struct MeshSpec {
    int maxCount = 4;   // non-zero influences per vertex: 1..maxCount
    int slotCount = 4;  // influencesPerVertex (>= maxCount; the rest are zero-weight padding)
    int joints = 12;
    std::vector<int> groups;  // groups[c - 1] vertices with c influences (shuffled together)
    int randomVertices = 0;   // more vertices with a random count in 1..maxCount, shuffled in
    std::vector<int> tail;    // counts of vertices appended after those, in this order
    // Every other vertex with >= 2 influences puts one of them, of weight kTinyWeight, on the
    // last joint, which no other influence uses.
    bool tinyWeights = false;
};

inline int tinyJoint(const MeshSpec& spec) {
    return spec.tinyWeights ? spec.joints - 1 : -1;
}

// The slots of one vertex at bind position b: `count` influences on distinct joints with
// random positive weights summing to 1, local positions conj(q_bind,j)(b - p_bind,j) (the
// palette's precondition, computed in double), placed in random slots; the other slots are
// zero-weight padding on random joints with far-off local positions (unused by definition).
inline void addVertexSlots(std::mt19937& rng, const MeshSpec& spec, const core::Pose& bind,
                           const glm::vec3& b, int count, bool tiny, core::RawMesh& raw) {
    const int regularJoints = spec.tinyWeights ? spec.joints - 1 : spec.joints;
    std::vector<std::uint32_t> joints;
    while (static_cast<int>(joints.size()) < count - (tiny ? 1 : 0)) {
        const auto j = static_cast<std::uint32_t>(rng() % static_cast<unsigned>(regularJoints));
        if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
    }
    std::uniform_real_distribution<float> u(0.05f, 1.0f);
    std::vector<float> weights(joints.size());
    float sum = 0.0f;
    for (float& w : weights) sum += (w = u(rng));
    for (float& w : weights) w /= sum;
    if (tiny) {
        joints.push_back(static_cast<std::uint32_t>(tinyJoint(spec)));
        weights.push_back(kTinyWeight);
    }
    std::vector<int> order(static_cast<size_t>(spec.slotCount));
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<core::Influence> vertexSlots(order.size());
    for (core::Influence& padding : vertexSlots)
        padding = {static_cast<std::uint32_t>(rng() % static_cast<unsigned>(spec.joints)), 0.0f,
                   fixtures::randomVec(rng, 100.0f)};
    for (size_t k = 0; k < joints.size(); ++k) {
        const size_t j = joints[k];
        const glm::dquat q = glm::normalize(glm::dquat(bind.orientations[j]));
        const glm::dvec3 local =
            glm::conjugate(q) * (glm::dvec3(b) - glm::dvec3(bind.positions[j]));
        vertexSlots[static_cast<size_t>(order[k])] = {joints[k], weights[k], glm::vec3(local)};
    }
    raw.influences.insert(raw.influences.end(), vertexSlots.begin(), vertexSlots.end());
}

// The non-zero influence count of every vertex, in mesh order (see MeshSpec).
inline std::vector<int> vertexCounts(std::mt19937& rng, const MeshSpec& spec) {
    std::vector<int> counts;
    for (size_t c = 0; c < spec.groups.size(); ++c)
        counts.insert(counts.end(), static_cast<size_t>(spec.groups[c]), static_cast<int>(c) + 1);
    for (int v = 0; v < spec.randomVertices; ++v)
        counts.push_back(1 + static_cast<int>(rng() % static_cast<unsigned>(spec.maxCount)));
    std::shuffle(counts.begin(), counts.end(), rng);
    counts.insert(counts.end(), spec.tail.begin(), spec.tail.end());
    return counts;
}

// A character of `spec` on a chain skeleton with a random bind pose; distinct random bind
// positions in [-1, 1]^3 and a fan of triangles over them so that every vertex has a normal.
inline core::Character mixedCharacter(const MeshSpec& spec, unsigned seed) {
    std::mt19937 rng(seed);
    const std::vector<int> counts = vertexCounts(rng, spec);
    const core::Pose bind = fixtures::randomPose(rng, spec.joints);
    core::RawMesh raw;
    raw.influencesPerVertex = spec.slotCount;
    for (size_t v = 0; v < counts.size(); ++v) {
        raw.positions.push_back(fixtures::randomVec(rng, 1.0f));
        raw.uvs.push_back({0.5f, 0.5f});
        const bool tiny = spec.tinyWeights && v % 2 == 1 && counts[v] >= 2;
        addVertexSlots(rng, spec, bind, raw.positions.back(), counts[v], tiny, raw);
    }
    for (size_t v = 1; v + 1 < counts.size(); ++v) {
        raw.faceSizes.push_back(3);
        raw.faceIndices.insert(raw.faceIndices.end(), {0u, static_cast<std::uint32_t>(v),
                                                       static_cast<std::uint32_t>(v + 1)});
    }
    core::Report report;
    std::optional<core::SkinnedMesh> mesh = core::buildMesh(std::move(raw), spec.joints, report);
    if (!mesh) qFatal("mixed mesh did not build: %s", report.text().c_str());
    std::optional<core::Character> c = core::buildCharacter(
        "mixed", fixtures::chainSkeleton(spec.joints), std::move(*mesh), bind, report);
    if (!c) qFatal("mixed character did not build: %s", report.text().c_str());
    return std::move(*c);
}

inline int nonZeroCount(const core::SkinnedMesh& mesh, int vertex) {
    int n = 0;
    for (const core::Influence& in : mesh.influences(vertex)) n += in.weight != 0.0f;
    return n;
}

// ---- poses --------------------------------------------------------------------------------

// Every joint rotated by at most 60 degrees from its bind orientation and moved anywhere in
// [-1, 1]^3: each influence turns a normal by at most 60 degrees, so the blended normal is
// at least half a unit long and its direction well conditioned.
inline core::Pose nearPose(std::mt19937& rng, const core::Pose& bind) {
    core::Pose pose(bind.jointCount());
    std::uniform_real_distribution<float> angle(0.0f, std::numbers::pi_v<float> / 3.0f);
    for (size_t j = 0; j < bind.positions.size(); ++j) {
        const glm::vec3 axis = glm::normalize(fixtures::randomVec(rng, 1.0f) + glm::vec3(1e-3f));
        pose.orientations[j] = glm::angleAxis(angle(rng), axis) * bind.orientations[j];
        pose.positions[j] = fixtures::randomVec(rng, 1.0f);
    }
    return pose;
}

// nearPose() with a scale part per joint: axis scales in [0.8, 1.25] and shear up to 0.1.
inline core::Pose scaledPose(std::mt19937& rng, const core::Pose& bind) {
    core::Pose pose = nearPose(rng, bind);
    std::uniform_real_distribution<float> scale(0.8f, 1.25f), shear(-0.1f, 0.1f);
    pose.scales.resize(pose.positions.size());
    for (glm::mat3& s : pose.scales)
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) s[c][r] = c == r ? scale(rng) : shear(rng);
    return pose;
}

// ---- comparisons --------------------------------------------------------------------------

struct Reference {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;  // unit
};

inline Reference reference(const core::SkinningBackend& backend, const core::Character& c,
                           const core::Pose& pose) {
    Reference r;
    backend.info().module->reference(c, pose, r.positions, &r.normals);
    return r;
}

// The larger of the bind shape's diagonal and its largest absolute coordinate (as
// paletteBindTolerance()): the "model size" tolerances scale with, never 0 (one vertex).
inline double modelSize(const core::Character& c) {
    double size = c.mesh.size();
    for (const glm::vec3& p : c.mesh.positions())
        for (int i = 0; i < 3; ++i) size = std::max(size, double(std::abs(p[i])));
    return size;
}

inline QString vec(const glm::dvec3& v) {
    return QString("(%1, %2, %3)").arg(v.x, 0, 'g', 9).arg(v.y, 0, 'g', 9).arg(v.z, 0, 'g', 9);
}

inline QString vertexName(const core::Character& c, size_t v) {
    return QString("vertex %1 of %2 (%3 influences)")
        .arg(v)
        .arg(c.mesh.vertexCount())
        .arg(nonZeroCount(c.mesh, static_cast<int>(v)));
}

// For a failure message: which vertex's reference position `p` is (an output written
// through a wrong permutation), if any.
inline QString whoseReference(const Reference& ref, const glm::vec3& p, double tolerance) {
    for (size_t w = 0; w < ref.positions.size(); ++w)
        if (glm::length(glm::dvec3(p) - ref.positions[w]) <= tolerance)
            return QString(" (the reference of vertex %1)").arg(w);
    return {};
}

// Empty when every positions[v] is within positionTolerance of ref.positions[v] and (unless
// `normals` is empty) every normals[v] within 1e-5 of ref.normals[v]; else names the first
// vertex that is not. NaN fails (the comparisons are written so).
inline QString compareWithReference(const core::Character& c, const Reference& ref,
                                    std::span<const glm::vec3> positions,
                                    std::span<const glm::vec3> normals, double positionTolerance) {
    for (size_t v = 0; v < positions.size(); ++v) {
        const double dp = glm::length(glm::dvec3(positions[v]) - ref.positions[v]);
        if (!(dp <= positionTolerance))
            return vertexName(c, v) + ": position " + vec(positions[v]) + ", reference " +
                   vec(ref.positions[v]) + whoseReference(ref, positions[v], positionTolerance);
        if (normals.empty()) continue;
        const double dn = glm::length(glm::dvec3(normals[v]) - ref.normals[v]);
        if (!(dn <= 1e-5))
            return vertexName(c, v) + ": normal " + vec(normals[v]) + ", reference " +
                   vec(ref.normals[v]);
    }
    return {};
}

// The smallest distance between two different vertices' reference positions (infinity for
// fewer than two): above twice the tolerance, a vertex matching its own reference cannot
// also match another's, so compareWithReference() is a permutation check too.
inline double smallestSeparation(std::span<const glm::dvec3> points) {
    std::vector<glm::dvec3> sorted(points.begin(), points.end());
    std::sort(sorted.begin(), sorted.end(),
              [](const glm::dvec3& a, const glm::dvec3& b) { return a.x < b.x; });
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < sorted.size(); ++i)
        for (size_t k = i + 1; k < sorted.size() && sorted[k].x - sorted[i].x < best; ++k)
            best = std::min(best, glm::length(sorted[k] - sorted[i]));
    return best;
}

}  // namespace influence
