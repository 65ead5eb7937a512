#include "core/mesh/homology.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/mesh/primitives.h"
#include "core/mesh/topology.h"
#include "tests/core/homology_checks.h"

using namespace bcs;
using bcs::test::expect_homology_basis;


TEST(Homology, SphereHasNoGenerators) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  EXPECT_TRUE(homology_generators(m).dual_loops.empty());
}

TEST(Homology, TorusHasTwoIndependentLoops) { expect_homology_basis(SurfaceMesh::from_soup(make_torus(1200)), 1); }

TEST(Homology, GenusSurfacesHaveTwoGIndependentLoops) {
  for (int g = 2; g <= 8; ++g) {
    SCOPED_TRACE(g);
    expect_homology_basis(SurfaceMesh::from_soup(make_genus_surface(g, 3000)), g);
  }
}

TEST(Homology, BoundingLoopIntersectsNothing) {
  // Sanity of the pairing itself: the dual loop around one vertex bounds, so it meets every
  // primal generator an even number of times.
  const SurfaceMesh m = SurfaceMesh::from_soup(make_genus_surface(2, 2000));
  const HomologyBasis b = homology_generators(m);
  for (int v : {0, 17, 123}) {
    DualLoop around;
    for (int h : m.outgoing_halfedges(v)) around.halfedges.push_back(h);
    // Outgoing halfedges in ccw order: crossing h leaves face(h) for face(twin(h)), which is
    // the previous face in ccw order, so walk them in reverse.
    std::reverse(around.halfedges.begin(), around.halfedges.end());
    ASSERT_TRUE(is_closed_dual_loop(m, around));
    for (const auto& p : b.primal_loops) EXPECT_EQ(intersection_mod2(m, around, p), 0);
  }
}

TEST(Homology, RefusesOpenOrDisconnectedMeshes) {
  auto s = make_torus(600);
  s.triangles.pop_back();
  EXPECT_THROW(homology_generators(SurfaceMesh::from_soup(s)), MeshError);
}

// Issue 12 (no step blocks the page long): the generators in four pieces, named in order;
// a refusal comes from the first piece.
TEST(Homology, InPiecesNamedInOrder) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("genus2", 2000));
  SteppedHomology stepped(m);
  std::vector<std::string> pieces;
  EXPECT_THROW(stepped.take(), InternalError);
  while (!stepped.done()) {
    pieces.push_back(stepped.next_piece());
    stepped.step();
  }
  EXPECT_EQ(pieces, (std::vector<std::string>{"checks", "the face tree", "the vertex tree", "the loops"}));
  EXPECT_EQ(stepped.next_piece(), "");
  const HomologyBasis basis = stepped.take();
  EXPECT_EQ(basis.dual_loops.size(), 4u);
  EXPECT_EQ(basis.generator_edges, homology_generators(m).generator_edges);

  auto open = make_torus(600);
  open.triangles.pop_back();
  const SurfaceMesh holed = SurfaceMesh::from_soup(open);
  SteppedHomology refused(holed);
  EXPECT_THROW(refused.step(), MeshError);
}
