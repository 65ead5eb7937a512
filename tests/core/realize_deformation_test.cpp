#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/error.h"
#include "core/cover/cut_graph.h"
#include "core/mesh/geometry.h"
#include "core/realize/deformation.h"
#include "core/realize/edge_distances.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/layer_transform.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

// A 3-fold cover of a torus with a +- pair, connected by Laplacian smoothing: the rest pose.
struct Fixture {
  Scene scene = bcs_test::realize_scene("torus", 2000, 3, {{10, 1}, {300, -1}});
  const CoverStage& c = scene.cover();
  double rho = bounds_of(c.safe.mesh.positions()).radius;
  std::vector<Vec3> rest = laplacian_realization(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, {}), 0.3).positions;
  std::vector<std::vector<int>> handles = default_deformation_handles(c.cover, c.safe.mesh);
  // Per handle: the edge-path distance of every cover vertex to it (base lengths).
  std::vector<double> distance_to(int h) const {
    const auto& t = c.cover.mesh.triangle(handles[h][0]);
    return edge_distances(c.cover.mesh, cover_halfedge_lengths(c.cover, c.safe.mesh), {t[0], t[1], t[2]});
  }
};

}  // namespace

TEST(RealizeDeformation, DefaultHandlesAreOneSeedTrianglePerLayerFarFromSingularities) {
  const Fixture x;
  ASSERT_EQ(x.handles.size(), 3u);
  std::vector<int> k(x.c.safe.mesh.num_vertices(), 0);
  for (const Ramification& r : x.c.cover.ramification) k[r.base_vertex] = r.k;
  const std::vector<int> dist = dual_distance_to_singularities(x.c.safe.mesh, k);
  const int f = x.c.cover.base_face(x.handles[0][0]);
  EXPECT_EQ(dist[f], *std::max_element(dist.begin(), dist.end()));
  for (int l = 0; l < 3; ++l) EXPECT_EQ(x.handles[l], std::vector<int>{x.c.cover.cover_face(l, f)});
}

TEST(RealizeDeformation, IdentityMotionsChangeNothing) {
  const Fixture x;
  const Deformation d(x.c.cover, x.c.safe.mesh, x.rest, x.handles);
  const std::vector<Vec3> p = d.deform(std::vector<HandleMotion>(3));
  for (size_t v = 0; v < p.size(); ++v) ASSERT_LT((p[v] - x.rest[v]).norm(), 1e-9 * x.rho) << v;
  // Every handle moved alike: the whole cover translates rigidly (constants are harmonic).
  std::vector<HandleMotion> same(3);
  for (HandleMotion& m : same) m.translate = {0.2, -0.1, 0.7};
  const std::vector<Vec3> q = d.deform(same);
  for (size_t v = 0; v < q.size(); ++v) ASSERT_LT((q[v] - x.rest[v] - Vec3(0.2, -0.1, 0.7)).norm(), 1e-9 * x.rho) << v;
}

TEST(RealizeDeformation, MovedHandleCarriesItsRegionAndLeavesFarRegionsNearlyFixed) {
  const Fixture x;
  Deformation d(x.c.cover, x.c.safe.mesh, x.rest, x.handles, Factorise::in_steps);
  while (!d.prepare(1.0)) {
  }
  const Vec3 t(0.5 * x.rho, 0, 0);
  std::vector<HandleMotion> m(3);
  m[1].translate = {t.x(), t.y(), t.z()};
  const std::vector<Vec3> p = d.deform(m);
  const std::vector<double> near = x.distance_to(1), far0 = x.distance_to(0), far2 = x.distance_to(2);
  double region_min = 1e9, far_max = 0;
  for (size_t v = 0; v < p.size(); ++v) {
    const double moved = (p[v] - x.rest[v]).norm() / t.norm();
    if (near[v] == 0) EXPECT_LT((p[v] - x.rest[v] - t).norm(), 1e-12) << v;  // held: exactly the motion
    if (near[v] < 0.5 * x.rho) region_min = std::min(region_min, (p[v] - x.rest[v]).dot(t) / t.squaredNorm());
    if (far0[v] < 0.5 * x.rho || far2[v] < 0.5 * x.rho) far_max = std::max(far_max, moved);
  }
  // Measured 0.92 and 0.043 (follow 4): the bounds leave room for other meshes' numbers.
  EXPECT_GT(region_min, 0.85);  // within half a radius of the handle: moves by most of t
  EXPECT_LT(far_max, 0.08);     // within half a radius of the other handles: nearly fixed
}

