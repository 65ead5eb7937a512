// The pieces of the tube realization: Bezier paths with rotation-minimising frames, strokes,
// level slicing, Tutte charts, the exact docking station and the swept tube.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"
#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_chart.h"
#include "core/realize/tube_levels.h"
#include "core/realize/tube_path.h"
#include "core/realize/tube_realization.h"

using namespace bcs;

namespace {

constexpr double kPi = std::numbers::pi;

// A planar grid of (n x n) squares in z = 0, two triangles each.
SurfaceMesh grid(int n) {
  std::vector<Vec3> p;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) p.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n + 0.013 * i, 0});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return SurfaceMesh::from_triangles(p, t);
}

double signed_area_2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

TubeRealization small_preset() {
  const PresetField f = preset_field(realization_preset("torus-3-pair"));
  TubeOptions o;
  o.groups = f.groups;
  return realize_tubes(f.mesh, f.field, f.k, o);
}

}  // namespace

TEST(RealizeTubesParts, RotationMinimisingFramesAlongABezierCurve) {
  const std::vector<Vec3> planar = {{0, 0, 0}, {1, 2, 0}, {3, -1, 0}, {4, 1, 0}};
  const FramedCurve c = framed_bezier(planar, 64, Vec3::UnitZ());
  ASSERT_EQ(c.point.size(), 65u);
  EXPECT_LT((c.point.front() - planar.front()).norm(), 1e-12);
  EXPECT_LT((c.point.back() - planar.back()).norm(), 1e-12);
  for (size_t k = 0; k < c.point.size(); ++k) {
    EXPECT_NEAR(c.tangent[k].norm(), 1, 1e-12);
    EXPECT_NEAR(c.normal[k].dot(c.tangent[k]), 0, 1e-12);
    EXPECT_LT((c.binormal[k] - c.tangent[k].cross(c.normal[k])).norm(), 1e-12);
    EXPECT_NEAR(std::abs(c.normal[k].z()), 1, 1e-9);  // a planar curve's frame never turns about it
    if (k > 0) EXPECT_NEAR(c.length[k] - c.length[k - 1], c.total_length() / 64, 0.02 * c.total_length() / 64);
  }
  // On a space curve the frame turns as little as it can: consecutive normals nearly agree.
  const FramedCurve h = framed_bezier({{0, 0, 0}, {1, 0, 1}, {1, 1, 2}, {0, 1, 3}, {0, 0, 4}}, 200, Vec3::UnitX());
  for (size_t k = 1; k < h.point.size(); ++k) EXPECT_GT(h.normal[k].dot(h.normal[k - 1]), 0.99);
}

TEST(RealizeTubesParts, StrokesBecomeFewSmoothViaPoints) {
  std::vector<Vec3> stroke;
  for (int i = 0; i <= 100; ++i) stroke.push_back(Vec3(i / 100.0, 0.02 * ((i % 2) ? 1 : -1), 0));
  stroke.push_back(stroke.back());  // a repeated sample
  const std::vector<Vec3> via = filter_stroke(stroke, 6);
  ASSERT_EQ(via.size(), 6u);
  EXPECT_LT((via.front() - stroke.front()).norm(), 1e-12);
  EXPECT_LT((via.back() - stroke.back()).norm(), 1e-12);
  for (size_t i = 1; i + 1 < via.size(); ++i) {
    EXPECT_LT(std::abs(via[i].y()), 0.01);  // the zigzag is smoothed out
    EXPECT_NEAR(via[i].x(), i / 5.0, 0.03);  // evenly along the stroke
  }
  EXPECT_TRUE(filter_stroke({Vec3::Zero()}).empty());
  EXPECT_TRUE(filter_stroke({}).empty());
}

TEST(RealizeTubesParts, ScreenStrokesUnprojectOntoThePlaneFacingTheCamera) {
  // Camera at (0, 0, 5) looking down -z, 60 degree perspective, 800 x 600 pixels.
  const double f = 1 / std::tan(kPi / 6), aspect = 800.0 / 600, n = 0.1, far = 100;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f / aspect;
  P(1, 1) = f;
  P(2, 2) = (far + n) / (n - far);
  P(2, 3) = 2 * far * n / (n - far);
  P(3, 2) = -1;
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V(2, 3) = -5;
  const Eigen::Matrix4d PV = P * V;
  const Vec3 world(0.7, -0.4, 1.0);  // on the plane z = 1 through `through`
  const Eigen::Vector4d clip = PV * Eigen::Vector4d(world.x(), world.y(), world.z(), 1);
  const double sx = (clip.x() / clip.w() + 1) * 400, sy = (1 - clip.y() / clip.w()) * 300;
  const std::vector<Vec3> back = unproject_stroke({{sx, sy}, {400, 300}}, 800, 600, PV.inverse(), Vec3(0, 0, 1));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_LT((back[0] - world).norm(), 1e-9);
  EXPECT_LT((back[1] - Vec3(0, 0, 1)).norm(), 1e-9);
}

