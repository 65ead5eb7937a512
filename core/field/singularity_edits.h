#pragma once
// Editing a singularity set so that Poincare-Hopf (sum k = N chi) keeps holding: the moves a
// user makes by clicking and dragging. Each returns the new set (sorted by vertex, no k = 0
// entries) and throws FieldError with a reason when the edit does not apply. Re-solving is
// the caller's job (PrescribedFieldSolver keeps its factorisation, so it is a back-solve).
#include <string>
#include <vector>

#include "core/field/singularities.h"

namespace bcs {

using SingularitySet = std::vector<Singularity>;

SingularitySet normalized(SingularitySet s);  // merge duplicates, drop zeros, sort by vertex
int k_at(const SingularitySet& s, int vertex);

// +1 at `plus`, -1 at `minus` (added to whatever is there).
SingularitySet add_pair(const SingularitySet& s, int plus, int minus);
// The whole k of `from` moves to `to` (merging with what is there).
SingularitySet move_singularity(const SingularitySet& s, int from, int to);
// Removes both when k(a) + k(b) == 0.
SingularitySet remove_pair(const SingularitySet& s, int a, int b);
// k(b) += k(a); a becomes regular.
SingularitySet merge_singularities(const SingularitySet& s, int a, int b);
// Moves `part` of v's k to `to` (0 < |part|, same sign as k(v), |part| < |k(v)|).
SingularitySet split_singularity(const SingularitySet& s, int v, int part, int to);

// Changing N: each k is rescaled to the nearest k' = round(k N'/N) (keeping the index about
// the same), then the difference to N' chi is put on the singularity that minimises the
// change (or added at `fallback_vertex` when there is none). `what_changed` says what moved,
// in one line for the user.
struct RescaledSingularities {
  SingularitySet singularities;
  std::string what_changed;
};
RescaledSingularities rescale_for_n(const SingularitySet& s, int N, int new_N, int chi, int fallback_vertex);

}  // namespace bcs
