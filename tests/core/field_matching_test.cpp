#include <gtest/gtest.h>

#include "tests/core/cover_test_support.h"

#include <numbers>
#include <random>

#include "core/field/face_frames.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

RosyField random_field(int nf, int N, unsigned seed) { return bcs_test::random_rosy_field(nf, N, seed); }

}  // namespace

TEST(FieldMatching, TransportKeepsTheAngleToTheEdge) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), g = SurfaceMesh::face_of(m.twin(h)), f = SurfaceMesh::face_of(h);
    const Vec3 ev = halfedge_vector(m, h).normalized();
    const double a = 0.7;
    const Vec3 u = tangent_vector(fr, f, a), w = tangent_vector(fr, g, a + t[e]);
    EXPECT_NEAR(u.dot(ev), w.dot(ev), 1e-12);
  }
}

TEST(FieldMatching, PoincareHopfForRandomFields) {
  for (const auto& soup : {make_icosphere(320), make_torus(600)}) {
    const SurfaceMesh m = SurfaceMesh::from_soup(soup);
    const FaceFrames fr = face_frames(m);
    const auto t = edge_transport(m, fr);
    const auto K = angle_defects(m);
    for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100, 1000}) {
      const RosyField field = random_field(m.num_faces(), N, 7 + N);
      const EdgeMatching mt = principal_matching(m, t, field);
      const auto k = vertex_index_k(m, mt, K);  // throws if Poincare-Hopf fails
      long long sum = 0;
      for (int x : k) sum += x;
      EXPECT_EQ(sum, static_cast<long long>(N) * m.euler_characteristic()) << soup.name << " N=" << N;
      for (int e = 0; e < m.num_edges(); ++e) {
        ASSERT_LE(std::abs(mt.rotation[e]), std::numbers::pi / N + 1e-12);
        ASSERT_EQ(mt.gap[e], ((-mt.turns[e]) % N + N) % N);
      }
    }
  }
}

TEST(FieldMatching, ReverseCrossingIsExactlyOpposite) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(400));
  const FaceFrames fr = face_frames(m);
  const EdgeMatching mt = principal_matching(m, edge_transport(m, fr), random_field(m.num_faces(), 4, 3));
  for (int h = 0; h < m.num_halfedges(); ++h) {
    EXPECT_EQ((mt.crossing_gap(m, h) + mt.crossing_gap(m, m.twin(h))) % 4, 0);
    EXPECT_EQ(mt.crossing_rotation(m, h), -mt.crossing_rotation(m, m.twin(h)));
  }
}

TEST(FieldMatching, IndexStringIsReduced) {
  EXPECT_EQ(index_string(2, 4), "1/2");
  EXPECT_EQ(index_string(-1, 2), "-1/2");
  EXPECT_EQ(index_string(8, 4), "2");
  EXPECT_EQ(index_string(0, 4), "0");
}
