// The implicit mannequin. Distance functions after I. Quilez, "distance functions"
// (iquilezles.org/articles/distfunctions: round cone, rounded box) and his polynomial smooth
// minimum (iquilezles.org/articles/smin). Ellipsoids use the bound |p/r| - 1 scaled by the
// smallest radius, which is Lipschitz-1 so the sparse polygoniser may skip empty blocks.
#include "implicit_body.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <string>

#include "skeleton_def.h"

namespace chargen {
namespace {

using glm::dvec3;

double sgn(double v) {
    return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

double roundCone(const dvec3& p, const dvec3& a, const dvec3& b, double r1, double r2) {
    const dvec3 ba = b - a;
    const double l2 = glm::dot(ba, ba);
    const double rr = r1 - r2;
    const double a2 = l2 - rr * rr;
    const double il2 = 1.0 / l2;
    const dvec3 pa = p - a;
    const double y = glm::dot(pa, ba);
    const double z = y - l2;
    const dvec3 w = pa * l2 - ba * y;
    const double x2 = glm::dot(w, w);
    const double y2 = y * y * l2;
    const double z2 = z * z * l2;
    const double k = sgn(rr) * rr * rr * x2;
    if (sgn(z) * a2 * z2 > k) return std::sqrt(x2 + z2) * il2 - r2;
    if (sgn(y) * a2 * y2 < k) return std::sqrt(x2 + y2) * il2 - r1;
    return (std::sqrt(x2 * a2 * il2) + y * rr) * il2 - r1;
}

double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}

// Table rows: joints by name; "_l" rows are mirrored to "_r".
struct Row {
    ShapeKind kind;
    dvec3 a, b;
    double ra, rb;
    dvec3 size;
    double blend;
    const char* joint;
    int finger;  // 0 body; 1..5 thumb..pinky phalanges
};

Row cone(dvec3 a, dvec3 b, double ra, double rb, double blend, const char* joint) {
    return {ShapeKind::RoundCone, a, b, ra, rb, dvec3(0.0), blend, joint, 0};
}
Row ell(dvec3 c, dvec3 r, double blend, const char* joint) {
    return {ShapeKind::Ellipsoid, c, c, 0.0, 0.0, r, blend, joint, 0};
}
Row box(dvec3 c, dvec3 half, double rounding, double blend, const char* joint) {
    return {ShapeKind::RoundBox, c, c, rounding, 0.0, half - dvec3(rounding), blend, joint, 0};
}

std::vector<Row> centreRows() {
    return {
        ell({0.0, 0.955, -0.012}, {0.152, 0.105, 0.102}, 0.04, "hips"),
        ell({0.0, 1.085, -0.002}, {0.132, 0.105, 0.092}, 0.05, "spine_01"),
        ell({0.0, 1.19, -0.008}, {0.142, 0.095, 0.098}, 0.05, "spine_02"),
        ell({0.0, 1.315, -0.014}, {0.162, 0.125, 0.107}, 0.05, "spine_03"),
        cone({0.0, 1.42, -0.03}, {0.0, 1.6, -0.012}, 0.058, 0.05, 0.035, "neck_01"),
        ell({0.0, 1.668, -0.006}, {0.077, 0.085, 0.095}, 0.025, "head"),
        ell({0.0, 1.612, 0.032}, {0.055, 0.058, 0.066}, 0.03, "jaw"),
        cone({0.0, 1.675, 0.086}, {0.0, 1.638, 0.11}, 0.007, 0.0105, 0.012, "head"),  // nose
        ell({0.0, 1.692, 0.071}, {0.062, 0.016, 0.024}, 0.02, "head"),                // brow
        ell({0.0, 1.566, 0.074}, {0.026, 0.02, 0.02}, 0.02, "jaw"),                   // chin
    };
}

std::vector<Row> leftRows() {
    return {
        ell({0.07, 0.905, -0.055}, {0.082, 0.088, 0.07}, 0.035, "hips"),
        ell({0.064, 1.322, 0.042}, {0.068, 0.058, 0.05}, 0.03, "spine_03"),
        ell({0.033, 1.672, 0.0745}, {0.0125, 0.0125, 0.0125}, 0.005, "eye_l"),
        ell({0.076, 1.655, -0.006}, {0.012, 0.027, 0.017}, 0.01, "head"),  // ear
        ell({0.043, 1.642, 0.058}, {0.026, 0.02, 0.026}, 0.02, "head"),    // cheekbone
        cone({0.02, 1.405, -0.018}, {0.165, 1.412, -0.025}, 0.05, 0.05, 0.04, "clavicle_l"),
        ell({0.18, 1.418, -0.02}, {0.072, 0.057, 0.057}, 0.035, "upperarm_l"),
        cone({0.175, 1.42, -0.02}, {0.455, 1.42, -0.02}, 0.046, 0.035, 0.03, "upperarm_l"),
        ell({0.31, 1.426, -0.008}, {0.085, 0.036, 0.036}, 0.03, "upperarm_l"),
        ell({0.455, 1.42, -0.03}, {0.034, 0.034, 0.034}, 0.02, "forearm_l"),
        cone({0.455, 1.42, -0.02}, {0.70, 1.42, -0.02}, 0.036, 0.025, 0.03, "forearm_l"),
        ell({0.53, 1.422, -0.02}, {0.08, 0.036, 0.041}, 0.03, "forearm_l"),
        ell({0.70, 1.42, -0.02}, {0.02, 0.018, 0.028}, 0.015, "hand_l"),
        box({0.745, 1.419, -0.02}, {0.042, 0.0115, 0.038}, 0.01, 0.015, "hand_l"),
        cone({0.716, 1.41, 0.0}, {0.752, 1.401, 0.036}, 0.0125, 0.0105, 0.015, "thumb_01_l"),
        cone({0.095, 0.93, 0.0}, {0.095, 0.505, 0.008}, 0.08, 0.052, 0.04, "thigh_l"),
        ell({0.098, 0.74, 0.01}, {0.073, 0.17, 0.076}, 0.04, "thigh_l"),
        ell({0.095, 0.505, 0.028}, {0.042, 0.045, 0.036}, 0.02, "shin_l"),
        ell({0.095, 0.51, 0.048}, {0.024, 0.026, 0.015}, 0.01, "shin_l"),
        cone({0.095, 0.505, 0.008}, {0.10, 0.085, -0.012}, 0.05, 0.033, 0.03, "shin_l"),
        ell({0.097, 0.37, -0.024}, {0.05, 0.11, 0.048}, 0.04, "shin_l"),
        ell({0.10, 0.085, -0.016}, {0.036, 0.034, 0.034}, 0.02, "foot_l"),
        ell({0.10, 0.0495, -0.035}, {0.037, 0.044, 0.044}, 0.02, "foot_l"),
        box({0.102, 0.0385, 0.035}, {0.042, 0.034, 0.085}, 0.026, 0.02, "foot_l"),
        box({0.105, 0.0235, 0.162}, {0.041, 0.019, 0.04}, 0.017, 0.015, "toe_l"),
    };
}

struct FingerDef {
    const char* base;  // "index" -> index_01_l .. index_03_l
    double tipLength;
    double r[4];  // radius at the three joints and the tip
    int id;
};

const FingerDef kFingers[] = {
    {"thumb", 0.021, {0.0105, 0.0095, 0.0088, 0.0078}, 1},
    {"index", 0.021, {0.0085, 0.0078, 0.0072, 0.0066}, 2},
    {"middle", 0.022, {0.0088, 0.0081, 0.0075, 0.0068}, 3},
    {"ring", 0.021, {0.0082, 0.0076, 0.0070, 0.0064}, 4},
    {"pinky", 0.019, {0.0074, 0.0068, 0.0063, 0.0058}, 5},
};

// The phalanges of one finger from the rig (the thumb's first bone is in the body group).
void appendFinger(const FingerDef& f, const std::string& side, std::vector<Row>& rows,
                  std::vector<std::string>& names) {
    const Rig& r = rig();
    const std::string j1 = std::string(f.base) + "_01" + side;
    const std::string j2 = std::string(f.base) + "_02" + side;
    const std::string j3 = std::string(f.base) + "_03" + side;
    const dvec3 p1 = r.bindPositions[r.find(j1)];
    const dvec3 p2 = r.bindPositions[r.find(j2)];
    const dvec3 p3 = r.bindPositions[r.find(j3)];
    const dvec3 tip = p3 + glm::normalize(p3 - p2) * f.tipLength;
    const int first = f.id == 1 ? 1 : 0;  // thumb_01 is the metacarpal, in the palm
    const dvec3 pts[4] = {p1, p2, p3, tip};
    const std::string js[3] = {j1, j2, j3};
    for (int s = first; s < 3; ++s) {
        names.push_back(js[s]);
        rows.push_back({ShapeKind::RoundCone, pts[s], pts[s + 1], f.r[s], f.r[s + 1], dvec3(0.0),
                        0.0, nullptr, f.id + (side == "_r" ? 5 : 0)});
    }
}

Row mirror(Row r) {
    r.a.x = -r.a.x;
    r.b.x = -r.b.x;
    return r;
}

std::string mirrorName(const char* n) {
    std::string s(n);
    if (s.size() > 2 && s.compare(s.size() - 2, 2, "_l") == 0) s[s.size() - 1] = 'r';
    return s;
}

}  // namespace

double Primitive::distance(const dvec3& p) const {
    switch (kind) {
        case ShapeKind::RoundCone:
            return roundCone(p, a, b, ra, rb);
        case ShapeKind::Ellipsoid: {
            const dvec3 q = (p - a) / size;
            return (glm::length(q) - 1.0) * std::min(size.x, std::min(size.y, size.z));
        }
        case ShapeKind::RoundBox: {
            const dvec3 q = glm::abs(p - a) - size;
            const dvec3 qp = glm::max(q, dvec3(0.0));
            return glm::length(qp) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0) - ra;
        }
    }
    return 0.0;
}

