// render::jointDotSizes() without OpenGL: joint dots sized by the on-screen length of their
// shortest bone (0.6 of it, between 3 px and the largest size), on hand-computed cases.
// Seen before: every dot had the same size, and on the hands they buried the fingers.

#include <QtTest>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "render/skeleton_overlay.h"

namespace {

// World x, y in [-2, 2] onto the whole 800 x 800 viewport: 200 px per unit.
glm::mat4 orthoView() {
    return glm::scale(glm::mat4(1.0f), glm::vec3(0.5f, 0.5f, 0.5f));
}

}  // namespace

class TstJointDotSizes : public QObject {
    Q_OBJECT
private slots:
    void shortestBoneSetsTheSize() {
        // 0 -- 1 m -- 1 -- 1 cm -- 2: bones of 200 px and 2 px on screen.
        const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1.01f, 0, 0}};
        const std::vector<int> parents = {-1, 0, 1};
        const std::vector<float> sizes =
            render::jointDotSizes(positions, parents, orthoView(), {800, 800}, 10.0f);
        QCOMPARE(sizes.size(), size_t(3));
        QCOMPARE(sizes[0], 10.0f);  // 0.6 x 200 px, capped at the largest size
        QCOMPARE(sizes[1], 3.0f);   // its shortest bone is 2 px: 1.2 px, raised to 3
        QCOMPARE(sizes[2], 3.0f);
    }

    void inBetweenIsSixTenthsOfTheBone() {
        // A bone of 0.05 m: 10 px on screen, the dots 6 px.
        const std::vector<glm::vec3> positions = {{0, 0, 0}, {0, 0.05f, 0}};
        const std::vector<float> sizes = render::jointDotSizes(positions, std::vector<int>{-1, 0},
                                                               orthoView(), {800, 800}, 10.0f);
        QVERIFY(std::abs(sizes[0] - 6.0f) < 1e-3f);
        QVERIFY(std::abs(sizes[1] - 6.0f) < 1e-3f);
    }

    void jointsWithoutBonesKeepTheLargestSize() {
        const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 1, 0}};
        const std::vector<float> sizes = render::jointDotSizes(positions, std::vector<int>{-1, -1},
                                                               orthoView(), {800, 800}, 9.0f);
        QCOMPARE(sizes, (std::vector<float>{9.0f, 9.0f}));
        QVERIFY(render::jointDotSizes({}, {}, orthoView(), {800, 800}, 9.0f).empty());
    }

    void boneBehindTheEyeIsLeftOut() {
        // A perspective view from z = 2 looking down -z: joint 1 at z = 3 lies behind it.
        const glm::mat4 viewProj =
            glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 10.0f) *
            glm::lookAt(glm::vec3(0, 0, 2), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
        const std::vector<glm::vec3> positions = {{0, 0, 0}, {0, 0.001f, 3}};
        const std::vector<float> sizes =
            render::jointDotSizes(positions, std::vector<int>{-1, 0}, viewProj, {800, 800}, 8.0f);
        QCOMPARE(sizes, (std::vector<float>{8.0f, 8.0f}));
    }
};

QTEST_APPLESS_MAIN(TstJointDotSizes)
#include "tst_joint_dot_sizes.moc"
