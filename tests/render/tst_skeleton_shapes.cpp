// The skeleton overlays' geometry without OpenGL (render/skeleton_shapes.h): bones as tapered
// octahedra (widest a tenth of the way from the head, turning with the joint, a closed solid
// with every face wound outwards) and the joint axis lengths, on hand-computed cases.

#include <QtTest>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <utility>
#include <vector>

#include "render/skeleton_shapes.h"

namespace {

bool near(const glm::vec3& a, const glm::vec3& b) {
    return glm::length(a - b) < 1e-5f;
}

QString text(const glm::vec3& v) {
    return QStringLiteral("(%1, %2, %3)").arg(v.x).arg(v.y).arg(v.z);
}

}  // namespace

class TstSkeletonShapes : public QObject {
    Q_OBJECT
private slots:
    void octahedronIsWidestNearTheHead() {
        // A 2 m bone up +Y from the origin, the joint unrotated: the square sits at y = 0.2
        // with half-side 0.2, its sides along X and Z (X is the first axis across the bone).
        const render::Octahedron o =
            render::boneOctahedron({0, 0, 0}, {0, 2, 0}, glm::quat(1, 0, 0, 0));
        QVERIFY(near(o.head, {0, 0, 0}));
        QVERIFY(near(o.tail, {0, 2, 0}));
        const glm::vec3 expected[4] = {
            {0.2f, 0.2f, -0.2f}, {0.2f, 0.2f, 0.2f}, {-0.2f, 0.2f, 0.2f}, {-0.2f, 0.2f, -0.2f}};
        for (int i = 0; i < 4; ++i)
            QVERIFY2(near(o.ring[size_t(i)], expected[i]), qPrintable(text(o.ring[size_t(i)])));
    }

    void octahedronTurnsWithTheJoint() {
        // The joint turned 90 degrees about the bone: the square turns with it.
        const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
        const render::Octahedron plain =
            render::boneOctahedron({0, 0, 0}, {0, 2, 0}, glm::quat(1, 0, 0, 0));
        const render::Octahedron turned = render::boneOctahedron({0, 0, 0}, {0, 2, 0}, turn);
        for (int i = 0; i < 4; ++i)
            QVERIFY2(near(turned.ring[size_t(i)], turn * plain.ring[size_t(i)]),
                     qPrintable(text(turned.ring[size_t(i)])));
        // Along +X from (1, 1, 1), 0.5 m: the square at x = 1.05, corners 0.05 off the axis
        // in y and z, the joint's Y axis (the first across the bone) giving the sides.
        const render::Octahedron x =
            render::boneOctahedron({1, 1, 1}, {1.5f, 1, 1}, glm::quat(1, 0, 0, 0));
        for (const glm::vec3& corner : x.ring) {
            QVERIFY(std::abs(corner.x - 1.05f) < 1e-5f);
            QVERIFY(std::abs(std::abs(corner.y - 1.0f) - 0.05f) < 1e-5f);
            QVERIFY(std::abs(std::abs(corner.z - 1.0f) - 0.05f) < 1e-5f);
        }
    }

    void widthIsCapped() {
        // 2 m up +Y, at most 0.05 either side: the square keeps its place, not its size.
        const render::Octahedron o =
            render::boneOctahedron({0, 0, 0}, {0, 2, 0}, glm::quat(1, 0, 0, 0), 0.05f);
        QVERIFY(near(o.ring[0], {0.05f, 0.2f, -0.05f}));
        QVERIFY(near(o.ring[2], {-0.05f, 0.2f, 0.05f}));
        // A short bone is narrower than the cap already: unchanged.
        const render::Octahedron s =
            render::boneOctahedron({0, 0, 0}, {0, 0.2f, 0}, glm::quat(1, 0, 0, 0), 0.05f);
        QVERIFY(near(s.ring[0], {0.02f, 0.02f, -0.02f}));
    }