int Primitive::jointAt(const dvec3& p) const {
    if (joint2 < 0) return joint;
    const dvec3 d = splitB - splitA;
    const double t = glm::dot(p - splitA, d) / glm::dot(d, d);
    return t > splitT ? joint2 : joint;
}

Body::Body() {
    const Rig& r = rig();
    std::vector<Row> rows = centreRows();
    std::vector<std::string> names;
    for (const Row& row : rows) names.push_back(row.joint);
    for (int side = 0; side < 2; ++side) {
        for (const Row& row : leftRows()) {
            rows.push_back(side == 0 ? row : mirror(row));
            names.push_back(side == 0 ? std::string(row.joint) : mirrorName(row.joint));
        }
    }
    for (const char* side : {"_l", "_r"}) {
        for (const FingerDef& f : kFingers) {
            appendFinger(f, side, rows, names);
        }
    }
    for (size_t i = 0; i < rows.size(); ++i) {
        const Row& row = rows[i];
        Primitive p;
        p.kind = row.kind;
        p.a = row.a;
        p.b = row.b;
        p.ra = row.ra;
        p.rb = row.rb;
        p.size = row.size;
        p.blend = row.blend;
        p.group = row.finger;
        p.joint = r.find(names[i]);
        // Parts of a bone with a twist joint: the distal half belongs to the twist joint.
        struct Split {
            const char* joint;
            const char* twist;
            const char* end;
        };
        static const Split kSplits[] = {{"upperarm", "upperarm_twist", "forearm"},
                                        {"forearm", "forearm_twist", "hand"},
                                        {"neck_01", "neck_02", "head"}};
        for (const Split& sp : kSplits) {
            const std::string& n = names[i];
            const std::string side =
                n.size() > 2 && n[n.size() - 2] == '_' ? n.substr(n.size() - 2) : "";
            const std::string base = side == "_l" || side == "_r" ? n.substr(0, n.size() - 2) : n;
            if (base != sp.joint) continue;
            const std::string sfx = side == "_l" || side == "_r" ? side : "";
            p.joint2 = r.find(std::string(sp.twist) + sfx);
            p.splitA = r.bindPositions[p.joint];
            p.splitB = r.bindPositions[r.find(std::string(sp.end) + sfx)];
        }
        // The first third of each proximal phalanx (index to pinky) belongs to the hand:
        // the webs between fingers then move with the palm, not with two fingers at once.
        const std::string& n = names[i];
        if (p.group > 0 && n.find("_01_") != std::string::npos && n.rfind("thumb", 0) != 0) {
            p.joint2 = p.joint;
            p.joint = r.find("hand" + n.substr(n.size() - 2));
            p.splitA = p.a;
            p.splitB = p.b;
            p.splitT = 0.3;
        }
        m_maxBlend = std::max(m_maxBlend, std::max(p.blend, kFingerBlend));
        m_groupCount = std::max(m_groupCount, p.group);
        m_prims.push_back(p);
        m_all.push_back(static_cast<int>(i));
    }
}