TEST(RealizeTubesParts, LayerTransformsFromRotations) {
  for (const Vec3 angles : {Vec3(10, -35, 120), Vec3(-170, 20, 5), Vec3(30, 90, 40), Vec3(0, -90, -60)}) {
    LayerTransform t;
    t.rotate_deg = {angles.x(), angles.y(), angles.z()};
    const Eigen::Matrix3d R = layer_rotation(t);
    const LayerTransform back = layer_transform_of(R, Vec3(1, 2, 3), 0.5);
    EXPECT_LT((layer_rotation(back) - R).norm(), 1e-12);
    const Vec3 c(0.1, 0.2, 0.3), p(-1, 4, 2);
    EXPECT_LT((apply_layer_transform(back, c, p) - (c + Vec3(1, 2, 3) + R * (0.5 * (p - c)))).norm(), 1e-12);
  }
}

TEST(RealizeTubesParts, SlicingAlongLevelLinesKeepsEveryFaceInsideItsParent) {
  const SurfaceMesh m = grid(6);
  std::vector<double> value(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) value[v] = m.position(v).x() + 0.3 * m.position(v).y();
  value[0] = std::numeric_limits<double>::quiet_NaN();  // the faces at vertex 0 are left alone
  const std::vector<double> levels = {0.25, 0.5, 0.61, 0.9};
  const LevelSlicing s = slice_at_levels(m, value, levels);
  const SurfaceMesh fine = SurfaceMesh::from_soup(s.soup);  // conforming: a manifold mesh
  EXPECT_EQ(fine.num_vertices(), m.num_vertices() + s.vertices_added);
  for (int v = m.num_vertices(); v < fine.num_vertices(); ++v) {
    const double x = fine.position(v).x() + 0.3 * fine.position(v).y();
    EXPECT_NEAR(x, s.value[v], 1e-12);
    EXPECT_NE(std::find(levels.begin(), levels.end(), s.value[v]), levels.end());
  }
  std::vector<double> area(m.num_faces(), 0);
  for (int f = 0; f < fine.num_faces(); ++f) {
    area[s.parent_face[f]] += face_area(fine, f);
    EXPECT_GT(face_normal(fine, f).z(), 0.999);  // oriented as the parent
    // No sub-face straddles a level: its corners' values lie between two consecutive levels.
    double lo = 1e9, hi = -1e9;
    for (int v : fine.triangle(f)) lo = std::min(lo, s.value[v]), hi = std::max(hi, s.value[v]);
    if (std::isfinite(lo) && std::isfinite(hi))
      for (double l : levels) EXPECT_FALSE(lo < l - 1e-9 && hi > l + 1e-9) << f;
  }
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_NEAR(area[f], face_area(m, f), 1e-14);
}

