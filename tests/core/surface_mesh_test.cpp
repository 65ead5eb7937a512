#include <gtest/gtest.h>

#include <numbers>

#include "core/common/error.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"
#include "core/mesh/surface_mesh.h"

using namespace bcs;

namespace {
double total_defect(const SurfaceMesh& m) {
  double s = 0;
  for (double k : angle_defects(m)) s += k;
  return s;
}
}  // namespace

TEST(SurfaceMesh, TorusIsClosedWithChiZero) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(2000));
  EXPECT_EQ(m.euler_characteristic(), 0);
  for (int h = 0; h < m.num_halfedges(); ++h) ASSERT_GE(m.twin(h), 0);
  EXPECT_NEAR(total_defect(m), 0.0, 1e-9);
}

TEST(SurfaceMesh, IcosphereGaussBonnet) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  EXPECT_EQ(m.num_faces(), 1280);
  EXPECT_EQ(m.euler_characteristic(), 2);
  EXPECT_NEAR(total_defect(m), 4 * std::numbers::pi, 1e-9);
  // Outward orientation: the normal of each face points away from the centre.
  for (int f = 0; f < m.num_faces(); ++f) ASSERT_GT(face_normal(m, f).dot(face_centroid(m, f)), 0);
}

TEST(SurfaceMesh, OneRingIsCounterClockwiseAndComplete) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(80));
  for (int v = 0; v < m.num_vertices(); ++v) {
    const auto ring = m.outgoing_halfedges(v);
    ASSERT_GE(ring.size(), 5u);
    const Vec3 n = m.position(v).normalized();
    for (size_t i = 0; i < ring.size(); ++i) {
      const Vec3 a = halfedge_vector(m, ring[i]);
      const Vec3 b = halfedge_vector(m, ring[(i + 1) % ring.size()]);
      EXPECT_GT(a.cross(b).dot(n), 0) << "ring of vertex " << v << " is not counter-clockwise";
    }
  }
}

TEST(SurfaceMesh, RejectsNonManifoldEdge) {
  std::vector<Vec3> p(5, Vec3::Zero());
  for (int i = 0; i < 5; ++i) p[i] = Vec3(i, i * i, 0.5 * i);
  try {
    SurfaceMesh::from_triangles(p, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    FAIL() << "expected MeshError";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold edge"), std::string::npos) << e.what();
  }
}

TEST(SurfaceMesh, RejectsInconsistentOrientation) {
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_THROW(SurfaceMesh::from_triangles(p, {{0, 1, 2}, {0, 1, 3}}), MeshError);
  EXPECT_THROW(SurfaceMesh::from_triangles(p, {{0, 1, 7}}), MeshError);
  EXPECT_THROW(SurfaceMesh::from_triangles(p, {{0, 1, 1}}), MeshError);
}

TEST(SurfaceMesh, GluingRepresentsMultiEdges) {
  // Two triangles glued along all three edges: a sphere with 3 vertices, 3 edges, 2 faces.
  // Every edge is a distinct edge; no vertex-pair lookup could build this.
  std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const SurfaceMesh m = SurfaceMesh::from_gluing(p, {{0, 1, 2}, {0, 2, 1}}, {5, 4, 3, 2, 1, 0});
  EXPECT_EQ(m.num_edges(), 3);
  EXPECT_EQ(m.euler_characteristic(), 2);
  // A gluing that pairs halfedges between different vertices is refused.
  EXPECT_THROW(SurfaceMesh::from_gluing(p, {{0, 1, 2}, {0, 2, 1}}, {4, 5, 3, 2, 1, 0}), MeshError);
}
