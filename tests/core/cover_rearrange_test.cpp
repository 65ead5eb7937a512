// Rearranging the essential cut graph into |chi| + M components (paper section 4.2.2).
#include <gtest/gtest.h>

#include <numeric>
#include <optional>

#include "core/common/error.h"
#include "core/cover/branched_cover.h"
#include "core/cover/edit_cut_graph.h"
#include "core/cover/rearrange_cut_graph.h"
#include "core/cover/verify_cover.h"
#include "core/field/prescribed_field.h"
#include "core/field/singularities.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

struct Arranged {
  CutGraphArrangement arrangement;
  CoverTopology default_topology, arranged_topology;
};

Arranged arrange(const SurfaceMesh& m, int N, const std::vector<Singularity>& sing,
                 const std::vector<std::optional<int>>& holonomy) {
  PrescribedFieldSolver solver(m, homology_generators(m).dual_loops);
  const RosyField field = solver.solve(N, sing, holonomy).field;
  const EdgeMatching mt = principal_matching(m, solver.transport(), field);
  const std::vector<int> k = vertex_index_k(m, mt, solver.angle_defects());
  Arranged a;
  a.arrangement = rearrange_cut_graph(m, mt, k);
  a.default_topology = topology_of(verify_cover(m, field, build_cover(m, grow_cut_graph(m, mt, k), k)));
  a.arranged_topology = topology_of(verify_cover(m, field, build_cover(m, a.arrangement.cut, k)));
  return a;
}

}  // namespace

TEST(CoverRearrange, SphereThreeRosyEightSingularitiesGivesThreeComponents) {
  // The paper's figure 6: two groups of three +1/3 and one (+1/3, -1/3) pair.
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  std::vector<Singularity> s;
  for (int v : {0, 1, 2, 3, 4, 5, 6}) s.push_back({v, 1});  // icosahedron corners, well apart
  s.push_back({7, -1});
  const Arranged a = arrange(m, 3, s, {});
  EXPECT_EQ(a.arrangement.groups.size(), 3u);
  EXPECT_EQ(a.arrangement.expected_components, 3);
  EXPECT_EQ(a.arrangement.components, 3);
  EXPECT_EQ(a.arrangement.extra_components, 0);
  EXPECT_EQ(a.arranged_topology, a.default_topology);
  // Every path edge is essential: the groups' trees are exactly the essential cut graph.
  for (int e : a.arrangement.path_edges) EXPECT_NE(a.arrangement.cut.layer_gap[e], 0);
  EXPECT_EQ(essential_cut_graph_edges(a.arrangement.cut).size(), a.arrangement.path_edges.size());
}

TEST(CoverRearrange, TorusPairsWithTrivialAndNonTrivialHolonomy) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(2400));
  const std::vector<Singularity> s = {{10, 1}, {400, -1}, {800, 1}, {1100, -1}};
  const Arranged trivial = arrange(m, 4, s, {0, 0});
  EXPECT_EQ(trivial.arrangement.expected_components, 2);
  EXPECT_EQ(trivial.arrangement.components, 2);
  EXPECT_EQ(trivial.arrangement.extra_components, 0);
  EXPECT_EQ(trivial.arranged_topology, trivial.default_topology);
  const Arranged twisted = arrange(m, 4, s, {1, 0});
  EXPECT_EQ(twisted.arrangement.components_with_singularities + twisted.arrangement.extra_components,
            twisted.arrangement.components);
  EXPECT_GT(essential_cut_graph_edges(twisted.arrangement.cut).size(), twisted.arrangement.path_edges.size());
  EXPECT_EQ(twisted.arranged_topology, twisted.default_topology);
}

TEST(CoverRearrange, HigherOrderIsRefused) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  try {
    arrange(m, 4, {{0, 2}, {1, 2}, {2, 2}, {3, 2}}, {});
    FAIL();
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("first-order"), std::string::npos);
  }
}
