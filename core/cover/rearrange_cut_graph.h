#pragma once
// Rearranging the essential cut graph into the paper's |chi(S)| + M components (section
// 4.2.2, needed by the tube realization): with first-order singularities, S = |N chi| of sign
// chi plus M (+1, -1) pairs, group N singularities of chi's sign |chi| times and pair the rest,
// each group joined by shortest paths along edges (Dijkstra on edge lengths, grown from the
// group's tree to its nearest missing member, never through another group or singularity).
// The cut graph is then grown around those paths (the dual tree never crosses them), so each
// group's tree is essential (every edge separates a non-multiple of N of its members) and every
// other cut edge has gap 0 as long as the generator holonomies are trivial. Otherwise the
// extra essential edges are reported as extra, non-contractible components.
// The grouping can also be given (the paper's figure 12 joins the same singularities two ways):
// each group is then grown in the order given, from its first member.
#include <vector>

#include "core/cover/cut_graph.h"

namespace bcs {

struct CutGraphArrangement {
  CutGraph cut;
  std::vector<std::vector<int>> groups;  // singular vertices per group (N of chi's sign, or a +- pair)
  std::vector<int> path_edges;           // the edges joining the groups' members
  int expected_components = 0;           // |chi| + M (0 for N = 1: nothing is essential)
  int components = 0;                    // measured: components of the essential cut graph
  int components_with_singularities = 0;
  int extra_components = 0;              // components without singularity (generator holonomy)
};

// Throws CoverError (one line, why) for singularities of higher order, or when a group cannot
// be joined without crossing another group's path. `groups` (optional): singular vertices per
// group; every singular vertex in exactly one group of at least two whose indices sum to a
// whole number (k sum divisible by N: the monodromy around the group is trivial), else
// CoverError.
CutGraphArrangement rearrange_cut_graph(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                        const std::vector<int>& k,
                                        const std::vector<std::vector<int>>* groups = nullptr);

// Components of the essential cut graph (vertices joined by edges with non-zero gap): per
// vertex its component id, -1 for vertices without essential edges; returns the count.
int essential_components(const SurfaceMesh& mesh, const CutGraph& cut, std::vector<int>& component);

}  // namespace bcs
