// The partition behind the influence-count paths (core/simd/influence_groups.h): runs per
// block by count, the order and its inverse, block ownership of thread ranges, and the
// grouped forms' slots (exact zeros only are dropped).
#include <QtTest>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "core/simd/influence_groups.h"

using namespace core;
using namespace core::simd;

class TestInfluenceGroups : public QObject {
    Q_OBJECT
private slots:
    void emptyMeshHasNoBlocks();
    void zeroCountsAsOne();
    void runsAreSortedByCountInsideEachBlock();
    void orderIsAPermutationWithinBlocks();
    void blocksOfRangeGiveEachBlockToOneRange();
    void pathsPayOnlyWithAZeroSlotOnAverage();
    void paletteSlotsKeepTinyWeightsAndDropExactZeros();
    void seedInfluencesKeepOnlyNonZeroOnes();
};

void TestInfluenceGroups::emptyMeshHasNoBlocks() {
    const InfluencePartition p = partitionByInfluenceCount({});
    QCOMPARE(p.blockCount(), size_t(0));
    QVERIFY(p.runs.empty());
    const auto [first, end] = blocksOfRange(p, 0, 0);
    QCOMPARE(first, end);
}

void TestInfluenceGroups::zeroCountsAsOne() {
    // Vertex 0 (count 1) may spill into vertex 1 (count 2, a later run); vertex 2 is last.
    const std::vector<std::uint8_t> counts = {0, 2, 0};
    const InfluencePartition p = partitionByInfluenceCount(counts, 8);
    QCOMPARE(p.runs.size(), size_t(3));
    QCOMPARE(p.runs[0].influences, 1u);
    QCOMPARE(p.runs[0].count, 1u);
    QVERIFY(p.runs[0].spill);
    QCOMPARE(p.runs[1].influences, 1u);
    QCOMPARE(p.runs[1].count, 1u);
    QVERIFY(!p.runs[1].spill);
    QCOMPARE(p.runs[2].influences, 2u);
    QCOMPARE(p.slotCount, size_t(1 + 2 + 1));
}

void TestInfluenceGroups::runsAreSortedByCountInsideEachBlock() {
    // Block size 4: {3 1 1 2 | 4 4 1} -> block 0 runs 1x2 (spilling: each successor has a
    // count >= 1), 2x1 (vertex 3 ends the block), 3x1 (vertex 0's successor has count 1);
    // block 1 runs 1x1 (last), 4x1 spilling (vertex 4 into 5), 4x1 exact (5's successor
    // has count 1).
    const std::vector<std::uint8_t> counts = {3, 1, 1, 2, 4, 4, 1};
    const InfluencePartition p = partitionByInfluenceCount(counts, 4);
    QCOMPARE(p.blockCount(), size_t(2));
    QCOMPARE(p.blockRuns, (std::vector<std::uint32_t>{0, 3, 6}));
    const std::vector<std::uint32_t> influences = {1, 2, 3, 1, 4, 4}, sizes = {2, 1, 1, 1, 1, 1};
    const std::vector<std::uint32_t> firsts = {0, 2, 3, 4, 5, 6}, firstSlots = {0, 2, 4, 7, 8, 12};
    const std::vector<bool> spills = {true, false, false, false, true, false};
    for (size_t r = 0; r < p.runs.size(); ++r) {
        QCOMPARE(p.runs[r].influences, influences[r]);
        QCOMPARE(p.runs[r].count, sizes[r]);
        QCOMPARE(p.runs[r].first, firsts[r]);
        QCOMPARE(p.runs[r].firstSlot, firstSlots[r]);
        QCOMPARE(p.runs[r].spill, spills[r]);
    }
    // Mesh order within a count: vertices 1 then 2.
    QCOMPARE(std::vector<std::uint32_t>(p.order.begin(), p.order.end()),
             (std::vector<std::uint32_t>{1, 2, 3, 0, 6, 4, 5}));
    QCOMPARE(p.slotCount, size_t(3 + 1 + 1 + 2 + 4 + 4 + 1));
}

void TestInfluenceGroups::orderIsAPermutationWithinBlocks() {
    std::mt19937 rng(7);
    for (size_t block : {size_t(1), size_t(3), size_t(64), kInfluenceBlock}) {
        std::vector<std::uint8_t> counts(5003);
        for (std::uint8_t& c : counts) c = static_cast<std::uint8_t>(1 + rng() % 8);
        const InfluencePartition p = partitionByInfluenceCount(counts, block);
        std::vector<std::uint32_t> sorted(p.order.begin(), p.order.end());
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::uint32_t> identity(counts.size());
        std::iota(identity.begin(), identity.end(), 0u);
        QCOMPARE(sorted, identity);
        for (size_t g = 0; g < counts.size(); ++g)  // each block keeps its own vertices
            QCOMPARE(p.order[g] / block, g / block);
        for (const InfluenceRun& run : p.runs)
            for (size_t i = 0; i < run.count; ++i)
                QCOMPARE(std::uint32_t(counts[p.order[run.first + i]]), run.influences);
        // A spilling vertex's 16-byte store reaches its mesh successor's x: that successor
        // must be in the same block and come later in grouped order.
        std::vector<size_t> position(counts.size());
        for (size_t g = 0; g < counts.size(); ++g) position[p.order[g]] = g;
        size_t spilling = 0;
        for (const InfluenceRun& run : p.runs) {
            if (!run.spill) continue;
            for (size_t g = run.first; g < run.first + run.count; ++g, ++spilling) {
                const size_t v = p.order[g];
                QVERIFY(v + 1 < counts.size());
                QCOMPARE((v + 1) / block, v / block);
                QVERIFY(position[v + 1] > g);
            }
        }
        if (block >= 64) QVERIFY(spilling > counts.size() / 4);  // the property is not vacuous
    }
}

