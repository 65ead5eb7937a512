#include "core/mesh/repair/validate.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validation_report_format.h"
#include "tests/core/soup_builders.h"

using namespace bcs;

TEST(Validate, IcosphereIsClosedGenusZero) {
  const auto r = validate(make_icosphere(320));
  EXPECT_EQ(r.V, 162);
  EXPECT_EQ(r.F, 320);
  EXPECT_EQ(r.E, 480);
  EXPECT_EQ(r.chi, 2);
  EXPECT_EQ(r.components, 1);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.consistently_oriented);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
  EXPECT_EQ(r.degenerate_faces + r.duplicate_faces + r.unused_vertices + r.invalid_faces, 0);
}

TEST(Validate, TorusHasGenusOne) {
  const auto r = validate(make_torus(2000));
  EXPECT_EQ(r.chi, 0);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 1);
}

TEST(Validate, TwoComponentsHaveNoSingleGenus) {
  const auto s = test::concatenate(test::tetrahedron(), make_torus(500));
  const auto r = validate(s);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.chi, 2);
  EXPECT_FALSE(r.genus.has_value());
  ASSERT_EQ(r.component_reports.size(), 2u);
  EXPECT_EQ(r.component_reports[0].genus, 1);  // torus has more faces: listed first
  EXPECT_EQ(r.component_reports[1].genus, 0);
  EXPECT_EQ(r.component_reports[1].faces, 4);
}

TEST(Validate, OpenTetrahedronHasOneBoundaryLoop) {
  auto s = test::tetrahedron();
  s.triangles.pop_back();
  const auto r = validate(s);
  EXPECT_EQ(r.boundary_loops(), 1);
  EXPECT_EQ(r.boundary_loop_lengths, std::vector<int>{3});
  EXPECT_EQ(r.boundary_edges, 3);
  EXPECT_EQ(r.chi, 1);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_EQ(r.component_reports[0].genus, 0);  // a disk
}

TEST(Validate, FlippedFaceIsOrientableButInconsistent) {
  auto s = test::tetrahedron();
  std::swap(s.triangles[2][1], s.triangles[2][2]);
  const auto r = validate(s);
  EXPECT_TRUE(r.orientable);
  EXPECT_FALSE(r.consistently_oriented);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.genus, 0);  // genus is topological: an orientable surface has one either way
}

TEST(Validate, MoebiusBandIsNotOrientable) {
  const auto r = validate(test::moebius_band(12));
  EXPECT_FALSE(r.orientable);
  EXPECT_EQ(r.boundary_loop_lengths, std::vector<int>{24});
  EXPECT_EQ(r.chi, 0);
  EXPECT_FALSE(r.component_reports[0].genus.has_value());
}

TEST(Validate, BookOfThreePagesHasANonManifoldEdge) {
  TriangleSoup s;
  s.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const auto r = validate(s);
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_EQ(r.E, 7);
  EXPECT_EQ(r.components, 1);
  EXPECT_FALSE(r.manifold());
  EXPECT_FALSE(r.component_reports[0].manifold);
}

TEST(Validate, TwoTetrahedraTouchingAtAVertexMakeAPinch) {
  auto b = test::tetrahedron(Vec3(2, 2, 2));  // its vertex 0 sits at (3,3,3); move it onto a's
  auto s = test::concatenate(test::tetrahedron(), b);
  // Glue b's vertex 4 (its 0) onto a's vertex 0: every face of b that used 4 now uses 0.
  for (auto& t : s.triangles)
    for (int& v : t)
      if (v == 4) v = 0;
  s.positions[4] = Vec3(9, 9, 9);
  const auto r = validate(s);
  EXPECT_EQ(r.nonmanifold_vertices, 1);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.unused_vertices, 1);
  EXPECT_EQ(r.components, 2);  // faces sharing only a vertex are not joined
  EXPECT_TRUE(r.closed());
  EXPECT_FALSE(r.genus.has_value());
}

