#pragma once
// Shared checks of a homology basis for the mesh tests.
#include <gtest/gtest.h>

#include <vector>

#include "core/mesh/homology.h"

namespace bcs::test {


// Rank over Z_2 by Gaussian elimination.
inline int rank_mod2(std::vector<std::vector<int>> a) {
  int rank = 0;
  const int rows = static_cast<int>(a.size()), cols = rows ? static_cast<int>(a[0].size()) : 0;
  for (int c = 0; c < cols && rank < rows; ++c) {
    int p = rank;
    while (p < rows && !a[p][c]) ++p;
    if (p == rows) continue;
    std::swap(a[p], a[rank]);
    for (int r = 0; r < rows; ++r)
      if (r != rank && a[r][c])
        for (int k = 0; k < cols; ++k) a[r][k] ^= a[rank][k];
    ++rank;
  }
  return rank;
}

// Checks the basis of m: 2g valid closed loops, independent in homology. Independence is
// shown with the Z_2 intersection pairing against the primal loops of a SECOND tree-cotree
// (other roots): a non-degenerate matrix means no combination of the dual loops bounds.
inline void expect_homology_basis(const SurfaceMesh& m, int genus) {
  const HomologyBasis b = homology_generators(m);
  ASSERT_EQ(static_cast<int>(b.dual_loops.size()), 2 * genus);
  ASSERT_EQ(static_cast<int>(b.primal_loops.size()), 2 * genus);
  for (int i = 0; i < 2 * genus; ++i) {
    EXPECT_TRUE(is_closed_dual_loop(m, b.dual_loops[i])) << "dual loop " << i;
    EXPECT_TRUE(is_closed_primal_loop(m, b.primal_loops[i])) << "primal loop " << i;
    EXPECT_EQ(m.edge(b.dual_loops[i].halfedges[0]), b.generator_edges[i]);
  }
  const HomologyBasis other = homology_generators(m, m.num_vertices() - 1, m.num_faces() / 2);
  std::vector<std::vector<int>> same(2 * genus, std::vector<int>(2 * genus)), cross = same;
  for (int i = 0; i < 2 * genus; ++i)
    for (int j = 0; j < 2 * genus; ++j) {
      same[i][j] = intersection_mod2(m, b.dual_loops[i], b.primal_loops[j]);
      cross[i][j] = intersection_mod2(m, b.dual_loops[i], other.primal_loops[j]);
    }
  EXPECT_EQ(rank_mod2(same), 2 * genus);
  EXPECT_EQ(rank_mod2(cross), 2 * genus) << "dual loops are dependent in homology";
}


}  // namespace bcs::test