void TestInfluenceGroups::blocksOfRangeGiveEachBlockToOneRange() {
    const std::vector<std::uint8_t> counts(10'000, 2);
    const InfluencePartition p = partitionByInfluenceCount(counts, 1024);
    // Ranges as VertexParallel cuts them (multiples of 64), and odd ones.
    for (const std::vector<size_t>& cuts : {std::vector<size_t>{0, 5056, 10'000},
                                            {0, 64, 1024, 1088, 9000, 10'000},
                                            {0, 10'000},
                                            {0, 1, 2, 3, 1025, 10'000}}) {
        std::vector<int> owners(p.blockCount(), 0);
        for (size_t i = 0; i + 1 < cuts.size(); ++i) {
            const auto [first, end] = blocksOfRange(p, cuts[i], cuts[i + 1]);
            for (size_t b = first; b < end; ++b) ++owners[b];
        }
        for (int o : owners) QCOMPARE(o, 1);
    }
}

void TestInfluenceGroups::pathsPayOnlyWithAZeroSlotOnAverage() {
    // 4 slots: counts {4, 2} average 3 (one zero slot each on average) -> pays;
    // {4, 3} average 3.5 -> does not; all 4 -> does not.
    QVERIFY(influencePathsPay(partitionByInfluenceCount(std::vector<std::uint8_t>{4, 2}), 4));
    QVERIFY(!influencePathsPay(partitionByInfluenceCount(std::vector<std::uint8_t>{4, 3}), 4));
    QVERIFY(!influencePathsPay(partitionByInfluenceCount(std::vector<std::uint8_t>(9, 4)), 4));
    QVERIFY(influencePathsPay(partitionByInfluenceCount(std::vector<std::uint8_t>(9, 1)), 2));
}

void TestInfluenceGroups::paletteSlotsKeepTinyWeightsAndDropExactZeros() {
    PaletteMesh mesh;
    mesh.layout = PaletteLayout::Packed4;
    mesh.vertexCount = 2;
    mesh.jointCount = 3;
    mesh.packed.resize(2);
    mesh.packed[0] = {{1, 2, 3}, {2, 1, 0, 0}, {0.75f, 0.25f, 0.0f, 0.0f}};
    mesh.packed[1] = {{4, 5, 6}, {1, 2, 0, 0}, {1.0f - 1e-30f, 1e-30f, 0.0f, 0.0f}};
    mesh.normals = {0, 0, 1, 0, 1, 0, 0, 0, 0, 0};
    const GroupedPaletteForm f = groupPaletteMesh(mesh, 16);
    // Both have 2 non-zero slots: vertex 0 spills into vertex 1, which ends the mesh.
    QCOMPARE(f.partition.runs.size(), size_t(2));
    QCOMPARE(f.partition.order[0], 0u);
    QCOMPARE(f.influences.size(), size_t(4));
    QCOMPARE(f.influences[0].matrix, std::uint32_t(2 * kMatrixFloats));
    QCOMPARE(f.influences[1].weight, 0.25f);
    QCOMPARE(f.influences[3].weight, 1e-30f);
    QCOMPARE(f.points[4], 4.0f);  // vertex 1's x, after vertex 0's x y z and mesh index
    std::uint32_t index = 0;
    std::memcpy(&index, &f.points[7], sizeof index);
    QCOMPARE(index, 1u);
    QCOMPARE(f.normals[4], 1.0f);
}

void TestInfluenceGroups::seedInfluencesKeepOnlyNonZeroOnes() {
    const std::vector<Influence> influences = {
        {0, 0.0f, {}}, {1, 1.0f, {1, 2, 3}},  // vertex 0: one
        {2, 0.5f, {}}, {3, 0.5f, {}},         // vertex 1: two
        {4, 0.0f, {}}, {5, 0.0f, {}},         // vertex 2: none -> its first slot
    };
    const std::vector<glm::vec3> normals(3, glm::vec3(0, 0, 1));
    const GroupedSeedForm f = groupSeedInfluences(influences, 2, normals, 16);
    QCOMPARE(f.influences.size(), size_t(4));
    QCOMPARE(f.influences[0].joint, 1u);  // vertex 0 first (count 1), then vertex 2
    QCOMPARE(f.influences[1].joint, 4u);
    QCOMPARE(f.influences[2].joint, 2u);
    QCOMPARE(f.influences[3].joint, 3u);
}

QTEST_APPLESS_MAIN(TestInfluenceGroups)
#include "tst_influence_groups.moc"
