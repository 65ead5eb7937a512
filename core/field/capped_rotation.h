#pragma once
// The smoothest field with prescribed singularities and holonomies whose rotations all stay
// within a cap: minimise sum delta_e^2 under the constraints of prescribed_field.h and
// |delta_e| <= cap. The plain minimal-norm field piles rotation onto the edges at a sharp or
// singular vertex that lead towards its strongest neighbours; capping it spreads the same
// total over the other edges, which is often enough to make a field representable without
// refining at all (docs/math.md, "Valence bound").
//
// Solved by a penalty active-set iteration (semismooth Newton): the edges over the cap in the
// current iterate get weight 1 + kCapPenalty and target +-cap in a weighted PrescribedFieldSolver
// on the same mesh, until that set stops changing. When no field fits under the cap, the
// penalty spreads the excess evenly over the edges of each saturated cut (a set of vertices
// whose constraints need more rotation than its boundary edges can carry): the excess per edge
// says where edges are missing and how many, which is what designed_field.h refines.
#include <optional>
#include <vector>

#include "core/field/prescribed_field.h"

namespace bcs {

constexpr double kCapPenalty = 1e4;

struct CappedRotationField {
  PrescribedField field;             // the last iterate
  std::vector<signed char> capped;   // per edge: -1 or +1 where it was held at -cap or +cap, else 0
  int iterations = 0;                // weighted solves (one factorisation each)
  double excess = 0;                 // sum over edges of max(0, |delta_e| - cap), radians
};

// `start`: the plain solution on `mesh` (its holonomies are kept: `holonomy` must give every
// generator). `capped_hint` (empty, or one per edge): the edges to hold at the cap in the first
// step instead of those `start` has over it (a refined mesh's guess from the coarser one).
// Stops after `max_iterations` solves, or as soon as an iterate is representable.
CappedRotationField capped_rotation_field(const SurfaceMesh& mesh, const std::vector<DualLoop>& generators, int N,
                                          const std::vector<Singularity>& singularities,
                                          const std::vector<std::optional<int>>& holonomy, PrescribedField start,
                                          double cap, const std::vector<signed char>& capped_hint = {},
                                          int max_iterations = 16);

}  // namespace bcs
