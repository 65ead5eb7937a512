#pragma once
// Shared by the realization tests: verified covers of small scenes, and the cover check
// (check_cover) on the cover's connectivity with other positions (a realization).
#include <functional>
#include <numeric>
#include <string>

#include "core/common/error.h"
#include "core/cover/verify_cover.h"
#include "core/realize/realized_field.h"
#include "core/scene/scene.h"
#include "tests/core/error_message.h"

namespace bcs_test {

// The CoverError message `f` throws ("" when it throws none).
inline std::string cover_error_of(const std::function<void()>& f) { return message_of<bcs::CoverError>(f); }

// A scene on a primitive with the given N and index-numerator singularities (vertex ids of
// the input mesh); its cover is verified by construction (the scene throws otherwise).
inline bcs::Scene realize_scene(const std::string& primitive, int faces, int N,
                                const bcs::SingularitySet& singularities) {
  bcs::SceneParams p;
  p.mesh = {bcs::MeshSourceKind::primitive, primitive, faces, nullptr};
  p.N = N;
  p.singularities = singularities;
  return bcs::Scene(p);
}

// check_cover on the cover's connectivity with `positions` instead of its own.
inline bcs::CoverReport check_realized(const bcs::VerifiedCover& c, const std::vector<bcs::Vec3>& positions) {
  bcs::SurfaceMesh realized = c.cover.mesh;
  realized.positions() = positions;
  const std::vector<int> base_face = bcs::cover_face_base_faces(c.cover), direction = bcs::cover_face_directions(c.cover);
  return bcs::check_cover(c.safe.mesh, c.safe.field, realized, base_face, direction, c.cover.base_vertex);
}

// The whole check on a realization: the structural half (geometry free: sizes, gluing,
// manifold, chi, genus, Riemann-Hurwitz) as on the cover, and the lifted indices measured on
// the realized geometry with the field pushed forward (core/cover/lifted_field.h); then the
// same indices again through realized_lifted_indices, against the formula computed here.
inline void expect_cover_topology(const bcs::VerifiedCover& c, const std::vector<bcs::Vec3>& positions) {
  const bcs::CoverReport r = check_realized(c, positions);
  EXPECT_TRUE(r.closed && r.orientable && r.manifold && r.covering_map && r.riemann_hurwitz_holds);
  EXPECT_TRUE(r.lifted_indices);
  EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_EQ(r.chi_cover, c.report.chi_cover);
  EXPECT_EQ(r.components, c.report.components);
  EXPECT_EQ(r.components_genus, c.report.components_genus);
  bcs::SurfaceMesh realized = c.cover.mesh;
  realized.positions() = positions;
  const std::vector<int> index = bcs::realized_lifted_indices(c.cover, c.safe.mesh, c.safe.field, realized);
  std::vector<int> k(c.safe.mesh.num_vertices(), 0);
  for (const bcs::Ramification& ram : c.cover.ramification) k[ram.base_vertex] = ram.k;
  int wrong = 0;
  for (int v = 0; v < realized.num_vertices(); ++v) {
    const int kv = k[c.cover.base_vertex[v]], N = c.cover.N;
    wrong += index[v] != (kv - N) / std::gcd(kv, N) + 1;
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace bcs_test
