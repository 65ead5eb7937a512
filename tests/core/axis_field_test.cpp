#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/field/axis_field.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"

using namespace bcs;

TEST(AxisField, ParallelsAndMeridiansOfTheSphere) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  const FaceFrames fr = face_frames(m);
  const RosyField par = axis_field(m, fr, AxisFieldKind::parallels, 1);
  const RosyField mer = axis_field(m, fr, AxisFieldKind::meridians, 1);
  const Vec3 z(0, 0, 1);
  int checked = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vec3 c = face_centroid(m, f);
    if (std::abs(c.normalized().z()) > 0.9) continue;  // near the poles the field turns fast
    const Vec3 p = tangent_vector(fr, f, par.angle[f]), q = tangent_vector(fr, f, mer.angle[f]);
    const Vec3 east = z.cross(c).normalized();
    EXPECT_GT(p.dot(east), 0.99) << "face " << f;               // along the parallel, eastwards
    EXPECT_NEAR(q.dot(east), 0.0, 0.05) << "face " << f;        // meridians cross parallels
    EXPECT_GT(q.dot(z), 0.0) << "face " << f;                   // northwards
    ++checked;
  }
  EXPECT_GT(checked, m.num_faces() / 2);
}

TEST(AxisField, TwoPoleSingularitiesOfIndexOne) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const auto K = angle_defects(m);
  for (AxisFieldKind kind : {AxisFieldKind::parallels, AxisFieldKind::meridians})
    for (int N : {1, 4}) {
      const RosyField field = axis_field(m, fr, kind, N);
      const auto sing = singularities(vertex_index_k(m, principal_matching(m, t, field), K));
      // Index +1 at each pole: one vertex for N = 1; for larger N the field turns by more
      // than pi/N across edges next to the pole, so principal matching may spread it over a
      // few vertices of the polar cap (same total), never elsewhere.
      int north = 0, south = 0;
      for (const auto& s : sing) {
        const double z = m.position(s.vertex).normalized().z();
        ASSERT_GT(std::abs(z), 0.9) << "a singularity away from the poles, N=" << N;
        (z > 0 ? north : south) += s.k;
      }
      EXPECT_EQ(north, N);
      EXPECT_EQ(south, N);
      if (N == 1) EXPECT_EQ(sing.size(), 2u);
    }
}

TEST(AxisField, RefusesBadInput) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(80));
  const FaceFrames fr = face_frames(m);
  EXPECT_THROW(axis_field(m, fr, AxisFieldKind::parallels, 0), FieldError);
  EXPECT_THROW(axis_field(m, fr, AxisFieldKind::parallels, 1, Vec3(0, 0, 0)), FieldError);
}
