#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/animate/chart_weights.h"
#include "core/animate/cylinder_parametrisation.h"
#include "core/animate/disk_parametrisation.h"
#include "core/animate/region_patch.h"
#include "core/animate/target_surfaces.h"
#include "core/mesh/topology.h"
#include "core/realize/cotan_laplacian.h"
#include "tests/core/animate_test_support.h"

using namespace bcs;

namespace {

double wrap(double a) { return a - std::round(a); }  // into [-1/2, 1/2]

// Every face of a chart turns the surface's way (positive signed area), y shifted where asked.
int folded_faces(const SurfaceMesh& m, const std::vector<Eigen::Vector2d>& q,
                 const std::vector<std::array<char, 3>>* shift = nullptr) {
  int folded = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    Eigen::Vector2d c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = q[m.triangle(f)[k]];
      if (shift) c[k].y() += (*shift)[f][k];
    }
    folded += !(bcs_test::signed_area(c[0], c[1], c[2]) > 0);
  }
  return folded;
}

}  // namespace

TEST(AnimateCharts, DiskChartIsOneToOneWithItsCentreAtZero) {
  const SurfaceMesh disk = bcs_test::polar_mesh(0, 2, 8, 32);
  ASSERT_EQ(region_shape_problem(disk, 1, 1), "");
  for (int centre : {0, 1 + 32 * 2 + 5}) {  // the middle, and a vertex of the third ring
    SCOPED_TRACE("centre " + std::to_string(centre));
    const DiskParametrisation chart(disk, centre);
    const std::vector<Eigen::Vector2d>& uv = chart.uv();
    EXPECT_EQ(uv[centre], Eigen::Vector2d::Zero());
    std::vector<char> on_boundary(disk.num_vertices(), 0);
    for (int v : chart.boundary()) {
      on_boundary[v] = 1;
      EXPECT_NEAR(uv[v].norm(), 1, 1e-12);
    }
    EXPECT_EQ(chart.boundary().size(), 32u);
    for (int v = 0; v < disk.num_vertices(); ++v)
      if (!on_boundary[v]) EXPECT_LT(uv[v].norm(), 1) << v;
    EXPECT_EQ(folded_faces(disk, uv), 0);
  }
  // Round its middle, a round disk goes onto itself: cotangent weights reproduce linear
  // functions and the boundary values are one, so the map is p / 2 (measured 2e-15), turned
  // so that the boundary's first vertex is at angle 0.
  const DiskParametrisation chart(disk, 0);
  const Vec3 first = disk.position(chart.boundary()[0]);
  const double turn = -std::atan2(first.y(), first.x());
  double worst = 0;
  for (int v = 0; v < disk.num_vertices(); ++v) {
    const Vec3 p = disk.position(v) / 2;
    const Eigen::Vector2d expected(std::cos(turn) * p.x() - std::sin(turn) * p.y(), std::sin(turn) * p.x() + std::cos(turn) * p.y());
    worst = std::max(worst, (chart.uv()[v] - expected).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(AnimateCharts, SteppedChartsEqualOneShotChartsBitForBit) {
  const SurfaceMesh disk = bcs_test::polar_mesh(0, 1, 12, 40), annulus = bcs_test::polar_mesh(1, 2, 10, 48);
  const DiskParametrisation disk_now(disk, 0);
  DiskParametrisation disk_steps(disk, 0, Factorise::in_steps);
  const CylinderParametrisation band_now(annulus);
  CylinderParametrisation band_steps(annulus, Factorise::in_steps);
  EXPECT_FALSE(disk_steps.ready());
  EXPECT_THROW(disk_steps.uv(), InternalError);
  int steps = 0;
  while (!disk_steps.prepare(0) || !band_steps.prepare(0)) ++steps;
  EXPECT_GT(steps, 0);
  EXPECT_EQ(disk_steps.uv(), disk_now.uv());
  EXPECT_EQ(band_steps.xy(), band_now.xy());
}

TEST(AnimateCharts, DiskChartRefusesACentreOnItsBoundary) {
  const SurfaceMesh disk = bcs_test::polar_mesh(0, 1, 3, 12);
  const std::string message = bcs_test::cover_error_of([&] { DiskParametrisation(disk, disk.num_vertices() - 1); });
  EXPECT_EQ(message, "the neighbourhood does not surround its centre: choose a larger size");
}

// On a round annulus the chart is known: x = log(r / r0) / log(r1 / r0) (harmonic, 0 and 1
// on the circles) and y the angle from the cut over 2 pi (harmonic with period 1, free on the
// circles), up to the discretisation.
TEST(AnimateCharts, CylinderChartUnfoldsARoundAnnulusOntoTheRectangle) {
  const SurfaceMesh annulus = bcs_test::polar_mesh(1, 2, 12, 64);
  ASSERT_EQ(region_shape_problem(annulus, 0, 2), "");
  ASSERT_EQ(boundary_face_problem(annulus), "");
  const CylinderParametrisation chart(annulus);
  const std::vector<Eigen::Vector2d>& xy = chart.xy();
  for (int v : chart.loop_a()) EXPECT_EQ(xy[v].x(), 0);
  for (int v : chart.loop_b()) EXPECT_EQ(xy[v].x(), 1);
  EXPECT_EQ(chart.loop_a().size(), 64u);
  EXPECT_EQ(chart.loop_b().size(), 64u);
  const bool a_inside = annulus.position(chart.loop_a()[0]).norm() < 1.5;
  ASSERT_GE(chart.cut().size(), 13u);  // 12 rings: at least 12 steps across
  for (size_t i = 0; i < chart.cut().size(); ++i) {
    EXPECT_LT(std::abs(wrap(xy[chart.cut()[i]].y())), 0.01);  // free, near the loops' 0
    if (i > 0) EXPECT_GT(xy[chart.cut()[i]].x(), xy[chart.cut()[i - 1]].x());
  }
  const Vec3 c0 = annulus.position(chart.cut()[0]);
  const double angle0 = std::atan2(c0.y(), c0.x());
  double worst_x = 0, worst_y = 0;
  for (int v = 0; v < annulus.num_vertices(); ++v) {
    const Vec3 p = annulus.position(v);
    const double x = std::log(p.norm()) / std::log(2.0), turn = (std::atan2(p.y(), p.x()) - angle0) / (2 * std::numbers::pi);
    worst_x = std::max(worst_x, std::abs(xy[v].x() - (a_inside ? x : 1 - x)));
    // y increases to the left of x: counter-clockwise when x runs outwards.
    worst_y = std::max(worst_y, std::abs(wrap(xy[v].y() - (a_inside ? turn : -turn))));
  }
  EXPECT_LT(worst_x, 1e-4);  // measured 3e-5
  // Free on the circles, y is the angle itself (measured 2e-14; held by arc length from the
  // cut's two ends, which lie on rings turned half a sector apart, it was off by 1/128).
  EXPECT_LT(worst_y, 1e-9);
  EXPECT_EQ(folded_faces(annulus, xy, &chart.corner_shift()), 0);
  // Shifts sit only on the cut's vertices.
  std::vector<char> on_cut(annulus.num_vertices(), 0);
  for (int v : chart.cut()) on_cut[v] = 1;
  int shifted = 0;
  for (int f = 0; f < annulus.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (chart.corner_shift()[f][k]) {
        EXPECT_TRUE(on_cut[annulus.triangle(f)[k]]);
        ++shifted;
      }
  EXPECT_GT(shifted, 0);
}

// A boundary much longer than the band beside it (a zigzag over a quarter of the outer
// circle, as a band's boundary that passes a ramification point) must not shear the chart:
// y is free on the boundaries, so it still follows the angle inside and on both circles.
// (Held by arc length on the circles, y on the outer circle ran ahead by the zigzag's extra
// length and the rings in between were sheared.)
TEST(AnimateCharts, CylinderChartIsNotShearedByALongBoundary) {
  SurfaceMesh annulus = bcs_test::polar_mesh(1, 2, 12, 64);
  std::vector<Vec3>& p = annulus.positions();
  for (Vec3& q : p) {
    const double angle = std::atan2(q.y(), q.x());
    if (q.norm() > 1.99 && angle > 0 && angle < std::numbers::pi / 2) {
      const int j = static_cast<int>(std::lround(angle / (2 * std::numbers::pi / 64)));
      q *= j % 2 ? 1.15 : 0.92;  // in and out: the outer circle is half as long again there
    }
  }
  ASSERT_EQ(region_shape_problem(annulus, 0, 2), "");
  const CylinderParametrisation chart(annulus);
  const std::vector<Eigen::Vector2d>& xy = chart.xy();
  const bool a_inside = annulus.position(chart.loop_a()[0]).norm() < 1.5;
  const Vec3 c0 = annulus.position(chart.cut()[0]);
  const double angle0 = std::atan2(c0.y(), c0.x());
  double worst = 0;
  for (int v = 0; v < annulus.num_vertices(); ++v) {
    const Vec3 q = annulus.position(v);
    const double turn = (std::atan2(q.y(), q.x()) - angle0) / (2 * std::numbers::pi);
    worst = std::max(worst, std::abs(wrap(xy[v].y() - (a_inside ? turn : -turn))));
  }
  EXPECT_LT(worst, 0.04);  // measured 0.025 (1.6 sectors); held by arc length: 0.113 (7 sectors)
  EXPECT_EQ(folded_faces(annulus, xy, &chart.corner_shift()), 0);
}

TEST(AnimateCharts, EarsAreTrimmedAndAFaceOnOneBoundaryIsRefused) {
  SurfaceMesh annulus = bcs_test::polar_mesh(1, 2, 4, 24);
  // An ear on the outer circle: a new vertex joined to two neighbours of the outer ring.
  std::vector<Vec3> p = annulus.positions();
  std::vector<std::array<int, 3>> t = annulus.triangles();
  const int a = 4 * 24, b = 4 * 24 + 1;  // consecutive vertices of the outer ring
  p.push_back(1.1 * (p[a] + p[b]) / 2);
  t.push_back({a, static_cast<int>(p.size()) - 1, b});
  const SurfaceMesh eared = SurfaceMesh::from_triangles(p, t);
  ASSERT_EQ(region_shape_problem(eared, 0, 2), "");
  EXPECT_EQ(boundary_face_problem(eared), "a face has its three corners on one of its boundaries");
  EXPECT_EQ(bcs_test::cover_error_of([&] { CylinderParametrisation{eared}; }),
            "the band cannot be unfolded onto a rectangle: a face has its three corners on one of its boundaries");
  std::vector<int> all(eared.num_faces());
  for (int f = 0; f < eared.num_faces(); ++f) all[f] = f;
  const std::vector<int> trimmed = without_ears(eared, all);
  EXPECT_EQ(trimmed.size(), all.size() - 1);
  EXPECT_EQ(std::count(trimmed.begin(), trimmed.end(), eared.num_faces() - 1), 0);
}

TEST(AnimateCharts, ShapeProblemsAreNamed) {
  const SurfaceMesh disk = bcs_test::polar_mesh(0, 1, 3, 12), annulus = bcs_test::polar_mesh(1, 2, 3, 12);
  EXPECT_EQ(region_shape_problem(disk, 1, 1), "");
  EXPECT_EQ(region_shape_problem(annulus, 1, 1), "it has 2 boundary loops, not 1");
  EXPECT_EQ(region_shape_problem(disk, 0, 2), "it has 1 boundary loop, not 2");
  // Two faces taken out round a vertex, not side by side: one piece, pinched there.
  const int v = 1 + 12 + 3;
  const std::vector<int> fan = disk.outgoing_halfedges(v);
  ASSERT_GE(fan.size(), 5u);
  std::vector<std::array<int, 3>> kept;
  for (int f = 0; f < disk.num_faces(); ++f)
    if (f != SurfaceMesh::face_of(fan[0]) && f != SurfaceMesh::face_of(fan[3])) kept.push_back(disk.triangle(f));
  const SurfaceMesh pinched = SurfaceMesh::from_triangles(disk.positions(), kept);
  EXPECT_EQ(region_shape_problem(pinched, 1, 1), "it is pinched at a vertex (two of its corners touch there)");
  EXPECT_EQ(region_shape_problem(SurfaceMesh::from_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}},
                                                            {{0, 1, 2}, {3, 4, 5}}),
                                 1, 1),
            "it falls into 2 pieces");
}

// Both target maps turn the chart's counter-clockwise way into outward normals, and land on
// their surfaces.
TEST(AnimateCharts, TargetSurfacesAreOrientedOutwards) {
  const SurfaceFrame f = surface_frame({1, 2, 3}, {0.3, -0.2, 0.9}, {1, 0, 0}, 25);
  EXPECT_NEAR(f.u.cross(f.v).dot(f.axis), 1, 1e-12);
  EXPECT_NEAR(f.u.dot(f.axis), 0, 1e-12);
  const double r = 0.7, major = 2, minor = 0.5, h = 1e-4;
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0.2), Eigen::Vector2d(-0.3, -0.6)}) {
    const Vec3 p = hemisphere_point(f, r, q);
    EXPECT_NEAR(hemisphere_distance(f, r, p), 0, 1e-12);
    const Vec3 n = (hemisphere_point(f, r, q + Eigen::Vector2d(h, 0)) - p).cross(hemisphere_point(f, r, q + Eigen::Vector2d(0, h)) - p);
    EXPECT_GT(n.dot(p - f.centre), 0);
  }
  EXPECT_NEAR((hemisphere_point(f, r, {0, 0}) - f.centre - r * f.axis).norm(), 0, 1e-12);
  EXPECT_NEAR(std::abs((hemisphere_point(f, r, {1, 0}) - f.centre).dot(f.axis)), 0, 1e-12);
  for (double x : {0.0, 0.3, 0.5, 0.9})
    for (double y : {0.0, 0.4, 0.95}) {
      const Vec3 p = half_torus_point(f, major, minor, x, y);
      EXPECT_NEAR(half_torus_distance(f, major, minor, p), 0, 1e-12);
      EXPECT_GE((p - f.centre).dot(f.axis), -1e-12);
      const Vec3 n = (half_torus_point(f, major, minor, x + h, y) - p).cross(half_torus_point(f, major, minor, x, y + h) - p);
      const Vec3 d = p - f.centre, flat = d - d.dot(f.axis) * f.axis;
      EXPECT_GT(n.dot(p - (f.centre + major * flat.normalized())), 0) << x << " " << y;  // away from the tube's core
    }
  // x = 0 is the inner equator, x = 1 the outer one, y = 0 and y = 1 the same place.
  EXPECT_NEAR((half_torus_point(f, major, minor, 0, 0.2) - f.centre).norm(), major - minor, 1e-12);
  EXPECT_NEAR((half_torus_point(f, major, minor, 1, 0.2) - f.centre).norm(), major + minor, 1e-12);
  EXPECT_NEAR((half_torus_point(f, major, minor, 0.3, 0) - half_torus_point(f, major, minor, 0.3, 1)).norm(), 0, 1e-12);
}

TEST(AnimateCharts, PositiveCotangentsKeepGoodWeightsAndRaiseBadOnes) {
  // A kite whose inner edge has opposite angles adding up to more than pi.
  const SurfaceMesh kite = SurfaceMesh::from_triangles({{0, 0, 0}, {1, 0, 0}, {0.5, 0.1, 0}, {0.5, -0.1, 0}}, {{0, 3, 1}, {0, 1, 2}});
  const std::vector<double> cot = positive_cotangents(kite);
  const int h = 3 * 1 + 0, t = kite.twin(h);  // the edge 0-1
  ASSERT_GE(t, 0);
  EXPECT_NEAR(cot[h] + cot[t], kMinChartEdgeWeight, 1e-12);
  const SurfaceMesh disk = bcs_test::polar_mesh(0, 1, 3, 12);
  EXPECT_EQ(positive_cotangents(disk), halfedge_cotangents(disk));  // nothing raised on a good mesh
}
