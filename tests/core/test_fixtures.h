#pragma once
// Helpers shared by the core tests: loading the "arm" fixture (tests/data/make_fixtures.py)
// and building random skinned meshes and poses with a fixed seed.

#include <QtTest>

#include <fstream>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <random>

#include "core/character.h"
#include "core/quaternion.h"
#include "core/skeleton.h"
#include "core/skinned_mesh.h"
#include "test_config.h"

namespace fixtures {

// The bytes of tests/data/<relative> (fatal when missing).
inline std::string dataFile(const QString& relative) {
    std::ifstream in(std::string(SKIN_TEST_DATA_DIR) + "/" + relative.toStdString(),
                     std::ios::binary);
    if (!in) qFatal("missing test file %s", qPrintable(relative));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline core::Character loadArm(const char* file = "arm.basemesh") {
    core::Report report;
    std::optional<core::Character> c =
        core::loadCharacter(std::string(SKIN_TEST_DATA_DIR) + "/" + file, report);
    if (!c) qFatal("cannot load fixture %s: %s", file, report.text().c_str());
    return std::move(*c);
}

inline glm::quat randomRotation(std::mt19937& rng) {
    std::normal_distribution<float> n(0.0f, 1.0f);
    return glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
}

inline glm::vec3 randomVec(std::mt19937& rng, float range) {
    std::uniform_real_distribution<float> u(-range, range);
    return {u(rng), u(rng), u(rng)};
}

inline core::Pose randomPose(std::mt19937& rng, int joints) {
    core::Pose pose(joints);
    for (int j = 0; j < joints; ++j) {
        pose.positions[static_cast<size_t>(j)] = randomVec(rng, 1.0f);
        pose.orientations[static_cast<size_t>(j)] = randomRotation(rng);
    }
    return pose;
}

// `vertices` vertices on `influences` distinct random joints of `joints`, random weights
// summing to 1 and random local coordinates; a fan of triangles so normals exist.
inline core::SkinnedMesh randomMesh(std::mt19937& rng, int vertices, int joints, int influences) {
    core::RawMesh raw;
    raw.influencesPerVertex = influences;
    std::uniform_real_distribution<float> u(0.05f, 1.0f);
    for (int v = 0; v < vertices; ++v) {
        raw.positions.push_back(randomVec(rng, 1.0f));
        raw.uvs.push_back({0.5f, 0.5f});
        std::vector<std::uint32_t> used;
        std::vector<float> w;
        while (static_cast<int>(used.size()) < influences) {
            const auto j = static_cast<std::uint32_t>(rng() % static_cast<unsigned>(joints));
            if (std::find(used.begin(), used.end(), j) != used.end()) continue;
            used.push_back(j);
            w.push_back(u(rng));
        }
        float sum = 0.0f;
        for (float x : w) sum += x;
        for (int k = 0; k < influences; ++k)
            raw.influences.push_back({used[static_cast<size_t>(k)], w[static_cast<size_t>(k)] / sum,
                                      randomVec(rng, 0.5f)});
    }
    for (int v = 1; v + 1 < vertices; ++v) {
        raw.faceSizes.push_back(3);
        raw.faceIndices.insert(raw.faceIndices.end(), {0u, static_cast<std::uint32_t>(v),
                                                       static_cast<std::uint32_t>(v + 1)});
    }
    core::Report report;
    std::optional<core::SkinnedMesh> mesh = core::buildMesh(std::move(raw), joints, report);
    if (!mesh) qFatal("random mesh did not build: %s", report.text().c_str());
    return std::move(*mesh);
}

// A chain of `joints` joints named j0, j1, ... (joint j's parent is j - 1).
inline core::Skeleton chainSkeleton(int joints) {
    core::RawSkeleton raw;
    for (int j = 0; j < joints; ++j) {
        raw.names.push_back("j" + std::to_string(j));
        raw.parents.push_back(j - 1);
    }
    core::Report report;
    return std::move(*core::buildSkeleton(raw, report));
}

// A random character whose influences' local positions agree with its bind positions
// (per-influence bind residual ~0, what the palette form needs): random bind pose, random
// bind positions, locals derived from them.
inline core::Character consistentCharacter(std::mt19937& rng, int vertices, int joints,
                                           int influences) {
    const core::Pose bind = randomPose(rng, joints);
    core::RawMesh raw = randomMesh(rng, vertices, joints, influences).toRaw();
    for (size_t v = 0; v < raw.positions.size(); ++v) {
        for (int k = 0; k < influences; ++k) {
            core::Influence& in =
                raw.influences[v * static_cast<size_t>(influences) + static_cast<size_t>(k)];
            in.local = core::applyRotation(glm::conjugate(bind.orientations[in.joint]),
                                           raw.positions[v] - bind.positions[in.joint]);
        }
    }
    core::Report report;
    std::optional<core::SkinnedMesh> mesh = core::buildMesh(std::move(raw), joints, report);
    return std::move(
        *core::buildCharacter("consistent", chainSkeleton(joints), std::move(*mesh), bind, report));
}

}  // namespace fixtures
