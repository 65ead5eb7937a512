#pragma once
// Discrete Levi-Civita transport across interior edges: a tangent vector keeps its angle to
// the shared edge. For edge e with canonical halfedge h = edge_halfedge(e) (face f = face(h),
// g = face(twin(h))), a vector at angle a in f arrives in g at angle a + transport[e]
// (angles in each face's own frame, see face_frames.h). Crossing the other way subtracts it.
// Boundary edges get 0 (no crossing). Units: radians, in (-2pi, 2pi).
#include <vector>

#include "core/field/face_frames.h"

namespace bcs {

std::vector<double> edge_transport(const SurfaceMesh& mesh, const FaceFrames& frames);

// Transport for crossing halfedge h (from face(h) into face(twin(h))).
inline double crossing_transport(const SurfaceMesh& mesh, const std::vector<double>& transport, int h) {
  const int e = mesh.edge(h);
  return mesh.edge_halfedge(e) == h ? transport[e] : -transport[e];
}

}  // namespace bcs