TEST(Validate, CountsDegenerateDuplicateInvalidAndNonFinite) {
  auto s = test::tetrahedron();
  s.positions.push_back({0.5, 0.5, 0.5});                       // 4: on the segment 0..?
  s.positions.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});  // 5
  s.positions.push_back({0, 0, 0});                             // 6: unused
  s.positions[4] = 0.5 * (s.positions[0] + s.positions[1]);     // collinear with 0 and 1
  s.triangles.push_back({0, 1, 4});    // zero area
  s.triangles.push_back({2, 2, 3});    // repeated id
  s.triangles.push_back({2, 1, 0});    // duplicate of {0,1,2} (reversed)
  s.triangles.push_back({0, 1, 99});   // out of range
  s.triangles.push_back({-1, 1, 2});   // negative
  s.triangles.push_back({5, 1, 2});    // touches the NaN vertex
  const auto r = validate(s);
  EXPECT_EQ(r.degenerate_faces, 2);
  EXPECT_EQ(r.duplicate_faces, 1);
  EXPECT_EQ(r.invalid_faces, 2);
  EXPECT_EQ(r.nonfinite_vertices, 1);
  EXPECT_EQ(r.unused_vertices, 1);
  EXPECT_FALSE(r.genus.has_value());
}

TEST(Validate, EmptySoupIsReportedNotThrown) {
  const auto r = validate(TriangleSoup{});
  EXPECT_EQ(r.V + r.E + r.F + r.components, 0);
  EXPECT_FALSE(r.genus.has_value());
}

TEST(ValidationReportFormat, JsonHasTheContractKeys) {
  const auto j = report_json(validate(make_torus(800)));
  for (const char* k : {"V", "E", "F", "chi", "components", "boundary_loops", "nonmanifold_edges",
                        "nonmanifold_vertices"})
    EXPECT_TRUE(j.at(k).is_number_integer()) << k;
  EXPECT_TRUE(j.at("orientable").is_boolean());
  EXPECT_EQ(j.at("schema"), 1);
  EXPECT_EQ(j.at("genus"), 1);
  const auto open = report_json(validate(test::moebius_band()));
  EXPECT_TRUE(open.at("genus").is_null());
  EXPECT_EQ(open.at("orientable"), false);
}

TEST(ValidationReportFormat, TextNamesProblemsAndFixes) {
  auto s = test::tetrahedron();
  s.triangles.pop_back();
  const std::string t = report_text(validate(s));
  EXPECT_NE(t.find("boundary loops 1 (edges: 3)"), std::string::npos) << t;
  EXPECT_NE(t.find("--fill-holes"), std::string::npos) << t;
  EXPECT_NE(report_text(validate(make_icosphere(80))).find("genus 0"), std::string::npos);
}

TEST(ValidationReportFormat, TextListsEveryProblemTheGateSeesInItsOrderThenDuplicates) {
  auto s = test::tetrahedron();
  s.triangles.pop_back();                   // open
  s.triangles.push_back(s.triangles[0]);    // a duplicate face
  s.positions.push_back(Vec3(5, 5, 5));     // an unused vertex
  const ValidationReport r = validate(s);
  const std::vector<std::string> gate = closed_manifold_problems(r);
  // The removed face's edge with face 0 now has face 0 and its copy, running the same way.
  ASSERT_EQ(gate.size(), 4u);
  EXPECT_EQ(gate[0].rfind("mesh has 2 non-manifold edges (edges with more than two faces)", 0), 0u) << gate[0];
  EXPECT_EQ(gate[1], "mesh has 1 boundary loop (2 edges): branched covers need a closed surface; add --fill-holes");
  EXPECT_EQ(gate[2].rfind("mesh faces are not consistently oriented", 0), 0u) << gate[2];
  EXPECT_EQ(gate[3], "mesh has 1 unused vertex (in no face): add --drop-unused (it renumbers the vertices)");
  EXPECT_EQ(closed_manifold_problem(r), gate[0]);
  const std::string t = report_text(r);
  size_t at = 0;
  for (const std::string& line : gate) {
    const size_t found = t.find("  problem: " + line + "\n", at);
    ASSERT_NE(found, std::string::npos) << line << "\n" << t;
    at = found;
  }
  EXPECT_NE(t.find("  problem: 1 duplicate face", at), std::string::npos) << t;
  EXPECT_EQ(t.find("ok: a closed"), std::string::npos) << t;
}
