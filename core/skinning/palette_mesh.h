#pragma once
// The bind-position form of a skinned character: bind positions and normals, joints and
// weights per vertex, built once at load time from the seed form (ozz style: raw ->
// runtime). The methods that transform bind positions by per-joint skinning transforms
// pose * inverse(bind) read it: linear blend on a matrix palette (lbs_palette.h) and dual
// quaternion skinning (dqs.h).
//
// The seed stores, per influence, the vertex in its joint's bind frame. Where those local
// positions all agree with one bind position per vertex (per-influence bind residual ~0),
// the seed formula y = sum_k w_k (p_jk + q_jk x_k) equals the classic palette form
//     y = (sum_k w_k S_jk) b,   S_j = [pose_j] [bind_j]^-1  (a 3x4 skinning matrix),
// with b the bind position: one matrix per joint per frame, and per vertex a blend of
// matrices and one transform. Normals use the blended 3x3 part on the bind normal,
// renormalised, which is the seed's normalize(sum_k w_k (q_jk conj(q_bind,jk)) n_bind).
//
// Layouts (chosen by buildPaletteMesh):
//   Packed4  at most 4 influences and 256 joints: one 32-byte PaletteVertex per vertex
//            (bind position, 4 uint8 joints, 4 float weights), two per cache line, read as
//            one stream;
//   Wide     more influences or joints: bind positions, then `slotCount` uint16 joints and
//            `slotCount` float weights per vertex.
// Both keep the bind normals as a separate packed xyz stream (read only with normals).
// Vertices keep the mesh's order and vertices with fewer influences carry zero-weight slots
// on joint 0 (dual quaternion skinning and the padded linear blend loops read this form;
// cpu-lbs-palette regroups it by influence count, simd/influence_groups.h). Each vertex's non-zero
// slots come largest weight first (ties in the mesh's order): slot 0 is the dominant joint,
// which dual quaternion skinning resolves antipodality against.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"
#include "core/report.h"
#include "core/simd/aligned_vector.h"

namespace core {

// Largest per-influence bind residual accepted, relative to the model's extent (see
// paletteBindTolerance). Far below the 1e-5 x size that fast paths must agree to.
inline constexpr double kPaletteBindTolerance = 1e-6;
// Floats per skinning matrix (a glm::mat4, column-major): columns c0 c1 c2 (rotation part) and t,
// each padded to 4: [c0.x c0.y c0.z 0 | c1.x c1.y c1.z 0 | c2.x c2.y c2.z 0 | t.x t.y t.z 1], 64
// bytes.
inline constexpr int kMatrixFloats = 16;
inline constexpr int kPackedSlots = 4;
inline constexpr int kMaxPackedJoints = 256;
// Floats after the last bind normal, so that SIMD loads of 4 vertices' normals (16 floats
// from the first one) stay inside the buffer.
inline constexpr std::size_t kNormalPadding = 4;

struct PaletteVertex {
    float position[3];                  // bind position
    std::uint8_t joints[kPackedSlots];  // joint indices (zero-weight slots: 0)
    float weights[kPackedSlots];        // sum to 1
};
static_assert(sizeof(PaletteVertex) == 32, "two palette vertices per cache line");

enum class PaletteLayout { Packed4, Wide };

struct PaletteMesh {
    PaletteLayout layout = PaletteLayout::Packed4;
    int vertexCount = 0;
    int jointCount = 0;
    int slotCount = kPackedSlots;  // influence slots per vertex (Wide: the most non-zero ones)
    simd::AlignedVector<PaletteVertex> packed;     // Packed4: vertexCount
    simd::AlignedVector<float> positions;          // Wide: 3 per vertex, then 1 padding float
    simd::AlignedVector<std::uint16_t> joints;     // Wide: slotCount per vertex
    simd::AlignedVector<float> weights;            // Wide: slotCount per vertex
    simd::AlignedVector<float> normals;            // bind normals, 3 per vertex + kNormalPadding
    std::vector<glm::vec3> bindJointPositions;     // jointCount
    std::vector<glm::quat> bindJointOrientations;  // jointCount
    double bindResidual = 0.0;  // perInfluenceBindResidual() of the source character

    // Bytes one vertex reads and writes per frame in this layout (the bandwidth bound's
    // numerator): the vertex's inputs, the bind normal with normals, and its outputs.
    std::size_t bytesPerVertex(bool withNormals) const;
};

// max over vertices and non-zero influences of |p_bind,j + q_bind,j x_k - b_v| in metres,
// computed in double: 0 when every influence's local position agrees with the vertex's
// bind position b_v (bindResidual() only bounds the weighted sum of these).
double perInfluenceBindResidual(const SkinnedMesh& mesh, const Pose& bindPose);

// kPaletteBindTolerance times the model's extent (the larger of its diagonal and its
// largest absolute bind coordinate, so float round-off of far-away models passes).
double paletteBindTolerance(const SkinnedMesh& mesh);

// The precondition of every method on this form (the one residual check): the bind pose
// fits the skeleton and perInfluenceBindResidual() <= paletteBindTolerance(). False with an
// error naming the character, `method`, the residual and the tolerance otherwise.
bool acceptsBindPositionForm(const Character& character, const char* method, Report& report);

// Converts `character` into the bind-position form. nullopt with an error naming the
// character when the bind pose's joint count differs from the skeleton's. Whether the form
// reproduces the seed formula is the methods' precondition (acceptsBindPositionForm()), not
// checked here. The layout is Packed4 when every vertex has at most 4 non-zero influences
// and the skeleton at most 256 joints, else Wide.
std::optional<PaletteMesh> buildPaletteMesh(const Character& character, Report& report);

}  // namespace core
