// Absolute orientation with unit quaternions:
//   B. K. P. Horn, "Closed-form solution of absolute orientation using unit quaternions",
//   J. Opt. Soc. Am. A 4(4), 1987.
// For centred pairs (a_i, b_i) the rotation maximising sum b_i . (R a_i) is the eigenvector
// of the largest eigenvalue of a symmetric 4x4 matrix N built from S = sum a_i b_i^T.
// The 4x4 eigenproblem is solved with cyclic Jacobi rotations in double precision.

#include "core/bind_pose_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "core/assert.h"
#include "core/quaternion.h"

namespace core {
namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

struct JointAccumulator {
    glm::dvec3 sumLocal{0.0};
    glm::dvec3 sumBind{0.0};
    double count = 0.0;
    glm::dmat3 cross{0.0};  // sum of (a - a_mean)(b - b_mean)^T, cross[col][row]
};

// Eigen-decomposition of symmetric m; on return the columns of v are the eigenvectors and
// the diagonal of m the eigenvalues.
void jacobiEigen(Mat4& m, Mat4& v) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) v[i][j] = i == j ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 50; ++sweep) {
        double off = 0.0;
        for (int p = 0; p < 4; ++p)
            for (int q = p + 1; q < 4; ++q) off += m[p][q] * m[p][q];
        if (off < 1e-30) return;
        for (int p = 0; p < 4; ++p) {
            for (int q = p + 1; q < 4; ++q) {
                if (std::abs(m[p][q]) < 1e-300) continue;
                const double theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                const double t =
                    (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 4; ++k) {  // m = J^T m J
                    const double mkp = m[k][p], mkq = m[k][q];
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for (int k = 0; k < 4; ++k) {
                    const double mpk = m[p][k], mqk = m[q][k];
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
                for (int k = 0; k < 4; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
        }
    }
}

// Horn's N matrix from S (S[i][j] = sum a_i b_j with i, j in x, y, z).
Mat4 hornMatrix(const glm::dmat3& c) {
    auto S = [&](int i, int j) { return c[j][i]; };  // glm is column-major: c[col][row]
    const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2),
                 zx = S(2, 0), zy = S(2, 1), zz = S(2, 2);
    return Mat4{{{xx + yy + zz, yz - zy, zx - xz, xy - yx},
                 {yz - zy, xx - yy - zz, xy + yx, zx + xz},
                 {zx - xz, xy + yx, -xx + yy - zz, yz + zy},
                 {xy - yx, zx + xz, yz + zy, -xx - yy + zz}}};
}

// Best rotation for one joint; sets `underdetermined` when the top eigenvalue is not
// separated from the next (points on a line or a single point).
glm::dquat fitRotation(const glm::dmat3& cross, bool& underdetermined) {
    Mat4 n = hornMatrix(cross), v{};
    double scale = 0.0;
    for (const auto& row : n)
        for (double x : row) scale = std::max(scale, std::abs(x));
    if (scale < 1e-20) {
        underdetermined = true;
        return glm::dquat(1, 0, 0, 0);
    }
    jacobiEigen(n, v);
    std::array<int, 4> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return n[a][a] > n[b][b]; });
    const int top = order[0];
    underdetermined = n[top][top] - n[order[1]][order[1]] < 1e-9 * scale;
    return glm::normalize(glm::dquat(v[0][top], v[1][top], v[2][top], v[3][top]));
}

}  // namespace

BindPoseFit fitBindPose(const SkinnedMesh& mesh, const Skeleton& skeleton, Report& report,
                        const std::string& file) {
    SKIN_ASSERT(mesh.jointCountUsed() <= skeleton.jointCount(),
                "core::fitBindPose(): mesh uses joints the skeleton does not have");
    const size_t joints = static_cast<size_t>(skeleton.jointCount());
    std::vector<JointAccumulator> acc(joints);
    auto forEachPair = [&](auto&& fn) {
        for (int v = 0; v < mesh.vertexCount(); ++v)
            for (const Influence& in : mesh.influences(v))
                if (in.weight > 0.0f)
                    fn(acc[in.joint], glm::dvec3(in.local), glm::dvec3(mesh.positions()[v]),
                       in.joint);
    };
    forEachPair([](JointAccumulator& a, glm::dvec3 local, glm::dvec3 bind, unsigned) {
        a.sumLocal += local;
        a.sumBind += bind;
        a.count += 1.0;
    });
    forEachPair([](JointAccumulator& a, glm::dvec3 local, glm::dvec3 bind, unsigned) {
        const glm::dvec3 da = local - a.sumLocal / a.count, db = bind - a.sumBind / a.count;
        a.cross += glm::outerProduct(da, db);  // [col j][row i] = da_i db_j
    });

    BindPoseFit fit;
    fit.pose.resize(skeleton.jointCount());
    fit.jointResiduals.assign(joints, 0.0f);
    std::vector<glm::dquat> rotations(joints, glm::dquat(1, 0, 0, 0));
    std::vector<glm::dvec3> translations(joints, glm::dvec3(0.0));
    for (int j : skeleton.topologicalOrder()) {
        const JointAccumulator& a = acc[static_cast<size_t>(j)];
        if (a.count == 0.0) {
            ++fit.unusedJoints;
            const int parent = skeleton.parent(j);
            translations[j] = parent >= 0 ? translations[parent] : glm::dvec3(0.0);
            continue;
        }
        bool underdetermined = false;
        rotations[j] = fitRotation(a.cross, underdetermined);
        if (underdetermined && a.count > 1.0) ++fit.underdeterminedJoints;
        const glm::dvec3 meanLocal = a.sumLocal / a.count, meanBind = a.sumBind / a.count;
        translations[j] = meanBind - rotations[j] * meanLocal;
    }
    forEachPair([&](JointAccumulator&, glm::dvec3 local, glm::dvec3 bind, unsigned j) {
        const double err = glm::length(translations[j] + rotations[j] * local - bind);
        fit.jointResiduals[j] = std::max(fit.jointResiduals[j], static_cast<float>(err));
    });
    for (size_t j = 0; j < joints; ++j) {
        fit.pose.positions[j] = glm::vec3(translations[j]);
        fit.pose.orientations[j] = normalizeSafe(glm::quat(rotations[j]));
    }
    if (fit.unusedJoints > 0)
        report.warning(file, 0,
                       std::to_string(fit.unusedJoints) +
                           " joints influence no vertex: their bind transform is "
                           "unknown (placed at their parent, unrotated)");
    if (fit.underdeterminedJoints > 0)
        report.warning(file, 0,
                       std::to_string(fit.underdeterminedJoints) +
                           " joints influence only collinear vertices: their bind "
                           "rotation about that line is a guess (normals may be off)");
    return fit;
}

}  // namespace core
