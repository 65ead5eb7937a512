// Cut-graph edits move the essential cut graph but never the cover's topology.
#include <gtest/gtest.h>

#include <random>

#include "core/common/error.h"
#include "core/cover/edit_cut_graph.h"
#include "core/mesh/primitives.h"
#include "tests/core/cover_test_support.h"

using namespace bcs;

namespace {

struct Fixture {
  SurfaceMesh base;
  RosyField field;
  EdgeMatching matching;
  std::vector<int> k;
  CutGraph cut;
  CoverTopology topology;
};

Fixture make(int N, unsigned seed) {
  Fixture x;
  x.base = SurfaceMesh::from_soup(make_torus(600));
  x.field = bcs_test::random_rosy_field(x.base.num_faces(), N, seed);
  x.matching = principal_matching(x.base, edge_transport(x.base, face_frames(x.base)), x.field);
  x.k = vertex_index_k(x.base, x.matching, angle_defects(x.base));
  x.cut = grow_cut_graph(x.base, x.matching, x.k);
  x.topology = topology_of(verify_cover(x.base, x.field, build_cover(x.base, x.cut, x.k)));
  return x;
}

}  // namespace

TEST(CoverEdit, ReplaceEdgeByTwoMovesTheGraphNotTheTopology) {
  for (int N : {2, 3, 4}) {
    Fixture x = make(N, 21 + N);
    std::mt19937 rng(N);
    int applied = 0, refused = 0;
    for (int step = 0; step < 60; ++step) {
      const auto ess = essential_cut_graph_edges(x.cut);
      ASSERT_FALSE(ess.empty());
      const int e = ess[rng() % ess.size()];
      const int h = x.base.edge_halfedge(e);
      const int f = SurfaceMesh::face_of(rng() % 2 ? h : x.base.twin(h));
      try {
        CutGraph next = checked_edit(x.base, x.field, x.k, x.cut, CutGraphEditKind::replace_edge_by_two, e, f, x.topology);
        EXPECT_EQ(next.layer_gap[e], 0);
        // The other two edges of f changed by the same amount out of f; gaps match the offsets.
        CutGraph recomputed = next;
        recompute_layer_gaps(x.base, x.matching, recomputed);
        EXPECT_EQ(recomputed.layer_gap, next.layer_gap);
        for (int g : essential_cut_graph_edges(next)) EXPECT_FALSE(next.in_tree[g]);
        x.cut = std::move(next);
        ++applied;
      } catch (const CoverError& err) {
        EXPECT_NE(std::string(err.what()).find("singular vertex"), std::string::npos) << err.what();
        ++refused;
      }
    }
    EXPECT_GT(applied, 30) << "N=" << N;
  }
}

TEST(CoverEdit, TwoByThirdUndoesEdgeByTwo) {
  Fixture x = make(4, 5);
  // Find an essential edge whose replacement leaves both other edges essential with equal gap.
  for (int e : essential_cut_graph_edges(x.cut)) {
    const int h = x.base.edge_halfedge(e);
    const int f = SurfaceMesh::face_of(h);
    CutGraph moved;
    try {
      moved = replace_edge_by_two(x.base, x.cut, x.k, e, f);
    } catch (const CoverError&) {
      continue;
    }
    const int a = x.base.edge(SurfaceMesh::next(h)), b = x.base.edge(SurfaceMesh::prev(h));
    if (x.cut.layer_gap[a] != 0 || x.cut.layer_gap[b] != 0) continue;  // want a clean 1 -> 2 move
    EXPECT_NE(moved.layer_gap[a], 0);
    EXPECT_NE(moved.layer_gap[b], 0);
    const CutGraph back =
        checked_edit(x.base, x.field, x.k, moved, CutGraphEditKind::replace_two_by_third, e, f, x.topology);
    EXPECT_EQ(back.layer_gap, x.cut.layer_gap);
    EXPECT_EQ(back.offset, x.cut.offset);
    return;
  }
  FAIL() << "no clean edit found";
}

TEST(CoverEdit, RefusalsSayWhy) {
  Fixture x = make(3, 8);
  int plain = 0;
  while (x.cut.layer_gap[plain] != 0) ++plain;
  const int f = SurfaceMesh::face_of(x.base.edge_halfedge(plain));
  try {
    replace_edge_by_two(x.base, x.cut, x.k, plain, f);
    FAIL();
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("not in the essential cut graph"), std::string::npos);
  }
  const int e = essential_cut_graph_edges(x.cut)[0];
  int other = 0;
  while (x.base.edge(3 * other) == e || x.base.edge(3 * other + 1) == e || x.base.edge(3 * other + 2) == e) ++other;
  EXPECT_THROW(replace_edge_by_two(x.base, x.cut, x.k, e, other), CoverError);
  EXPECT_THROW(replace_edge_by_two(x.base, x.cut, x.k, e, -1), CoverError);
}
