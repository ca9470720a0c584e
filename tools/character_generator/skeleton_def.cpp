// Joint table of the shipped character. Proportions follow a 1.75 m adult in a T-pose with
// palms down: hips at 0.98 m, shoulders at 1.42 m, arm span ~1.75 m, foot length ~0.26 m.
#include "skeleton_def.h"

#include <cstdio>
#include <cstdlib>

namespace chargen {
namespace {

struct JointRow {
    const char* name;    // "_l" suffix = mirrored to "_r"
    const char* parent;  // nullptr for the root
    double x, y, z;
    bool deforms;
};

// Centre line, then the left arm and leg (mirrored afterwards), in index order.
const JointRow kCentre[] = {
    {"root", nullptr, 0.0, 0.0, 0.0, false},
    {"hips", "root", 0.0, 0.98, 0.0, true},
    {"spine_01", "hips", 0.0, 1.07, -0.005, true},
    {"spine_02", "spine_01", 0.0, 1.17, -0.012, true},
    {"spine_03", "spine_02", 0.0, 1.29, -0.015, true},
    {"neck_01", "spine_03", 0.0, 1.465, -0.025, true},
    {"neck_02", "neck_01", 0.0, 1.525, -0.018, true},
    {"head", "neck_02", 0.0, 1.585, -0.01, true},
    {"head_end", "head", 0.0, 1.75, 0.0, false},
    {"jaw", "head", 0.0, 1.605, 0.02, true},
    {"eye_l", "head", 0.033, 1.672, 0.074, true},
    {"eye_r", "head", -0.033, 1.672, 0.074, true},
};

const JointRow kArm[] = {
    {"clavicle_l", "spine_03", 0.03, 1.42, 0.012, true},
    {"upperarm_l", "clavicle_l", 0.175, 1.42, -0.02, true},
    {"upperarm_twist_l", "upperarm_l", 0.315, 1.42, -0.02, true},
    {"forearm_l", "upperarm_l", 0.455, 1.42, -0.02, true},
    {"forearm_twist_l", "forearm_l", 0.5775, 1.42, -0.02, true},
    {"hand_l", "forearm_l", 0.70, 1.42, -0.02, true},
    {"thumb_01_l", "hand_l", 0.718, 1.408, 0.006, true},
    {"thumb_02_l", "thumb_01_l", 0.752, 1.401, 0.036, true},
    {"thumb_03_l", "thumb_02_l", 0.778, 1.397, 0.056, true},
    {"index_01_l", "hand_l", 0.789, 1.418, 0.009, true},
    {"index_02_l", "index_01_l", 0.8285, 1.418, 0.0146, true},
    {"index_03_l", "index_02_l", 0.8532, 1.418, 0.018, true},
    {"middle_01_l", "hand_l", 0.793, 1.419, -0.0105, true},
    {"middle_02_l", "middle_01_l", 0.838, 1.419, -0.0097, true},
    {"middle_03_l", "middle_02_l", 0.866, 1.419, -0.0092, true},
    {"ring_01_l", "hand_l", 0.789, 1.418, -0.030, true},
    {"ring_02_l", "ring_01_l", 0.8308, 1.418, -0.0337, true},
    {"ring_03_l", "ring_02_l", 0.8577, 1.418, -0.0361, true},
    {"pinky_01_l", "hand_l", 0.779, 1.416, -0.048, true},
    {"pinky_02_l", "pinky_01_l", 0.8113, 1.416, -0.0549, true},
    {"pinky_03_l", "pinky_02_l", 0.8309, 1.416, -0.0591, true},
};

const JointRow kLeg[] = {
    {"thigh_l", "hips", 0.09, 0.93, 0.0, true},
    {"shin_l", "thigh_l", 0.095, 0.505, 0.008, true},
    {"foot_l", "shin_l", 0.10, 0.085, -0.012, true},
    {"toe_l", "foot_l", 0.105, 0.022, 0.125, true},
};

std::string mirrored(const char* name) {
    std::string s(name);
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_l") == 0) s[s.size() - 1] = 'r';
    return s;
}

Rig buildRig() {
    struct Entry {
        std::string name, parent;
        glm::dvec3 p;
        bool deforms;
    };
    std::vector<Entry> entries;
    for (const JointRow& r : kCentre)
        entries.push_back({r.name, r.parent ? r.parent : "", {r.x, r.y, r.z}, r.deforms});
    for (int side = 0; side < 2; ++side) {
        for (const JointRow& r : kArm) {
            const double sx = side == 0 ? 1.0 : -1.0;
            entries.push_back({side == 0 ? std::string(r.name) : mirrored(r.name),
                               side == 0 ? std::string(r.parent) : mirrored(r.parent),
                               {sx * r.x, r.y, r.z},
                               r.deforms});
        }
    }
    for (int side = 0; side < 2; ++side) {
        for (const JointRow& r : kLeg) {
            const double sx = side == 0 ? 1.0 : -1.0;
            entries.push_back({side == 0 ? std::string(r.name) : mirrored(r.name),
                               side == 0 ? std::string(r.parent) : mirrored(r.parent),
                               {sx * r.x, r.y, r.z},
                               r.deforms});
        }
    }
    Rig rig;
    for (const Entry& e : entries) {
        rig.names.push_back(e.name);
        rig.bindPositions.push_back(e.p);
        rig.deforms.push_back(e.deforms);
    }
    for (const Entry& e : entries)
        rig.parents.push_back(e.parent.empty() ? -1 : rig.find(e.parent));
    if (rig.jointCount() != kJointCount) {
        std::fprintf(stderr, "chargen::rig(): %d joints, expected %d\n", rig.jointCount(),
                     kJointCount);
        std::abort();
    }
    return rig;
}

}  // namespace

int Rig::find(std::string_view name) const {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<int>(i);
    std::fprintf(stderr, "chargen::Rig::find(): no joint '%.*s'\n", static_cast<int>(name.size()),
                 name.data());
    std::abort();
}

const Rig& rig() {
    static const Rig r = buildRig();
    return r;
}

}  // namespace chargen
