// The short system of primal loops (core/mesh/short_loops.h): 2g simple closed loops that
// form a homology basis; with lengths that make a disk expensive,
// no loop enters it; bad input is refused.
#include <gtest/gtest.h>

#include <set>

#include "core/common/error.h"
#include "core/mesh/primitives.h"
#include "core/mesh/short_loops.h"
#include "core/realize/edge_distances.h"
#include "tests/core/homology_checks.h"

using namespace bcs;

namespace {

// Z_2 intersections of the loops with tree-cotree's dual loops: full rank means a basis.
int homology_rank(const SurfaceMesh& m, const std::vector<std::vector<int>>& loops) {
  const HomologyBasis b = homology_generators(m);
  std::vector<std::vector<int>> a(loops.size(), std::vector<int>(b.dual_loops.size()));
  for (size_t i = 0; i < loops.size(); ++i)
    for (size_t j = 0; j < b.dual_loops.size(); ++j) a[i][j] = intersection_mod2(m, b.dual_loops[j], loops[i]);
  return bcs::test::rank_mod2(a);
}

}  // namespace

TEST(ShortLoops, SimpleClosedLoopsFormAHomologyBasis) {
  for (int g = 1; g <= 3; ++g) {
    SCOPED_TRACE("genus " + std::to_string(g));
    const SurfaceMesh m = SurfaceMesh::from_soup(g == 1 ? make_torus(1200) : make_genus_surface(g, 2000));
    const std::vector<double> length = halfedge_lengths(m);
    const std::vector<std::vector<int>> loops = shortest_primal_loops(m, length, 0);
    ASSERT_EQ(static_cast<int>(loops.size()), 2 * g);
    for (size_t i = 0; i < loops.size(); ++i) {
      EXPECT_TRUE(is_closed_primal_loop(m, loops[i]));
      std::set<int> tails;
      for (int h : loops[i]) tails.insert(m.tail(h));
      EXPECT_EQ(tails.size(), loops[i].size());  // simple
    }
    EXPECT_EQ(homology_rank(m, loops), 2 * g);
  }
}

TEST(ShortLoops, ExpensiveDisksAreAvoided) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_genus_surface(2, 2000));
  std::vector<double> length = halfedge_lengths(m);
  // Two disks of 3 edge rings, round vertices far apart, cost 1000 times their length.
  const int a = 0, b = m.num_vertices() / 2;
  double mean = 0;
  for (double l : length) mean += l / static_cast<double>(length.size());
  const std::vector<double> d = edge_distances(m, length, {a, b});
  for (int h = 0; h < m.num_halfedges(); ++h)
    if (std::min(d[m.tail(h)], d[m.head(h)]) < 3 * mean) length[h] *= 1000;
  int far = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (d[v] > d[far]) far = v;
  const std::vector<std::vector<int>> loops = shortest_primal_loops(m, length, far);
  ASSERT_EQ(loops.size(), 4u);
  for (const std::vector<int>& loop : loops)
    for (int h : loop) EXPECT_GE(std::min(d[m.tail(h)], d[m.head(h)]), 3 * mean) << "loop enters a disk at halfedge " << h;
  EXPECT_EQ(homology_rank(m, loops), 4);
}

TEST(ShortLoops, BadInputIsRefused) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(200));
  EXPECT_THROW(shortest_primal_loops(m, {1.0}, 0), InternalError);
  EXPECT_THROW(shortest_primal_loops(m, halfedge_lengths(m), m.num_vertices()), InternalError);
  TriangleSoup open;
  open.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  open.triangles = {{0, 1, 2}};
  EXPECT_THROW(shortest_primal_loops(SurfaceMesh::from_soup(open), {1, 1, 1}, 0), MeshError);
}
