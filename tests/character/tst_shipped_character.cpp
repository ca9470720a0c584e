// The shipped character in data_skinning/: skeleton, mesh topology, weights, bind residual
// and every animation (see docs/character.md and tools/character_generator/).
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/character.h"
#include "core/io/animation_io.h"
#include "core/io/skeleton_io.h"
#include "core/quaternion.h"
#include "test_config.h"

namespace fs = std::filesystem;

namespace {

const fs::path kData = SKIN_SHIPPED_DATA_DIR;
constexpr int kJoints = 62;

struct Clip {
    const char* name;
    int minFrames;
    bool loops;
};
const Clip kClips[] = {{"bind_pose", 1, false}, {"walk", 50, true}, {"run", 50, true},
                       {"wave", 50, true},      {"jump", 50, true}, {"idle", 50, true},
                       {"twist", 50, true}};

}  // namespace

class TestShippedCharacter : public QObject {
    Q_OBJECT

private:
    std::optional<core::Character> m_character;

    const core::SkinnedMesh& mesh() const { return m_character->mesh; }
    const core::Skeleton& skeleton() const { return m_character->skeleton; }

private slots:
    void initTestCase() {
        core::Report report;
        m_character = core::loadCharacter(kData / "mesh" / "body.basemesh", report);
        QVERIFY2(m_character.has_value(), report.text().c_str());
        QVERIFY2(!report.hasWarnings(), report.text().c_str());
    }

    // --- skeleton ---------------------------------------------------------------------
    void skeletonHas62NamedJoints() {
        QCOMPARE(skeleton().jointCount(), kJoints);
        QVERIFY(!skeleton().isFlat());
        QCOMPARE(static_cast<int>(skeleton().roots().size()), 1);
        QVERIFY(m_character->bindPoseSource == core::BindPoseSource::SkeletonFile);
        int deepest = 0;
        for (int j = 0; j < kJoints; ++j) deepest = std::max(deepest, skeleton().depth(j));
        QVERIFY2(deepest >= 8, "a real hierarchy: root .. distal phalanx is 9+ levels deep");
    }

