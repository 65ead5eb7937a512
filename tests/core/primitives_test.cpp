#include "core/mesh/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/error.h"
#include "core/mesh/geometry.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validate.h"
#include "core/mesh/signed_volume.h"

using namespace bcs;

namespace {


double min_corner_angle_degrees(const SurfaceMesh& m) {
  double lo = 180;
  for (int h = 0; h < m.num_halfedges(); ++h) lo = std::min(lo, corner_angle(m, h) * 180 / std::numbers::pi);
  return lo;
}

}  // namespace

class GenusSurface : public ::testing::TestWithParam<int> {};

TEST_P(GenusSurface, ClosedManifoldOutwardOfTheStatedGenusAtSeveralResolutions) {
  const int g = GetParam();
  int previous_faces = 0;
  for (int target : {500, 8000, 40000, 200000}) {
    const TriangleSoup s = make_genus_surface(g, target);
    EXPECT_EQ(s.name, "genus" + std::to_string(g));
    const ValidationReport r = validate(s);
    ASSERT_EQ(r.genus, g) << "target " << target;
    EXPECT_TRUE(r.consistently_oriented);
    EXPECT_EQ(r.degenerate_faces + r.duplicate_faces + r.unused_vertices, 0);
    EXPECT_GT(signed_volume(s), 0) << "normals must point outward";
    // The nearest 4x level: within a factor 2 of the target (genus 8 starts above 500).
    EXPECT_LT(static_cast<double>(s.triangles.size()), 2.0 * std::max(target, 1100)) << target;
    EXPECT_GT(static_cast<double>(s.triangles.size()), target / 2.0) << target;
    EXPECT_GE(static_cast<int>(s.triangles.size()), previous_faces);
    previous_faces = static_cast<int>(s.triangles.size());
    // Smooth, with good triangles: no sliver, and a fine level has no sharp crease.
    const SurfaceMesh m = require_closed_manifold(s);
    EXPECT_GT(min_corner_angle_degrees(m), 20.0) << "target " << target;
    if (target >= 8000) {
      double worst = 1;
      for (int e = 0; e < m.num_edges(); ++e) {
        const int h = m.edge_halfedge(e);
        worst = std::min(worst, face_normal(m, SurfaceMesh::face_of(h)).dot(face_normal(m, SurfaceMesh::face_of(m.twin(h)))));
      }
      // Two subdivision levels already round every box corner; each further level halves it.
      const double limit_degrees = target >= 40000 ? 30 : 45;
      EXPECT_GT(worst, std::cos(limit_degrees * std::numbers::pi / 180))
          << "dihedral angle too sharp for a smooth surface at " << s.triangles.size() << " faces";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Genus2To8, GenusSurface, ::testing::Range(2, 9));

TEST(Primitives, ByNameCoversEveryListedName) {
  for (const auto& name : primitive_names()) {
    const TriangleSoup s = make_primitive(name, 2000);
    const ValidationReport r = validate(s);
    ASSERT_TRUE(r.genus.has_value()) << name;
    const int expected = name == "icosphere" ? 0 : name == "torus" ? 1 : name[5] - '0';
    EXPECT_EQ(*r.genus, expected) << name;
    EXPECT_GT(signed_volume(s), 0) << name;
  }
}

TEST(Primitives, UnknownNameListsTheValidOnes) {
  try {
    make_primitive("genus9", 1000);
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown primitive 'genus9'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("icosphere, torus, genus2"), std::string::npos) << msg;
  }
  EXPECT_THROW(make_genus_surface(1, 1000), Error);
  EXPECT_THROW(make_primitive("torus", 3), Error);
}

// A scene link can name any primitive (found through the page: a 2-million-character name
// made a 2-million-character message); the name is quoted short, on one line.
TEST(Primitives, AnUnknownNameIsQuotedShortInOneLine) {
  try {
    make_primitive(std::string(2'000'000, 'x') + "\n", 1000);
    FAIL();
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_LT(msg.size(), 200u) << msg.substr(0, 200);
    EXPECT_EQ(msg.find('\n'), std::string::npos);
    EXPECT_NE(msg.find("unknown primitive 'xxxx"), std::string::npos) << msg;
  }
}