double Body::field(const dvec3& p, std::span<const int> candidates) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double body = kInf;
    double fingers[16];
    for (int g = 0; g <= m_groupCount; ++g) fingers[g] = kInf;
    for (int i : candidates) {
        const Primitive& prim = m_prims[static_cast<size_t>(i)];
        const double d = prim.distance(p);
        if (prim.group == 0)
            body = body == kInf ? d : smin(body, d, prim.blend);
        else
            fingers[prim.group] = std::min(fingers[prim.group], d);
    }
    double result = body;
    for (int g = 1; g <= m_groupCount; ++g) {
        if (fingers[g] == kInf) continue;
        const double joined = body == kInf ? fingers[g] : smin(body, fingers[g], kFingerBlend);
        result = std::min(result, joined);
    }
    return result;
}

double Body::field(const dvec3& p) const {
    return field(p, m_all);
}

void Body::candidatesNear(const dvec3& centre, double radius, std::vector<int>& out) const {
    out.clear();
    double dmin = std::numeric_limits<double>::infinity();
    std::vector<double> d(m_prims.size());
    for (size_t i = 0; i < m_prims.size(); ++i) {
        d[i] = m_prims[i].distance(centre);
        dmin = std::min(dmin, d[i]);
    }
    // A primitive matters at x only if its distance is within the blend width of the
    // smallest one there; both change by at most `radius` across the region (Lipschitz 1).
    const double limit = dmin + 2.0 * radius + m_maxBlend + 1e-4;
    for (size_t i = 0; i < m_prims.size(); ++i)
        if (d[i] <= limit) out.push_back(static_cast<int>(i));
}

glm::dvec3 Body::gradient(const dvec3& p) const {
    return gradient(p, m_all);
}

glm::dvec3 Body::gradient(const dvec3& p, std::span<const int> c) const {
    const double e = 1e-5;
    const dvec3 g(field(p + dvec3(e, 0, 0), c) - field(p - dvec3(e, 0, 0), c),
                  field(p + dvec3(0, e, 0), c) - field(p - dvec3(0, e, 0), c),
                  field(p + dvec3(0, 0, e), c) - field(p - dvec3(0, 0, e), c));
    const double len = glm::length(g);
    return len > 0.0 ? g / len : dvec3(0.0, 1.0, 0.0);
}

int Body::jointAt(const dvec3& p) const {
    double best = std::numeric_limits<double>::infinity();
    int joint = 0;
    for (const Primitive& prim : m_prims) {
        const double d = prim.distance(p);
        if (d < best) {
            best = d;
            joint = prim.jointAt(p);
        }
    }
    return joint;
}

}  // namespace chargen