TEST(RealizeTubesParts, TutteChartsAreBijective) {
  const SurfaceMesh sphere = SurfaceMesh::from_soup(make_icosphere(1280));
  std::vector<int> cap, band;
  for (int f = 0; f < sphere.num_faces(); ++f) {
    const double z = face_centroid(sphere, f).z();
    if (z > 0.3) cap.push_back(f);
    if (z > -0.2 && z < 0.5) band.push_back(f);
  }
  const FacePatch disk = extract_faces(sphere, cap);
  const std::vector<Eigen::Vector2d> chart = disk_chart(disk.mesh);
  for (int f = 0; f < disk.mesh.num_faces(); ++f) {
    const auto& t = disk.mesh.triangle(f);
    EXPECT_GT(signed_area_2d(chart[t[0]], chart[t[1]], chart[t[2]]), 0) << f;
  }
  const std::vector<std::vector<int>> rims = boundary_vertex_loops(disk.mesh);
  double b = 0;  // the rim lies on one ellipse x^2 + (y / b)^2 = 1 (a round cap: b near 1)
  for (int v : rims[0]) b = std::max(b, std::abs(chart[v].y()));
  EXPECT_GT(b, 0.8);
  for (int v : rims[0]) EXPECT_NEAR(std::hypot(chart[v].x(), chart[v].y() / b), 1, 1e-3);

  const FacePatch annulus = extract_faces(sphere, band);
  std::vector<char> outer(annulus.vertex.size());
  for (size_t v = 0; v < outer.size(); ++v) outer[v] = annulus.mesh.position(static_cast<int>(v)).z() < 0.1;
  const AnnulusChart a = annulus_chart(annulus.mesh, outer);
  for (int v : a.outer_loop) EXPECT_EQ(a.s[v], 0);
  for (int v : a.inner_loop) EXPECT_EQ(a.s[v], 1);
  for (int f = 0; f < annulus.mesh.num_faces(); ++f) {
    const auto& t = annulus.mesh.triangle(f);
    Eigen::Vector2d p[3];
    for (int c = 0; c < 3; ++c) {  // unwrapped across the seam from corner 0
      const double th = a.theta[t[0]] + std::remainder(a.theta[t[c]] - a.theta[t[0]], 2 * kPi);
      p[c] = {th, a.s[t[c]]};
    }
    // Faces with all three corners on one rim lie flat on its side of the rectangle.
    const bool on_rim = std::count(t.begin(), t.end(), -1) == 0 && a.s[t[0]] == a.s[t[1]] && a.s[t[1]] == a.s[t[2]] &&
                        (a.s[t[0]] == 0 || a.s[t[0]] == 1);
    if (on_rim)
      EXPECT_GE(signed_area_2d(p[0], p[1], p[2]), 0) << f;
    else
      EXPECT_GT(signed_area_2d(p[0], p[1], p[2]), 0) << f;
  }
}

TEST(RealizeTubesParts, PairStationsAreRoundSpheresWithHolesFacingTheirLayers) {
  const TubeRealization r = small_preset();
  const StationShape& s = r.stations[0];
  ASSERT_TRUE(s.exact);
  std::vector<Vec3> local(r.cover_mesh().num_vertices(), Vec3::Zero());
  for (size_t j = 0; j < s.vertices.size(); ++j) {
    EXPECT_NEAR(s.local[j].norm(), 1, 1e-12);
    local[s.vertices[j]] = s.local[j];
  }
  std::vector<std::array<int, 3>> tri;
  for (int cf : s.faces) {
    const auto& t = r.cover_mesh().triangle(cf);
    tri.push_back(t);
    EXPECT_GT(local[t[0]].dot(local[t[1]].cross(local[t[2]])), 0) << cf;  // outward, never folded
  }
  EXPECT_EQ(count_self_intersections(local, tri), 0);
  for (int l = 0; l < r.N(); ++l) {
    const double lon = std::atan2(s.holes[l].normal.y(), s.holes[l].normal.x());
    EXPECT_NEAR(std::remainder(lon - 2 * kPi * l / r.N(), 2 * kPi), 0, 0.02);  // the rim's mean, near its centre
    EXPECT_LT(std::abs(s.holes[l].normal.z()), 0.35);  // on the equator, give or take the rim's shape
  }
}

TEST(RealizeTubesParts, ATubeIsRoundHalfWayAndMeetsItsRims) {
  const TubeRealization r = small_preset();
  const TubeGeometry& g = r.tubes[0];
  for (int l = 0; l < r.N(); ++l) {
    const TubeEnds ends = tube_ends(g, l, r.realization.positions);
    const FramedCurve c = framed_bezier(tube_control_points(ends, r.layout.tubes[l]), 128, Vec3::UnitZ());
    std::vector<double> radius;
    for (size_t v = 0; v < g.chart.s.size(); ++v)
      if (g.chart.s[v] == 0.5) radius.push_back((r.realization.positions[g.lift[l][v]] - c.point[64]).norm());
    ASSERT_GT(radius.size(), 8u);
    const auto [lo, hi] = std::minmax_element(radius.begin(), radius.end());
    EXPECT_LT(*hi - *lo, 1e-9 * *hi);  // a circle about the path
    // The rims are the layer's and the station's: the layer's rim is its base rim, placed.
    for (int v : g.chart.outer_loop) {
      const int cv = g.lift[l][v];
      EXPECT_EQ(r.realization.positions[cv],
                apply_layer_transform(r.layout.layers[l], r.centre, r.base.verified.safe.mesh.position(r.base.verified.cover.base_vertex[cv])));
    }
  }
}
