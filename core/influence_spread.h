#pragma once
// Synthetic influence counts for benchmarks: a character whose every vertex has exactly K
// non-zero influences, so a kernel's cost at K influences can be measured on a real mesh
// (the shipped character averages about 2 non-zero influences in its 4 slots). Used by
// `skinspect-cli bench --influences K` and skinspect-kernel-bench's "4inf" data set.

#include "core/character.h"

namespace core {

// Largest K withInfluenceCount() accepts.
inline constexpr int kMaxSyntheticInfluences = 8;

// A copy of `character` (name, skeleton, bind pose and polygons unchanged, through the
// core builders) with exactly `k` influence slots per vertex, all non-zero:
//   - a vertex with at least k non-zero influences keeps its k largest (ties: slot order),
//     weights rescaled to sum to 1;
//   - one with m < k keeps all m, rescaled to sum to 0.8, and gets the k - m joints whose
//     bind world positions are nearest to its bind position among those it does not use
//     (ties: lower joint index), sharing the other 0.2 equally.
// Slots come in that order (kept ones largest first, then added ones nearest first). Every
// influence's local position is rederived from the bind pose, x = conj(q_bind,j) (b - p_bind,j)
// in double, so the per-influence bind residual is float round-off and the bind-position
// form (skinning/palette_mesh.h acceptsBindPositionForm()) holds: at the bind pose every
// method gives back the bind positions. Asserted: 1 <= k <= kMaxSyntheticInfluences and
// k <= the skeleton's joint count.
Character withInfluenceCount(const Character& character, int k);

}  // namespace core
