#include "core/mesh/topology.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/mesh/primitives.h"
#include "tests/core/soup_builders.h"

using namespace bcs;

TEST(Topology, ClosedGenusOfPrimitives) {
  EXPECT_EQ(closed_genus(SurfaceMesh::from_soup(make_icosphere(320))), 0);
  EXPECT_EQ(closed_genus(SurfaceMesh::from_soup(make_torus(1000))), 1);
  EXPECT_EQ(closed_genus(SurfaceMesh::from_soup(make_genus_surface(3, 2000))), 3);
}

TEST(Topology, ComponentsOfTwoBodies) {
  const auto s = test::concatenate(make_torus(600), test::tetrahedron(Vec3(5, 0, 0)));
  const SurfaceMesh m = SurfaceMesh::from_soup(s);
  int n = 0;
  const auto id = face_components(m, &n);
  EXPECT_EQ(n, 2);
  EXPECT_NE(id.front(), id.back());
  const auto comps = component_topology(m);
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_EQ(comps[id.front()].genus, 1);
  EXPECT_EQ(comps[id.back()].genus, 0);
  EXPECT_EQ(comps[id.back()].chi, 2);
  EXPECT_EQ(comps[id.back()].faces, 4);
  try {
    closed_genus(m);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("2 components"), std::string::npos);
  }
}

TEST(Topology, BoundaryLoopsAreOrderedChains) {
  // A torus with two faces removed far apart: two loops of three edges each.
  auto s = make_torus(800);
  s.triangles.erase(s.triangles.begin() + 400);
  s.triangles.erase(s.triangles.begin());
  const SurfaceMesh m = SurfaceMesh::from_soup(s);
  const auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 2u);
  for (const auto& loop : loops) {
    ASSERT_EQ(loop.size(), 3u);
    for (size_t i = 0; i < loop.size(); ++i) {
      EXPECT_LT(m.twin(loop[i]), 0);
      EXPECT_EQ(m.head(loop[i]), m.tail(loop[(i + 1) % loop.size()]));
    }
  }
  const auto comps = component_topology(m);
  ASSERT_EQ(comps.size(), 1u);
  EXPECT_EQ(comps[0].boundary_loops, 2);
  EXPECT_EQ(comps[0].genus, 1);
  EXPECT_THROW(closed_genus(m), MeshError);
}