TEST(RealizeDeformation, TurnedHandleTurnsItsNeighbourhood) {
  const Fixture x;
  const Deformation d(x.c.cover, x.c.safe.mesh, x.rest, x.handles);
  std::vector<HandleMotion> m(3);
  m[1].rotate_deg = {0, 0, 60};
  const std::vector<Vec3> p = d.deform(m);
  const Eigen::Matrix3d R = layer_rotation(LayerTransform{{0, 0, 0}, {0, 0, 60}, 1});
  SurfaceMesh before = x.c.cover.mesh, after = x.c.cover.mesh;
  before.positions() = x.rest;
  after.positions() = p;
  const std::vector<double> near = x.distance_to(1);
  double worst = 0, sum = 0;
  int faces = 0;
  for (int f = 0; f < before.num_faces(); ++f) {
    const auto& t = before.triangle(f);
    if (std::min({near[t[0]], near[t[1]], near[t[2]]}) >= 0.2 * x.rho) continue;
    const double angle = std::acos(std::clamp((R * face_normal(before, f)).dot(face_normal(after, f)), -1.0, 1.0));
    worst = std::max(worst, angle);
    sum += angle;
    ++faces;
  }
  const double deg = 180 / std::numbers::pi;
  EXPECT_GT(faces, 20);
  EXPECT_LT(sum / faces * deg, 10.0);  // measured 5.4 degrees mean, 13 at worst (follow 4)
  EXPECT_LT(worst * deg, 25.0);
  // The handle itself turned rigidly about its centroid.
  for (int v : x.c.cover.mesh.triangle(x.handles[1][0]))
    EXPECT_LT((p[v] - (d.centroid(1) + R * (x.rest[v] - d.centroid(1)))).norm(), 1e-12);
}

TEST(RealizeDeformation, BadHandlesAreRefused) {
  const Fixture x;
  const BranchedCover& cover = x.c.cover;
  const SurfaceMesh& base = x.c.safe.mesh;
  EXPECT_THROW(Deformation(cover, base, x.rest, {}), CoverError);
  EXPECT_THROW(Deformation(cover, base, x.rest, {{}}), CoverError);
  EXPECT_THROW(Deformation(cover, base, x.rest, {{cover.mesh.num_faces()}}), CoverError);
  EXPECT_THROW(Deformation(cover, base, x.rest, {{-1}}), CoverError);
  // Two handles on neighbouring triangles share vertices.
  const int f = x.handles[0][0], g = SurfaceMesh::face_of(cover.mesh.twin(3 * f));
  EXPECT_THROW(Deformation(cover, base, x.rest, {{f}, {g}}), CoverError);
  EXPECT_THROW(Deformation(cover, base, x.rest, x.handles, Factorise::now, -1), CoverError);
  const Deformation d(cover, base, x.rest, x.handles);
  EXPECT_THROW(d.deform(std::vector<HandleMotion>(2)), CoverError);
  // A cover of three separate tori with a handle on one only.
  const Scene apart = bcs_test::realize_scene("torus", 600, 3, {});
  const CoverStage& a = apart.cover();
  EXPECT_THROW(Deformation(a.cover, a.safe.mesh, a.cover.mesh.positions(), {{0}}), CoverError);
  EXPECT_NO_THROW(Deformation(a.cover, a.safe.mesh, a.cover.mesh.positions(), default_deformation_handles(a.cover, a.safe.mesh)));
}
