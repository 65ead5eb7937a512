#include "core/mesh/repair/repair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>


#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validate.h"
#include "core/mesh/signed_volume.h"
#include "tests/core/soup_builders.h"

using namespace bcs;

namespace {


// Two faces across edge a-b of `s`: returns {f, g, c, d} with f = (a, b, c) rotated, g the
// other face containing b->a and d its third vertex. Uses the first face's first edge.
struct EdgePair { int f, g, a, b, c, d; };
EdgePair first_edge_pair(const TriangleSoup& s) {
  const int a = s.triangles[0][0], b = s.triangles[0][1], c = s.triangles[0][2];
  for (int g = 1; g < static_cast<int>(s.triangles.size()); ++g)
    for (int k = 0; k < 3; ++k)
      if (s.triangles[g][k] == b && s.triangles[g][(k + 1) % 3] == a)
        return {0, g, a, b, c, s.triangles[g][(k + 2) % 3]};
  return {-1, -1, -1, -1, -1, -1};
}

}  // namespace

TEST(Repair, OrientFixesOneFlippedFace) {
  auto s = test::tetrahedron();
  std::swap(s.triangles[3][1], s.triangles[3][2]);
  const RepairReport r = orient_faces(s);
  EXPECT_EQ(r.changed, 1);
  const auto v = validate(s);
  EXPECT_TRUE(v.consistently_oriented);
  EXPECT_GT(signed_volume(s), 0);
}

TEST(Repair, OrientTurnsAnInsideOutTorusOutward) {
  auto s = make_torus(600);
  for (auto& t : s.triangles) std::swap(t[1], t[2]);
  ASSERT_LT(signed_volume(s), 0);
  const RepairReport r = orient_faces(s);
  EXPECT_EQ(r.changed, static_cast<int>(s.triangles.size()));
  EXPECT_GT(signed_volume(s), 0);
  EXPECT_NE(r.message.find("turned outward"), std::string::npos) << r.message;
}

TEST(Repair, OrientLeavesAMoebiusBandAndSaysSo) {
  auto s = test::moebius_band();
  const auto before = s.triangles;
  const RepairReport r = orient_faces(s);
  EXPECT_EQ(s.triangles, before);
  EXPECT_NE(r.message.find("non-orientable component was left"), std::string::npos) << r.message;
}

TEST(Repair, FillHolesClosesAPatchedTorusKeepingIds) {
  auto s = make_torus(800);
  const auto original = s.positions;
  // Remove the faces around vertex 0: one hole with a 6-edge (or so) boundary.
  std::vector<std::array<int, 3>> kept;
  for (const auto& t : s.triangles)
    if (t[0] != 0 && t[1] != 0 && t[2] != 0) kept.push_back(t);
  s.triangles = kept;
  ASSERT_EQ(validate(s).boundary_loops(), 1);
  const RepairReport r = fill_holes(s);
  EXPECT_EQ(r.changed, 1);
  // Vertex 0 is now unused; the centre is appended after every original vertex.
  ASSERT_EQ(s.positions.size(), original.size() + 1);
  for (size_t v = 0; v < original.size(); ++v) ASSERT_EQ(s.positions[v], original[v]);
  const auto v = validate(s);
  EXPECT_TRUE(v.closed());
  EXPECT_TRUE(v.consistently_oriented);
  EXPECT_EQ(v.component_reports[0].genus, 1);
}

TEST(Repair, FillHolesUsesOneTriangleForAThreeEdgeLoop) {
  auto s = test::tetrahedron();
  s.triangles.pop_back();
  fill_holes(s);
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(validate(s).genus, 0);
  EXPECT_TRUE(validate(s).consistently_oriented);
}

