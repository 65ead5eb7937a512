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

// Changing N, from a design (the singularities a user placed, at the N they placed them at)
// to `new_N`: the result depends only on the design and new_N, never on the N's passed
// through, so 2 -> 3 -> 4 -> 6 ends where 2 -> 6 does. Each singularity keeps its vertex and
// its place in the set, and gets the k' whose index k'/new_N is nearest its designed index
// k/design_N, but never 0 (a singularity stays one). Then, only as far as Poincare-Hopf
// (sum k' = new_N chi) requires, single steps of +-1 go to the singularities whose index moves
// least (earlier ones on ties), never through 0 unless nothing else can take them (then that
// singularity is removed); left over only without singularities: added at `fallback_vertex`.
// `what_changed` says in one line which indices differ from the design, e.g.
//   "N 2 -> 3: 2 indices rounded to the nearest k/3 (vertex 5: +1/2 -> +2/3, vertex 9: -1/2 -> -2/3)"
struct RescaledSingularities {
  SingularitySet singularities;
  std::string what_changed;
  bool exact = true;  // every index as designed ("every index kept")
};
RescaledSingularities rescale_for_n(const SingularitySet& design, int design_N, int new_N, int chi, int fallback_vertex);
// "+1/2", "-2/3", "+1": the index k/N, reduced.
std::string index_text(int k, int N);

}  // namespace bcs
