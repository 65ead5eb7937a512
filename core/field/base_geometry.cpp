#include "core/field/base_geometry.h"

#include <numbers>

#include "core/field/transport.h"
#include "core/mesh/geometry.h"

namespace bcs {

std::shared_ptr<const BaseGeometry> measure_base_geometry(const SurfaceMesh& mesh) {
  auto g = std::make_shared<BaseGeometry>();
  g->frames = face_frames(mesh);
  g->transport = edge_transport(mesh, g->frames);
  g->corner_angle.resize(mesh.num_halfedges());
  for (int h = 0; h < mesh.num_halfedges(); ++h) g->corner_angle[h] = corner_angle(mesh, h);
  // angle_defects' own loop, on the stored angles.
  g->defects.assign(mesh.num_vertices(), 0.0);
  for (int h = 0; h < mesh.num_halfedges(); ++h) g->defects[mesh.tail(h)] += g->corner_angle[h];
  for (int v = 0; v < mesh.num_vertices(); ++v)
    g->defects[v] = (mesh.is_boundary_vertex(v) ? std::numbers::pi : 2 * std::numbers::pi) - g->defects[v];
  return g;
}

}  // namespace bcs