TEST(Repair, RemoveDegenerateCollapsesANeedleAndFlipsACap) {
  auto s = make_icosphere(320);
  const int nv = static_cast<int>(s.positions.size());
  // Needle: split edge a-b at a point 1e-13 (relative) from a, on both faces.
  {
    const EdgePair p = first_edge_pair(s);
    ASSERT_GE(p.g, 0);
    s.positions.push_back(s.positions[p.a] + 1e-13 * (s.positions[p.b] - s.positions[p.a]));
    const int m = nv;
    s.triangles[p.f] = {p.a, m, p.c};
    s.triangles[p.g] = {p.b, m, p.d};
    s.triangles.push_back({m, p.b, p.c});
    s.triangles.push_back({m, p.a, p.d});
  }
  // Cap: a vertex at the exact midpoint of another edge, splitting one side only.
  {
    const int f = 100;
    const int a = s.triangles[f][0], b = s.triangles[f][1], c = s.triangles[f][2];
    s.positions.push_back(0.5 * (s.positions[a] + s.positions[b]));
    const int m = nv + 1;
    s.triangles[f] = {a, m, c};
    s.triangles.push_back({m, b, c});
    s.triangles.push_back({b, m, a});  // zero area, longest edge a-b
  }
  s.triangles.push_back({5, 5, 6});  // a repeated id
  const auto before = validate(s);
  EXPECT_EQ(before.degenerate_faces, 4);
  const RepairReport r = remove_degenerate_faces(s);
  const auto after = validate(s);
  EXPECT_EQ(after.degenerate_faces, 0) << r.message;
  EXPECT_EQ(after.genus, 0);
  EXPECT_TRUE(after.consistently_oriented);
  EXPECT_EQ(after.unused_vertices, 1);  // the collapsed needle vertex; ids are kept
  EXPECT_NE(r.message.find("collapsed 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("flipped 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("removed 1"), std::string::npos) << r.message;
}

TEST(Repair, DropUnusedRenumbersAndSaysSo) {
  auto s = make_icosphere(80);
  const auto reference = s;
  s.positions.insert(s.positions.begin(), Vec3(9, 9, 9));
  for (auto& t : s.triangles)
    for (int& v : t) ++v;
  s.positions.push_back(Vec3(7, 7, 7));
  const RepairReport r = drop_unused_vertices(s);
  EXPECT_EQ(r.changed, 2);
  EXPECT_TRUE(r.renumbered);
  EXPECT_NE(r.message.find("RENUMBERED"), std::string::npos);
  EXPECT_EQ(s.positions, reference.positions);
  EXPECT_EQ(s.triangles, reference.triangles);
}

TEST(Repair, KeepLargestComponent) {
  const auto torus = make_torus(600);
  auto s = test::concatenate(test::tetrahedron(Vec3(5, 0, 0)), torus);
  const RepairReport r = keep_largest_component(s);
  EXPECT_TRUE(r.renumbered);
  EXPECT_EQ(s.positions, torus.positions);  // the torus came second: its ids shift down
  EXPECT_EQ(s.triangles, torus.triangles);
  EXPECT_EQ(validate(s).genus, 1);
}

TEST(Repair, ApplyRepairsMakesAnAcceptableSurface) {
  auto s = make_torus(800);
  for (size_t f = 0; f < s.triangles.size(); f += 7) std::swap(s.triangles[f][1], s.triangles[f][2]);
  s.triangles.erase(s.triangles.begin() + 10, s.triangles.begin() + 13);
  s = test::concatenate(s, test::tetrahedron(Vec3(9, 0, 0)));
  s.positions.push_back(Vec3(1, 2, 3));
  EXPECT_FALSE(closed_manifold_problem(validate(s)).empty());
  RepairOptions all;
  all.orient = all.fill_holes = all.remove_degenerate = all.drop_unused = all.largest_component = true;
  const auto steps = apply_repairs(s, all);
  EXPECT_GE(steps.size(), 5u);
  EXPECT_EQ(closed_manifold_problem(validate(s)), "");
  const SurfaceMesh m = require_closed_manifold(s);
  EXPECT_EQ(m.euler_characteristic(), 0);
  EXPECT_GT(signed_volume(s), 0);
}

TEST(Repair, RandomSoupsNeverBreakValidationOrRepairs) {
  // Garbage in (random ids, some out of range or repeated, NaN coordinates): validation and
  // every repair must finish, keep their counting invariants, and never crash.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    TriangleSoup s;
    const int nv = 3 + static_cast<int>(rng() % 30), nf = static_cast<int>(rng() % 60);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int v = 0; v < nv; ++v) s.positions.push_back(Vec3(u(rng), u(rng), rng() % 50 ? u(rng) : NAN));
    for (int f = 0; f < nf; ++f) {
      std::array<int, 3> t;
      for (int& x : t) x = static_cast<int>(rng() % (nv + 2)) - (rng() % 40 == 0 ? nv + 5 : 0);
      s.triangles.push_back(t);
    }
    const ValidationReport r = validate(s);
    int loop_edges = 0;
    for (int l : r.boundary_loop_lengths) loop_edges += l;
    ASSERT_EQ(loop_edges, r.boundary_edges);
    ASSERT_LE(r.E, 3 * r.F);
    ASSERT_GE(r.V, r.unused_vertices);
    RepairOptions all;
    all.orient = all.fill_holes = all.remove_degenerate = all.drop_unused = all.largest_component = true;
    ASSERT_NO_THROW(apply_repairs(s, all));  // repairs report what they cannot do
    const ValidationReport after = validate(s);
    ASSERT_EQ(after.unused_vertices, 0);  // drop-unused runs last
    ASSERT_LE(after.components, 1);       // largest-component ran before it
  }
}