    void joint_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("parent");
        const char* rows[][2] = {{"hips", "root"},
                                 {"spine_03", "spine_02"},
                                 {"head", "neck_02"},
                                 {"jaw", "head"},
                                 {"eye_l", "head"},
                                 {"clavicle_r", "spine_03"},
                                 {"forearm_l", "upperarm_l"},
                                 {"forearm_twist_l", "forearm_l"},
                                 {"hand_r", "forearm_r"},
                                 {"thumb_03_l", "thumb_02_l"},
                                 {"index_01_r", "hand_r"},
                                 {"pinky_03_l", "pinky_02_l"},
                                 {"shin_l", "thigh_l"},
                                 {"toe_r", "foot_r"}};
        for (const auto& r : rows) QTest::newRow(r[0]) << r[0] << r[1];
    }
    void joint() {
        QFETCH(QString, name);
        QFETCH(QString, parent);
        const int j = skeleton().findJoint(name.toStdString());
        QVERIFY2(j >= 0, qPrintable(name));
        const int p = skeleton().parent(j);
        QVERIFY(p >= 0);
        QCOMPARE(QString::fromStdString(skeleton().name(p)), parent);
    }

    void proportions() {
        const glm::vec3 lo = mesh().boundsMin(), hi = mesh().boundsMax();
        QVERIFY2(std::abs(lo.y) < 0.01f, "feet on the ground (y = 0)");
        QVERIFY2(hi.y > 1.70f && hi.y < 1.80f, "about 1.75 m tall, Y up");
        QVERIFY2(hi.x - lo.x > 1.6f && hi.x - lo.x < 1.9f, "T-pose arm span ~ height");
        QVERIFY2(hi.z - lo.z < 0.45f, "depth of a human, not a blob");
        const core::Pose& bind = m_character->bindPose;
        auto at = [&](const char* n) {
            return bind.positions[static_cast<size_t>(skeleton().findJoint(n))];
        };
        QVERIFY(at("head").y > at("neck_01").y && at("neck_01").y > at("hips").y);
        QVERIFY(at("hips").y > at("shin_l").y && at("shin_l").y > at("foot_l").y);
        QVERIFY(at("hand_l").x > at("forearm_l").x && at("hand_r").x < at("forearm_r").x);
    }

    // --- mesh ---------------------------------------------------------------------------
    void meshSize() {
        QVERIFY(mesh().vertexCount() >= 15000 && mesh().vertexCount() <= 40000);
        QCOMPARE(mesh().triangleCount(), mesh().faceCount());  // all triangles
        QCOMPARE(mesh().influencesPerVertex(), 4);
    }

    void watertightAndManifold() {
        const auto tris = mesh().triangles();
        const auto pos = mesh().positions();
        std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
        int degenerate = 0;
        double volume = 0.0;
        for (size_t t = 0; t < tris.size(); t += 3) {
            const std::uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
            const glm::dvec3 pa(pos[a]), pb(pos[b]), pc(pos[c]);
            if (a == b || b == c || a == c ||
                0.5 * glm::length(glm::cross(pb - pa, pc - pa)) < 1e-12)
                ++degenerate;
            volume += glm::dot(pa, glm::cross(pb, pc)) / 6.0;
            edges.insert(edges.end(), {{a, b}, {b, c}, {c, a}});
        }
        QCOMPARE(degenerate, 0);
        std::sort(edges.begin(), edges.end());
        int repeated = 0, open = 0;
        for (size_t i = 0; i < edges.size(); ++i) {
            if (i + 1 < edges.size() && edges[i] == edges[i + 1]) ++repeated;
            if (!std::binary_search(edges.begin(), edges.end(),
                                    std::make_pair(edges[i].second, edges[i].first)))
                ++open;
        }
        QCOMPARE(repeated, 0);  // each directed edge once: manifold, consistently oriented
        QCOMPARE(open, 0);      // and its opposite exists: closed (watertight)
        // Every vertex's fan is one disk.
        std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> fan(pos.size());
        for (size_t t = 0; t < tris.size(); t += 3)
            for (int k = 0; k < 3; ++k)
                fan[tris[t + k]].emplace_back(tris[t + (k + 1) % 3], tris[t + (k + 2) % 3]);
        int pinched = 0;
        for (auto& f : fan) {
            QVERIFY(!f.empty());  // no unused vertex
            std::map<std::uint32_t, std::uint32_t> next(f.begin(), f.end());
            std::uint32_t cur = f.front().first;
            size_t steps = 0;
            do {
                cur = next[cur];
                ++steps;
            } while (cur != f.front().first && steps <= f.size());
            if (steps != f.size()) ++pinched;
        }
        QCOMPARE(pinched, 0);
        // One closed genus-0 surface (V - E + F = 2), facing outwards (positive volume).
        const int euler =
            mesh().vertexCount() - static_cast<int>(edges.size() / 2) + mesh().triangleCount();
        QCOMPARE(euler, 2);
        QVERIFY2(volume > 0.03 && volume < 0.12, "outward orientation, a human's volume in m^3");
    }

    // No folded triangles: each faces within ~72 degrees of its corners' vertex normals.
    void noFolds() {
        const auto tris = mesh().triangles();
        const auto pos = mesh().positions();
        const auto normals = mesh().normals();
        int folded = 0;
        for (size_t t = 0; t < tris.size(); t += 3) {
            const glm::vec3 n =
                glm::cross(pos[tris[t + 1]] - pos[tris[t]], pos[tris[t + 2]] - pos[tris[t]]);
            const glm::vec3 avg = normals[tris[t]] + normals[tris[t + 1]] + normals[tris[t + 2]];
            if (glm::dot(n, avg) < 0.3f * glm::length(n) * glm::length(avg)) ++folded;
        }
        QCOMPARE(folded, 0);
    }

    void uvsInRange() {
        for (const glm::vec2& uv : mesh().uvs())
            QVERIFY(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f);
    }

    void texture() {
        QFile png(QString::fromStdString((kData / "texture" / "texture.png").string()));
        QVERIFY(png.open(QIODevice::ReadOnly));
        QVERIFY(png.size() > 4096);
        QCOMPARE(png.read(8), QByteArray("\x89PNG\r\n\x1a\n", 8));
    }

    // --- weights ------------------------------------------------------------------------
    void weightsNormalised() {
        for (int v = 0; v < mesh().vertexCount(); ++v) {
            double sum = 0.0;
            std::set<std::uint32_t> joints;
            for (const core::Influence& in : mesh().influences(v)) {
                QVERIFY(in.weight >= 0.0f);
                if (in.weight == 0.0f) continue;
                QVERIFY(in.joint < static_cast<std::uint32_t>(kJoints));
                QVERIFY2(joints.insert(in.joint).second, "a joint twice in one vertex");
                sum += in.weight;
            }
            QVERIFY2(std::abs(sum - 1.0) < 1e-6,
                     qPrintable(QString("vertex %1: sum %2").arg(v).arg(sum)));
        }
    }

    void weightsOnDeformingJoints() {
        for (const char* n : {"root", "head_end"}) {
            const auto j = static_cast<std::uint32_t>(skeleton().findJoint(n));
            for (const core::Influence& in : mesh().influences())
                QVERIFY2(in.weight == 0.0f || in.joint != j, n);
        }
    }

    // Neighbouring vertices carry similar weights (no rigid cuts): the L1 distance of the
    // two weight vectors along an edge, 2 for a cut between two bones, stays below 1.3
    // everywhere (the largest are at finger knuckles, one edge long) and below 0.5 on
    // 98% of the edges.
    void weightsSmooth() {
        const auto tris = mesh().triangles();
        double worst = 0.0;
        size_t sharp = 0, count = 0;
        for (size_t t = 0; t < tris.size(); t += 3)
            for (int k = 0; k < 3; ++k) {
                std::map<std::uint32_t, double> d;
                for (const auto& in : mesh().influences(static_cast<int>(tris[t + k])))
                    d[in.joint] += in.weight;
                for (const auto& in : mesh().influences(static_cast<int>(tris[t + (k + 1) % 3])))
                    d[in.joint] -= in.weight;
                double l1 = 0.0;
                for (const auto& [j, x] : d) l1 += std::abs(x);
                worst = std::max(worst, l1);
                sharp += l1 > 0.5 ? 1 : 0;
                ++count;
            }
        qInfo("largest weight change along an edge %.3f; %.2f%% of edges above 0.5", worst,
              100.0 * static_cast<double>(sharp) / static_cast<double>(count));
        QVERIFY(worst < 1.3);
        QVERIFY(static_cast<double>(sharp) < 0.02 * static_cast<double>(count));
    }

    // Vertices led by a distal phalanx are weighted to that finger (and the hand) only.
    void fingersFollowPhalanges_data() {
        QTest::addColumn<QString>("finger");
        for (const char* f : {"thumb_l", "index_l", "middle_l", "ring_l", "pinky_l", "thumb_r",
                              "index_r", "middle_r", "ring_r", "pinky_r"})
            QTest::newRow(f) << f;
    }
    void fingersFollowPhalanges() {
        QFETCH(QString, finger);
        const std::string base = finger.toStdString().substr(0, finger.size() - 2);
        const std::string side = finger.toStdString().substr(finger.size() - 2);
        const int tip = skeleton().findJoint(base + "_03" + side);
        QVERIFY(tip >= 0);
        int led = 0;
        for (int v = 0; v < mesh().vertexCount(); ++v) {
            const auto in = mesh().influences(v);
            if (static_cast<int>(in[static_cast<size_t>(mesh().dominantSlot(v))].joint) != tip)
                continue;
            ++led;
            for (const core::Influence& i : in) {
                if (i.weight == 0.0f) continue;
                const std::string n = skeleton().name(static_cast<int>(i.joint));
                QVERIFY2(n.rfind(base, 0) == 0 || n == "hand" + side,
                         qPrintable(QString::fromStdString(n + " on " + base + "_03" + side)));
            }
        }
        QVERIFY2(led >= 12, "the distal phalanx leads a fingertip's worth of vertices");
    }

    void bindResidual() {
        const float r = core::bindResidual(*m_character);
        qInfo("bind residual %.3g m", static_cast<double>(r));
        QVERIFY(r <= 1e-6f);
    }

    // --- animations ---------------------------------------------------------------------
    void animation_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("minFrames");
        QTest::addColumn<bool>("loops");
        for (const Clip& c : kClips) QTest::newRow(c.name) << c.name << c.minFrames << c.loops;
    }
    void animation() {
        QFETCH(QString, name);
        QFETCH(int, minFrames);
        QFETCH(bool, loops);
        core::Report report;
        const auto clip = core::io::readAnimationFile(
            kData / "anim" / (name.toStdString() + ".animation"), kJoints, report);
        QVERIFY2(clip.has_value(), report.text().c_str());
        QVERIFY2(!report.hasWarnings(), report.text().c_str());
        QCOMPARE(clip->jointCount(), kJoints);
        QCOMPARE(clip->keyRate(), 25.0f);
        QVERIFY(clip->frameCount() >= minFrames);
        if (!loops) QCOMPARE(clip->frameCount(), 1);
        const core::Skeleton& sk = skeleton();
        const core::Pose& bind = m_character->bindPose;
        const int n = clip->frameCount();
        // Per key: finite, unit, bones keep their bind lengths (rigid forward kinematics).
        for (int f = 0; f < n; ++f) {
            const core::Pose& k = clip->key(f);
            for (int j = 0; j < kJoints; ++j) {
                const glm::vec3 p = k.positions[static_cast<size_t>(j)];
                const glm::quat q = k.orientations[static_cast<size_t>(j)];
                QVERIFY(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
                QVERIFY(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) &&
                        std::isfinite(q.w));
                QVERIFY(std::abs(glm::length(q) - 1.0f) < 1e-5f);
                const int parent = sk.parent(j);
                if (parent < 0) continue;
                const float len = glm::length(p - k.positions[static_cast<size_t>(parent)]);
                const float bindLen = glm::length(bind.positions[static_cast<size_t>(j)] -
                                                  bind.positions[static_cast<size_t>(parent)]);
                QVERIFY(std::abs(len - bindLen) < 1e-4f);
                // The joint sits where its parent's frame puts it (no flipped joints).
                const glm::vec3 expected =
                    k.positions[static_cast<size_t>(parent)] +
                    core::applyRotation(k.orientations[static_cast<size_t>(parent)],
                                        bind.positions[static_cast<size_t>(j)] -
                                            bind.positions[static_cast<size_t>(parent)]);
                QVERIFY(glm::length(expected - p) < 1e-4f);
            }
        }
        if (n == 1) {
            for (int j = 0; j < kJoints; ++j) {
                QVERIFY(glm::length(clip->key(0).positions[static_cast<size_t>(j)] -
                                    bind.positions[static_cast<size_t>(j)]) < 1e-6f);
                QVERIFY(std::abs(glm::dot(clip->key(0).orientations[static_cast<size_t>(j)],
                                          bind.orientations[static_cast<size_t>(j)])) >
                        1.0f - 1e-6f);
            }
            return;
        }
        // Steps between consecutive keys, the wrap from the last key to key 0 included.
        auto step = [&](int a, int b, float& maxMove, float& maxTurn, float& minDot) {
            maxMove = 0.0f, maxTurn = 0.0f, minDot = 1.0f;
            for (int j = 0; j < kJoints; ++j) {
                const size_t i = static_cast<size_t>(j);
                maxMove = std::max(
                    maxMove, glm::length(clip->key(b).positions[i] - clip->key(a).positions[i]));
                const float d =
                    glm::dot(clip->key(a).orientations[i], clip->key(b).orientations[i]);
                minDot = std::min(minDot, d);
                maxTurn = std::max(maxTurn, 2.0f * std::acos(std::min(1.0f, std::abs(d))));
            }
        };
        float largestMove = 0.0f, largestTurn = 0.0f;
        for (int f = 0; f + 1 < n; ++f) {
            float move, turn, minDot;
            step(f, f + 1, move, turn, minDot);
            QVERIFY2(minDot >= 0.0f,
                     qPrintable(
                         QString("quaternion sign jump between keys %1 and %2").arg(f).arg(f + 1)));
            QVERIFY2(move * 25.0f < 10.0f,
                     qPrintable(QString("a joint faster than 10 m/s at key %1").arg(f)));
            QVERIFY2(turn < glm::radians(40.0f),
                     qPrintable(QString("a joint turns > 40 degrees at key %1").arg(f)));
            largestMove = std::max(largestMove, move);
            largestTurn = std::max(largestTurn, turn);
        }
        float wrapMove, wrapTurn, wrapDot;
        step(n - 1, 0, wrapMove, wrapTurn, wrapDot);
        qInfo("%s: %d keys, largest step %.4f m / %.2f deg, loop step %.4f m / %.2f deg",
              qPrintable(name), n, static_cast<double>(largestMove),
              static_cast<double>(glm::degrees(largestTurn)), static_cast<double>(wrapMove),
              static_cast<double>(glm::degrees(wrapTurn)));
        QVERIFY2(wrapDot >= 0.0f, "sign jump from the last key to key 0");
        QVERIFY2(wrapMove <= 1.5f * largestMove + 1e-4f, "the loop pops (position)");
        QVERIFY2(wrapTurn <= 1.5f * largestTurn + 1e-3f, "the loop pops (orientation)");
        QVERIFY2(largestMove > 1e-3f, "the clip moves");
    }
};

QTEST_APPLESS_MAIN(TestShippedCharacter)
#include "tst_shipped_character.moc"
