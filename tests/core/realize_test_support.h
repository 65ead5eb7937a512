#pragma once
// Shared by the realization tests: verified covers of small scenes, and a cover mesh with
// other positions (a realization) for the existing verification.
#include <string>

#include "core/cover/verify_cover.h"
#include "core/scene/scene.h"

namespace bcs_test {

// A scene on a primitive with the given N and index-numerator singularities (vertex ids of
// the mesh as read); its cover is verified by construction (the scene throws otherwise).
inline bcs::Scene realize_scene(const std::string& primitive, int faces, int N,
                                const bcs::SingularitySet& singularities) {
  bcs::SceneParams p;
  p.mesh = {"primitive", primitive, faces, nullptr};
  p.N = N;
  p.singularities = singularities;
  return bcs::Scene(p);
}

// The existing check, run on the cover's connectivity with `positions` instead of its own.
inline bcs::CoverReport check_realized(const bcs::CoverStage& c, const std::vector<bcs::Vec3>& positions) {
  bcs::SurfaceMesh realized = c.cover.mesh;
  realized.positions() = positions;
  const std::vector<int> base_face = bcs::cover_face_base_faces(c.cover), direction = bcs::cover_face_directions(c.cover);
  return bcs::check_cover(c.safe.mesh, c.safe.field, realized, base_face, direction, c.cover.base_vertex);
}

}  // namespace bcs_test
