// Verification must be able to fail: deliberately corrupted covers are rejected, each with a
// message naming what is wrong.
#include <gtest/gtest.h>

#include <numbers>
#include <numeric>
#include <random>

#include "core/common/error.h"
#include "core/cover/branched_cover.h"
#include "core/cover/cut_graph.h"
#include "core/cover/verify_cover.h"
#include "core/field/face_frames.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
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
  BranchedCover cover;
};

Fixture make(int N) {
  Fixture x;
  x.base = SurfaceMesh::from_soup(make_torus(400));
  x.field = bcs_test::random_rosy_field(x.base.num_faces(), N, 5);
  x.matching = principal_matching(x.base, edge_transport(x.base, face_frames(x.base)), x.field);
  x.k = vertex_index_k(x.base, x.matching, angle_defects(x.base));
  x.cut = grow_cut_graph(x.base, x.matching, x.k);
  x.cover = build_cover(x.base, x.cut, x.k);
  return x;
}

bool mentions(const CoverReport& r, const std::string& what) {
  for (const auto& f : r.failures)
    if (f.find(what) != std::string::npos) return true;
  return false;
}

CoverReport check(const Fixture& x, const SurfaceMesh& mesh) {
  return check_cover(x.base, x.field, mesh, cover_face_base_faces(x.cover), cover_face_directions(x.cover),
                     x.cover.base_vertex);
}

}  // namespace

// check_cover reports rather than throws, so each figure here can fail; Riemann-Hurwitz, the
// preimages and the lifted indices are computed in the test from the cover mesh and the k's.
TEST(CoverVerify, TheBuiltCoverPassesWithTheFiguresOfTheFormulas) {
  const Fixture x = make(4);
  const CoverReport r = check(x, x.cover.mesh);
  EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures[0]);
  EXPECT_TRUE(r.closed && r.orientable && r.manifold && r.covering_map && r.lifted_indices);
  const SurfaceMesh& c = x.cover.mesh;
  const int chi = c.num_vertices() - c.num_edges() + c.num_faces();
  long long rhs = 4LL * (x.base.num_vertices() - x.base.num_edges() + x.base.num_faces());
  for (int k : x.k) rhs -= 4 - std::gcd(k, 4);
  EXPECT_EQ(chi, rhs);
  EXPECT_EQ(r.riemann_hurwitz_lhs, chi);
  EXPECT_EQ(r.riemann_hurwitz_rhs, rhs);
  EXPECT_TRUE(r.riemann_hurwitz_holds);
  std::vector<int> over(x.base.num_vertices(), 0);
  for (int v : x.cover.base_vertex) ++over[v];
  int singular = 0;
  for (int k : x.k) singular += k != 0;
  ASSERT_EQ(static_cast<int>(r.ramification.size()), singular);
  for (const auto& ram : r.ramification) {
    const int k = x.k[ram.base_vertex], d = std::gcd(k, 4);
    EXPECT_EQ(ram.k, k);
    EXPECT_EQ(ram.preimages, over[ram.base_vertex]);
    EXPECT_EQ(over[ram.base_vertex], d);
    ASSERT_EQ(ram.lifted_index.size(), ram.cover_vertices.size());
    for (int i : ram.lifted_index) EXPECT_EQ(i, (k - 4) / d + 1);
  }
  EXPECT_NO_THROW(verify_cover(x.base, x.field, x.cover));  // the throwing form agrees
}

// The colocated cover's lifted indices come from the base's geometry (each cover face is its
// base face); a cover whose vertices moved is measured from its own: both must agree.
TEST(CoverVerify, MovedCoverVerticesAreMeasuredFromTheirOwnGeometry) {
  const Fixture x = make(4);
  const CoverReport colocated = verify_cover(x.base, x.field, x.cover);
  std::vector<Vec3> moved = x.cover.mesh.positions();
  for (auto& p : moved) p *= 1.0 + 1e-9;  // the same shape, other coordinates
  const SurfaceMesh m = SurfaceMesh::from_gluing(moved, x.cover.mesh.triangles(), [&] {
    std::vector<int> twin(x.cover.mesh.num_halfedges());
    for (int h = 0; h < x.cover.mesh.num_halfedges(); ++h) twin[h] = x.cover.mesh.twin(h);
    return twin;
  }());
  const CoverReport own = check(x, m);
  ASSERT_TRUE(own.ok());
  ASSERT_EQ(own.ramification.size(), colocated.ramification.size());
  for (size_t i = 0; i < own.ramification.size(); ++i)
    EXPECT_EQ(own.ramification[i].lifted_index, colocated.ramification[i].lifted_index);
}