    void trianglesCloseTheSolidFacingOutwards() {
        const glm::quat q = glm::normalize(glm::quat(0.9f, 0.2f, -0.3f, 0.1f));
        const glm::vec3 head(0.3f, -0.2f, 0.5f), tail(1.1f, 0.4f, -0.2f);
        const render::Octahedron o = render::boneOctahedron(head, tail, q);
        const std::array<glm::vec3, 24> t = render::octahedronTriangles(o);
        // A point on the bone inside the solid: every face's normal points away from it.
        const glm::vec3 inside = head + 0.3f * (tail - head);
        std::map<std::pair<int, int>, int> edges;  // by corner index: 0 head, 1-4 ring, 5 tail
        auto index = [&](const glm::vec3& p) {
            if (near(p, o.head)) return 0;
            if (near(p, o.tail)) return 5;
            for (int i = 0; i < 4; ++i)
                if (near(p, o.ring[size_t(i)])) return i + 1;
            return -1;
        };
        for (size_t f = 0; f < 8; ++f) {
            const glm::vec3 a = t[3 * f], b = t[3 * f + 1], c = t[3 * f + 2];
            const glm::vec3 normal = glm::cross(b - a, c - a);
            QVERIFY2(glm::length(normal) > 1e-6f, qPrintable(QString::number(f)));
            QVERIFY2(glm::dot(normal, (a + b + c) / 3.0f - inside) > 0.0f,
                     qPrintable(QStringLiteral("face %1 faces inwards").arg(f)));
            const int ids[3] = {index(a), index(b), index(c)};
            for (int k = 0; k < 3; ++k) {
                QVERIFY(ids[k] >= 0);
                // A directed edge once per face; closed and consistently wound means every
                // directed edge appears once and its reverse once.
                ++edges[{ids[k], ids[(k + 1) % 3]}];
            }
        }
        QCOMPARE(edges.size(), size_t(24));  // 12 edges, both directions
        for (const auto& [edge, count] : edges) {
            QCOMPARE(count, 1);
            QVERIFY(edges.count({edge.second, edge.first}) == 1);
        }
    }

    void zeroLengthBoneCollapses() {
        const render::Octahedron o =
            render::boneOctahedron({1, 2, 3}, {1, 2, 3}, glm::quat(1, 0, 0, 0));
        for (const glm::vec3& p : render::octahedronTriangles(o)) QVERIFY(near(p, {1, 2, 3}));
    }

    void relationshipBonesLeaveAnUnweightedParent() {
        // 0 (weights nothing) - 1 (10 vertices) - 2 (none) - 4; 1 - 3.
        const std::vector<int> parents{-1, 0, 1, 1, 2};
        const std::vector<int> influenced{0, 10, 0, 5, 7};
        const std::vector<unsigned char> link = render::relationshipBones(parents, influenced);
        QCOMPARE(link, (std::vector<unsigned char>{0, 1, 0, 0, 1}));
        // Counts missing past the end weight nothing.
        QCOMPARE(render::relationshipBones(parents, std::vector<int>{3}),
                 (std::vector<unsigned char>{0, 0, 1, 1, 1}));
    }

    void axisLengthsAreHalfTheShortestBone() {
        // 0 -> 1 (1 m) -> 2 (0.2 m); 3 alone; 4 a child of 0 in the same place (no length).
        const std::vector<glm::vec3> positions = {
            {0, 0, 0}, {0, 1, 0}, {0, 1.2f, 0}, {5, 0, 0}, {0, 0, 0}};
        const std::vector<int> parents = {-1, 0, 1, -1, 0};
        const std::vector<float> l = render::jointAxisLengths(positions, parents, 0.07f);
        QCOMPARE(l.size(), size_t(5));
        const float expected[5] = {0.5f, 0.1f, 0.1f, 0.07f, 0.07f};
        for (size_t j = 0; j < 5; ++j)
            QVERIFY2(std::abs(l[j] - expected[j]) < 1e-6f,
                     qPrintable(QStringLiteral("joint %1: %2").arg(j).arg(l[j])));
        QVERIFY(render::jointAxisLengths({}, {}, 1.0f).empty());
        // Capped at 0.3: joint 0 (0.5) comes down to it, the others stay.
        const std::vector<float> capped = render::jointAxisLengths(positions, parents, 0.07f, 0.3f);
        const float expectedCapped[5] = {0.3f, 0.1f, 0.1f, 0.07f, 0.07f};
        for (size_t j = 0; j < 5; ++j) QVERIFY(std::abs(capped[j] - expectedCapped[j]) < 1e-6f);
    }
};

QTEST_APPLESS_MAIN(TstSkeletonShapes)
#include "tst_skeleton_shapes.moc"
