#pragma once
// Shared by the animation tests: planar test meshes, and the checks every inflation frame
// must pass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/animate/inflation.h"
#include "core/common/error.h"
#include "core/cover/verify_cover.h"
#include "core/mesh/geometry.h"
#include "core/realize/layer_placement.h"
#include "tests/core/realize_test_support.h"

namespace bcs_test {

// Concentric rings of `sectors` vertices at radii r0 .. r1 in the plane z = 0, alternate
// rings turned by half a sector, joined by triangles counter-clockwise seen from +z. With
// r0 == 0 the first ring is one centre vertex (vertex 0): a disk; else an annulus.
inline bcs::SurfaceMesh polar_mesh(double r0, double r1, int rings, int sectors) {
  std::vector<bcs::Vec3> p;
  std::vector<std::array<int, 3>> t;
  const auto id = [&](int i, int j) { return (r0 == 0 ? 1 + (i - 1) * sectors : i * sectors) + (j % sectors + sectors) % sectors; };
  if (r0 == 0) p.emplace_back(0, 0, 0);
  for (int i = r0 == 0 ? 1 : 0; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double r = r0 + (r1 - r0) * i / rings, a = 2 * std::numbers::pi * (j + 0.5 * (i % 2)) / sectors;
      p.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
  for (int j = 0; r0 == 0 && j < sectors; ++j) t.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = r0 == 0 ? 1 : 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      // Ring i + 1 is turned by half a sector more (or less) than ring i.
      const int s = i % 2;
      t.push_back({id(i, j), id(i + 1, j - 1 + s), id(i + 1, j + s)});
      t.push_back({id(i, j), id(i + 1, j + s), id(i, j + 1)});
    }
  return bcs::SurfaceMesh::from_triangles(std::move(p), std::move(t));
}

// Twice the signed area of a chart triangle.
inline double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

// The structural half of the existing cover check (geometry free) on the cover's
// connectivity with `positions`: it must measure what it measures on the cover.
inline void expect_cover_structure(const bcs::VerifiedCover& c, const std::vector<bcs::Vec3>& positions) {
  bcs::SurfaceMesh realized = c.cover.mesh;
  realized.positions() = positions;
  const std::vector<int> base_face = bcs::cover_face_base_faces(c.cover), direction = bcs::cover_face_directions(c.cover);
  bcs::CoverCheck check(c.safe.mesh, c.safe.field, realized, base_face, direction, c.cover.base_vertex);
  check.check_structure();
  const bcs::CoverReport r = check.take_report();
  EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures[0]);
  EXPECT_TRUE(r.closed && r.orientable && r.manifold && r.covering_map && r.riemann_hurwitz_holds);
  EXPECT_EQ(r.chi_cover, c.report.chi_cover);
  EXPECT_EQ(r.components, c.report.components);
  EXPECT_EQ(r.components_genus, c.report.components_genus);
}

// A frame of an animation: every position finite, no face smaller than 1e-8 of the base's
// bounding radius squared (none degenerate), and the cover's structure.
inline void expect_sound_frame(const bcs::VerifiedCover& c, const std::vector<bcs::Vec3>& x) {
  const double rho = bcs::bounds_of(c.safe.mesh.positions()).radius;
  for (size_t v = 0; v < x.size(); ++v) ASSERT_TRUE(x[v].allFinite()) << "vertex " << v;
  double smallest = INFINITY;
  for (const auto& t : c.cover.mesh.triangles())
    smallest = std::min(smallest, 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm());
  EXPECT_GT(smallest, 1e-8 * rho * rho);
  expect_cover_structure(c, x);
}

// The morph's contract at sampled times: t = 0 is the rest pose bit for bit, every frame is
// sound, and the fixed vertices never move (bit for bit).
inline void expect_morph_contract(const bcs::VerifiedCover& c, const bcs::Inflation& inf) {
  EXPECT_EQ(inf.positions(0), inf.rest());
  for (double t : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const std::vector<bcs::Vec3> x = inf.positions(t);
    expect_sound_frame(c, x);
    for (size_t v = 0; v < x.size(); ++v)
      if (inf.vertex_parts()[v] == bcs::MorphPart::fixed) ASSERT_EQ(x[v], inf.rest()[v]) << v;
  }
}

}  // namespace bcs_test