TEST(CoverVerify, AWrongDirectionIsRejected) {
  Fixture x = make(4);
  std::vector<int> dir = cover_face_directions(x.cover);
  dir[7] = (dir[7] + 1) % 4;
  const CoverReport r = check_cover(x.base, x.field, x.cover.mesh, cover_face_base_faces(x.cover), dir, x.cover.base_vertex);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.covering_map);
  x.cover.offset[7] = (x.cover.offset[7] + 1) % 4;  // the same corruption inside the cover
  EXPECT_THROW(verify_cover(x.base, x.field, x.cover), CoverError);
}

TEST(CoverVerify, AWrongGluingIsRejected) {
  // Glue one edge with a wrong layer gap: the result is a fine surface, but a cover of a
  // different field, so the matching across that edge is wrong.
  Fixture x = make(4);
  CutGraph bad = x.cut;
  int e = 0;
  while (x.base.is_boundary_edge(e)) ++e;
  bad.layer_gap[e] = (bad.layer_gap[e] + 1) % 4;
  std::vector<int> k = x.k;  // the shifts the bad gluing gives around the edge's endpoints
  const int h = x.base.edge_halfedge(e);
  k[x.base.tail(h)] -= 1;  // the fan of tail(h) crosses e from face(twin h) into face(h)
  k[x.base.head(h)] += 1;
  const BranchedCover wrong = build_cover(x.base, bad, k);
  const CoverReport r = check_cover(x.base, x.field, wrong.mesh, cover_face_base_faces(wrong),
                                    cover_face_directions(wrong), wrong.base_vertex);
  EXPECT_FALSE(r.covering_map);
  EXPECT_TRUE(mentions(r, "the field matches it to direction")) << (r.failures.empty() ? "" : r.failures[0]);
}

TEST(CoverVerify, AnOpenCoverIsRejected) {
  const Fixture x = make(3);
  std::vector<int> twin = x.cover.mesh.twins();
  const int h = 10, t = twin[10];
  twin[h] = twin[t] = -1;
  const SurfaceMesh open = SurfaceMesh::from_gluing(x.cover.mesh.positions(), x.cover.mesh.triangles(), twin);
  const CoverReport r = check(x, open);
  EXPECT_FALSE(r.closed);
  EXPECT_TRUE(mentions(r, "not closed"));
}

TEST(CoverVerify, AGluingBetweenOtherVerticesIsRejected) {
  // Two glued pairs re-paired across each other: every twin is still mutual, but each new pair
  // joins edges between other vertices (the check compares them once per pair).
  const Fixture x = make(3);
  std::vector<int> twin = x.cover.mesh.twins();
  const int h = 10, t = twin[h], h2 = x.cover.mesh.num_halfedges() / 2, t2 = twin[h2];
  ASSERT_NE(h2, t);
  twin[h] = t2, twin[t2] = h, twin[h2] = t, twin[t] = h2;
  const SurfaceMesh twisted =
      SurfaceMesh::from_gluing(x.cover.mesh.positions(), x.cover.mesh.triangles(), twin, /*check_gluing=*/false);
  const CoverReport r = check(x, twisted);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.orientable);
  EXPECT_TRUE(mentions(r, "do not run opposite between the same vertices"));
}

TEST(CoverVerify, MergedLiftsAreRejected) {
  // Relabel one lift of a regular base vertex as another: the twins still pair the same
  // vertices, but that cover vertex now has two fans and the base vertex too few preimages.
  const Fixture x = make(4);
  int v = 0;
  while (x.k[v] != 0) ++v;
  const std::vector<int> lifts = x.cover.cover_vertices_over(v);
  ASSERT_EQ(lifts.size(), 4u);
  auto tris = x.cover.mesh.triangles();
  for (auto& t : tris)
    for (int& p : t)
      if (p == lifts[1]) p = lifts[0];
  const SurfaceMesh merged = SurfaceMesh::from_gluing(x.cover.mesh.positions(), tris, x.cover.mesh.twins());
  const CoverReport r = check(x, merged);
  EXPECT_FALSE(r.manifold);
  EXPECT_TRUE(mentions(r, "not a manifold vertex"));
}

TEST(CoverVerify, AWrongVertexMapIsRejected) {
  Fixture x = make(2);
  std::vector<int> bv = x.cover.base_vertex;
  bv[0] = (bv[0] + 1) % x.base.num_vertices();
  const CoverReport r = check_cover(x.base, x.field, x.cover.mesh, cover_face_base_faces(x.cover),
                                    cover_face_directions(x.cover), bv);
  EXPECT_FALSE(r.covering_map);
  EXPECT_TRUE(mentions(r, "lies over base vertex"));
}

TEST(CoverVerify, AMissingLayerIsRejected) {
  const Fixture x = make(3);
  const Fixture y = make(2);
  const CoverReport r = check(x, y.cover.mesh);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(mentions(r, "faces but an 3-fold cover") || mentions(r, "needs"));
}
