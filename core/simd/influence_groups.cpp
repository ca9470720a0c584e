#include "core/simd/influence_groups.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/assert.h"

namespace core::simd {
namespace {

// Non-zero slots of one vertex, in slot order (its first slot when none is non-zero).
template <class WeightOf>
std::uint8_t countNonZero(int slots, const WeightOf& weight) {
    int n = 0;
    for (int k = 0; k < slots; ++k) n += weight(k) != 0.0f ? 1 : 0;
    return static_cast<std::uint8_t>(std::max(n, 1));
}

// Calls visit(k) for the slots that count: the non-zero ones, or slot 0 when none is.
template <class WeightOf, class Visit>
void forCountedSlots(int slots, const WeightOf& weight, const Visit& visit) {
    bool any = false;
    for (int k = 0; k < slots; ++k) {
        if (weight(k) == 0.0f) continue;
        visit(k);
        any = true;
    }
    if (!any) visit(0);
}

void appendNormal(AlignedVector<float>& out, const float* n) {
    out.insert(out.end(), n, n + 3);
}

}  // namespace

InfluencePartition partitionByInfluenceCount(std::span<const std::uint8_t> counts,
                                             std::size_t blockVertices) {
    SKIN_ASSERT(blockVertices >= 1, "core::simd::partitionByInfluenceCount(): empty blocks");
    InfluencePartition p;
    p.vertexCount = counts.size();
    p.blockVertices = blockVertices;
    p.order.reserve(counts.size());
    p.blockRuns.push_back(0);
    // [count][0]: vertices that may spill into their successor, [count][1]: the others.
    std::array<std::array<std::vector<std::uint32_t>, 2>, 256> byCount;
    const auto countOf = [&](std::size_t v) { return std::max<std::uint8_t>(counts[v], 1); };
    for (std::size_t begin = 0; begin < counts.size(); begin += blockVertices) {
        const std::size_t end = std::min(begin + blockVertices, counts.size());
        for (std::size_t v = begin; v < end; ++v) {
            const bool spill = v + 1 < end && countOf(v + 1) >= countOf(v);
            byCount[countOf(v)][spill ? 0 : 1].push_back(static_cast<std::uint32_t>(v));
        }
        for (std::size_t c = 1; c < byCount.size(); ++c) {
            for (int kind = 0; kind < 2; ++kind) {
                std::vector<std::uint32_t>& group = byCount[c][static_cast<std::size_t>(kind)];
                if (group.empty()) continue;
                InfluenceRun run;
                run.first = static_cast<std::uint32_t>(p.order.size());
                run.count = static_cast<std::uint32_t>(group.size());
                run.influences = static_cast<std::uint32_t>(c);
                run.firstSlot = static_cast<std::uint32_t>(p.slotCount);
                run.spill = kind == 0;
                p.runs.push_back(run);
                p.order.insert(p.order.end(), group.begin(), group.end());
                p.slotCount += c * group.size();
                group.clear();
            }
        }
        p.blockRuns.push_back(static_cast<std::uint32_t>(p.runs.size()));
    }
    return p;
}

bool influencePathsPay(const InfluencePartition& partition, int paddedSlots) {
    return partition.slotCount + partition.vertexCount <=
           static_cast<std::size_t>(paddedSlots) * partition.vertexCount;
}

std::pair<std::size_t, std::size_t> blocksOfRange(const InfluencePartition& partition,
                                                  std::size_t begin, std::size_t end) {
    const std::size_t b = partition.blockVertices;
    const std::size_t first = (begin + b - 1) / b;
    const std::size_t last = std::min((end + b - 1) / b, partition.blockCount());
    return {std::min(first, last), last};
}

GroupedPaletteForm groupPaletteMesh(const PaletteMesh& mesh, std::size_t blockVertices) {
    const std::size_t n = static_cast<std::size_t>(mesh.vertexCount);
    const bool packed = mesh.layout == PaletteLayout::Packed4;
    const int slots = packed ? kPackedSlots : mesh.slotCount;
    auto weightOf = [&](std::size_t v) {
        return [&mesh, packed, slots, v](int k) {
            return packed ? mesh.packed[v].weights[k]
                          : mesh.weights[static_cast<std::size_t>(slots) * v +
                                         static_cast<std::size_t>(k)];
        };
    };
    auto jointOf = [&](std::size_t v, int k) -> std::uint32_t {
        return packed
                   ? mesh.packed[v].joints[k]
                   : mesh.joints[static_cast<std::size_t>(slots) * v + static_cast<std::size_t>(k)];
    };
    std::vector<std::uint8_t> counts(n);
    for (std::size_t v = 0; v < n; ++v) counts[v] = countNonZero(slots, weightOf(v));

    GroupedPaletteForm form;
    form.partition = partitionByInfluenceCount(counts, blockVertices);
    form.points.reserve(4 * n);
    form.influences.reserve(form.partition.slotCount);
    form.normals.reserve(3 * n + kNormalPadding);
    for (std::uint32_t v : form.partition.order) {
        const float* p =
            packed ? mesh.packed[v].position : mesh.positions.data() + 3 * std::size_t(v);
        form.points.insert(form.points.end(), p, p + 3);
        float index;  // the mesh index's bits, read back by the kernels
        std::memcpy(&index, &v, sizeof index);
        form.points.push_back(index);
        appendNormal(form.normals, mesh.normals.data() + 3 * std::size_t(v));
        const auto weight = weightOf(v);
        forCountedSlots(slots, weight, [&](int k) {
            form.influences.push_back(
                {jointOf(v, k) * static_cast<std::uint32_t>(kMatrixFloats), weight(k)});
        });
    }
    form.normals.insert(form.normals.end(), kNormalPadding, 0.0f);
    SKIN_ASSERT(form.influences.size() == form.partition.slotCount,
                "core::simd::groupPaletteMesh(): slots");
    return form;
}

std::size_t GroupedPaletteForm::bytesPerVertex(bool withNormals) const {
    const std::size_t n = std::max<std::size_t>(partition.vertexCount, 1);
    const std::size_t perVertex = 4 * sizeof(float) + 3 * sizeof(float);
    const std::size_t slotBytes = (partition.slotCount * sizeof(GroupedSlot) + n / 2) / n;
    return perVertex + slotBytes + (withNormals ? 6 * sizeof(float) : 0);
}

GroupedSeedForm groupSeedInfluences(std::span<const Influence> influences, int perVertex,
                                    std::span<const glm::vec3> bindNormals,
                                    std::size_t blockVertices) {
    SKIN_ASSERT(perVertex >= 1 && influences.size() == bindNormals.size() * std::size_t(perVertex),
                "core::simd::groupSeedInfluences(): sizes");
    const std::size_t n = bindNormals.size();
    const std::size_t s = static_cast<std::size_t>(perVertex);
    auto weightOf = [&](std::size_t v) {
        return [&influences, s, v](int k) {
            return influences[s * v + static_cast<std::size_t>(k)].weight;
        };
    };
    std::vector<std::uint8_t> counts(n);
    for (std::size_t v = 0; v < n; ++v) counts[v] = countNonZero(perVertex, weightOf(v));

    GroupedSeedForm form;
    form.partition = partitionByInfluenceCount(counts, blockVertices);
    form.influences.reserve(form.partition.slotCount);
    form.normals.reserve(3 * n + kNormalPadding);
    for (std::uint32_t v : form.partition.order) {
        appendNormal(form.normals, &bindNormals[v].x);
        forCountedSlots(perVertex, weightOf(v), [&](int k) {
            form.influences.push_back(influences[s * v + std::size_t(k)]);
        });
    }
    form.normals.insert(form.normals.end(), kNormalPadding, 0.0f);
    return form;
}

std::size_t GroupedSeedForm::bytesPerVertex(bool withNormals) const {
    const std::size_t n = std::max<std::size_t>(partition.vertexCount, 1);
    const std::size_t slotBytes = (partition.slotCount * sizeof(Influence) + n / 2) / n;
    return sizeof(std::uint32_t) + slotBytes + 3 * sizeof(float) +
           (withNormals ? 6 * sizeof(float) : 0);
}

}  // namespace core::simd
