// Clip authoring. Signs (character faces +Z, its left is +X, Y up; s = +1 left, -1 right):
// arm down = rot(Z, -s a); shoulder forward swing = rot(X, -a) applied after it; elbow
// flexion = rot(Y, -s a); hip flexion = rot(X, -a); knee flexion = rot(X, +a); ankle
// dorsiflexion = rot(X, -a); spine forward lean = rot(X, +a); finger curl = rot(Z, -s a).
#include "animation_clips.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace chargen {
namespace {

constexpr double kPi = std::numbers::pi;

std::string J(const char* base, int s) {
    return std::string(base) + (s > 0 ? "_l" : "_r");
}

void applyJ(LocalPose& p, const char* base, int s, const glm::dquat& q) {
    p.apply(J(base, s).c_str(), q);
}

glm::dquat armDown(int s, double deg) {
    return rot(kZ, -s * deg);
}

// Upper arm: hang by `down` degrees, then swing forward by `swing` degrees.
void setArm(LocalPose& p, int s, double down, double swing, double elbow) {
    p[J("upperarm", s).c_str()] = rot(kX, -swing) * armDown(s, down);
    p[J("forearm", s).c_str()] = rot(kY, -s * elbow);
}

// Curl of the four fingers (per phalanx) and of the thumb.
void curlHand(LocalPose& p, int s, double a1, double a2, double a3, double thumb) {
    for (const char* f : {"index", "middle", "ring", "pinky"}) {
        const std::string base(f);
        applyJ(p, (base + "_01").c_str(), s, rot(kZ, -s * a1));
        applyJ(p, (base + "_02").c_str(), s, rot(kZ, -s * a2));
        applyJ(p, (base + "_03").c_str(), s, rot(kZ, -s * a3));
    }
    const Rig& r = rig();
    const glm::dvec3 dir =
        r.bindPositions[r.find(J("thumb_03", s))] - r.bindPositions[r.find(J("thumb_02", s))];
    const glm::dvec3 axis = glm::cross(dir, glm::dvec3(0, -1, 0));
    applyJ(p, "thumb_02", s, rot(axis, thumb));
    applyJ(p, "thumb_03", s, rot(axis, thumb));
}

void relaxedHands(LocalPose& p, double amount = 1.0) {
    for (int s : {1, -1}) curlHand(p, s, 8 * amount, 14 * amount, 10 * amount, 10 * amount);
}

void setLeg(LocalPose& p, int s, double hip, double knee, double dorsi, double toe) {
    p[J("thigh", s).c_str()] = rot(kX, -hip);
    p[J("shin", s).c_str()] = rot(kX, knee);
    p[J("foot", s).c_str()] = rot(kX, -dorsi);
    p[J("toe", s).c_str()] = rot(kX, -toe);
}

double pos(double v) {
    return v > 0.0 ? v : 0.0;
}

LocalPose walk(double t) {
    LocalPose p;
    const double phi = 2 * kPi * 2 * t;  // two gait cycles per clip
    for (int s : {1, -1}) {
        const double psi = phi + (s > 0 ? 0.0 : kPi);
        const double hip = 4 + 21 * std::sin(psi);
        const double knee = 4 + 55 * std::pow(pos(std::cos(psi + 0.55)), 2) +
                            12 * std::pow(pos(std::cos(psi - 2.0)), 4);
        const double push = std::pow(pos(std::cos(psi + 1.9)), 3);
        setLeg(p, s, hip, knee, 0.85 * (knee - hip) - 12 * push, 20 * push);
        setArm(p, s, 72, -16 * std::sin(psi), 12 + 10 * pos(-std::sin(psi)));
    }
    p["hips"] = rot(kY, -5 * std::sin(phi)) * rot(kZ, 2.5 * std::sin(2 * phi));
    p["spine_01"] = rot(kY, 3 * std::sin(phi)) * rot(kX, 2);
    p["spine_02"] = rot(kY, 3 * std::sin(phi)) * rot(kX, 1.5);
    p["neck_01"] = rot(kX, -2);
    p["head"] = rot(kY, -1 * std::sin(phi)) * rot(kX, -1);
    relaxedHands(p);
    p.rootOffset.x = -0.015 * std::cos(phi);
    plantFeet(p);
    return p;
}

LocalPose run(double t) {
    LocalPose p;
    const double phi = 2 * kPi * 3 * t;  // three strides per clip
    for (int s : {1, -1}) {
        const double psi = phi + (s > 0 ? 0.0 : kPi);
        const double hip = 12 + 30 * std::sin(psi);
        const double knee = 20 + 75 * std::pow(pos(std::cos(psi + 0.7)), 2) +
                            15 * std::pow(pos(std::cos(psi - 2.0)), 4);
        const double push = std::pow(pos(std::cos(psi + 2.0)), 3);
        setLeg(p, s, hip, knee, 0.7 * (knee - hip) - 20 * push, 15 * push);
        setArm(p, s, 66, -30 * std::sin(psi), 85 + 10 * std::sin(psi));
        curlHand(p, s, 45, 65, 45, 25);
    }
    p["hips"] = rot(kY, -8 * std::sin(phi)) * rot(kX, 4);
    p["spine_01"] = rot(kY, 5 * std::sin(phi)) * rot(kX, 4);
    p["spine_02"] = rot(kY, 5 * std::sin(phi)) * rot(kX, 3);
    p["neck_01"] = rot(kX, -5);
    p["head"] = rot(kY, -2 * std::sin(phi)) * rot(kX, -4);
    p.rootOffset.x = -0.012 * std::cos(phi);
    plantFeet(p);
    p.rootOffset.y += 0.03 * pos(std::sin(2 * phi - 0.6));  // flight phases
    return p;
}

LocalPose wave(double t) {
    LocalPose p;
    const double raise = curve(t, {{0, 0}, {0.25, 1}, {0.8, 1}, {1, 0}});
    const double amp = curve(t, {{0, 0}, {0.25, 0}, {0.32, 1}, {0.73, 1}, {0.8, 0}, {1, 0}});
    const double w = std::sin(2 * kPi * 8 * t);
    setArm(p, 1, 72, 0, 12);
    // Right arm: from hanging to raised 20 degrees above horizontal, turned out 90 degrees
    // so the elbow bends upwards and the palm faces forward.
    const glm::dquat down = armDown(-1, 72);
    const glm::dquat up = armDown(-1, -20) * rot(kX, -90);
    p["upperarm_r"] = glm::slerp(down, up, raise);
    p["forearm_r"] = rot(kY, raise * 95 + amp * 25 * w);
    p["hand_r"] = rot(kY, amp * 20 * std::sin(2 * kPi * 8 * t - 0.8));
    p["spine_02"] = rot(kZ, -3 * raise);
    p["neck_01"] = rot(kZ, 2 * raise);
    p["head"] = rot(kZ, 4 * raise) * rot(kY, -6 * raise);
    for (int s : {1, -1}) setLeg(p, s, 0, 3, 3, 0);
    curlHand(p, 1, 8, 14, 10, 10);
    curlHand(p, -1, 8 * (1 - raise), 14 * (1 - raise), 10 * (1 - raise), 10 * (1 - raise));
    plantFeet(p);
    return p;
}

LocalPose jump(double t) {
    LocalPose p;
    constexpr double kTakeoff = 0.38, kLanding = 0.60, kDuration = 2.4, kG = 9.81;
    const double k = curve(t, {{0, 0},
                               {0.12, 0},
                               {0.30, 1},
                               {kTakeoff, 0},
                               {0.49, 0.35},
                               {kLanding, 0.05},
                               {0.68, 0.85},
                               {0.88, 0},
                               {1, 0}});
    const double point = curve(t, {{0, 0}, {0.36, 0}, {0.41, 1}, {0.55, 1}, {kLanding, 0}, {1, 0}});
    const double swing = curve(t, {{0, 0},
                                   {0.10, 0},
                                   {0.30, -30},
                                   {0.50, 110},
                                   {0.56, 110},
                                   {0.68, 10},
                                   {0.76, -5},
                                   {0.9, 0},
                                   {1, 0}});
    for (int s : {1, -1}) {
        setLeg(p, s, 62 * k, 80 * k, 34 * k - 28 * point, 0);
        setArm(p, s, 72, swing, 15 + 12 * k);
    }
    p["spine_01"] = rot(kX, 10 * k);
    p["spine_02"] = rot(kX, 6 * k);
    p["neck_01"] = rot(kX, -8 * k);
    relaxedHands(p);
    plantFeet(p);
    if (t > kTakeoff && t < kLanding) {  // ballistic flight between take-off and landing
        const double air = (kLanding - kTakeoff) * kDuration;
        const double tau = (t - kTakeoff) * kDuration;
        p.rootOffset.y += 0.5 * kG * air * tau - 0.5 * kG * tau * tau;
    }
    return p;
}

LocalPose idle(double t) {
    LocalPose p;
    const double phi = 2 * kPi * t;
    const double breath = std::sin(2 * phi);
    p["spine_03"] = rot(kX, -1.2 * breath);
    p["neck_01"] = rot(kX, 1.0 * breath);
    for (int s : {1, -1}) {
        applyJ(p, "clavicle", s, rot(kZ, s * 1.2 * (1 + breath)));
        setArm(p, s, 74, 3 * std::sin(phi + 0.5), 10 + 2 * std::sin(phi));
        const double unloaded = 0.5 * (1 - s * std::sin(phi));
        setLeg(p, s, 2 + 3 * unloaded, 3 + 8 * unloaded, 1 + 5 * unloaded, 0);
    }
    p["hips"] = rot(kZ, -2 * std::sin(phi));
    p["spine_01"] = rot(kZ, 1.5 * std::sin(phi));
    const double look = 12 * std::sin(phi + 1);
    p["head"] = rot(kY, look) * rot(kX, 3 * std::sin(2 * phi + 0.4));
    p["eye_l"] = rot(kY, 0.5 * look);
    p["eye_r"] = rot(kY, 0.5 * look);
    p["jaw"] = rot(kX, curve(t, {{0, 0}, {0.45, 0}, {0.5, 5}, {0.58, 0}, {1, 0}}));
    relaxedHands(p);
    p.rootOffset.x = 0.012 * std::sin(phi);
    plantFeet(p);
    return p;
}

LocalPose twist(double t) {
    LocalPose p;
    const double angle = 90.0 * (1.0 - std::cos(2 * kPi * t));  // 0 -> 180 -> 0 degrees
    p["forearm_l"] = rot(kX, angle);
    p["forearm_r"] = rot(kX, -angle);
    return p;
}

}  // namespace

const std::vector<ClipDef>& clipDefs() {
    static const std::vector<ClipDef> defs = {{"bind_pose", 1}, {"walk", 50}, {"run", 54},
                                              {"wave", 75},     {"jump", 60}, {"idle", 100},
                                              {"twist", 100}};
    return defs;
}

std::vector<WorldPose> makeClip(const std::string& name) {
    int frames = 0;
    for (const ClipDef& d : clipDefs())
        if (d.name == name) frames = d.frames;
    std::vector<WorldPose> keys;
    for (int f = 0; f < frames; ++f) {
        const double t = static_cast<double>(f) / frames;
        LocalPose p;
        if (name == "walk")
            p = walk(t);
        else if (name == "run")
            p = run(t);
        else if (name == "wave")
            p = wave(t);
        else if (name == "jump")
            p = jump(t);
        else if (name == "idle")
            p = idle(t);
        else if (name == "twist")
            p = twist(t);
        keys.push_back(forwardKinematics(p));
    }
    return keys;
}

}  // namespace chargen
