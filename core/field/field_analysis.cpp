#include "core/field/field_analysis.h"

#include "core/field/holonomy.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"

namespace bcs {

FieldAnalysis analyze_field(const SurfaceMesh& mesh, const RosyField& field, const std::vector<DualLoop>& generators) {
  const FaceFrames frames = face_frames(mesh);
  return analyze_field(mesh, edge_transport(mesh, frames), angle_defects(mesh), field, generators);
}

FieldAnalysis analyze_field(const SurfaceMesh& mesh, const std::vector<double>& transport,
                            const std::vector<double>& defects, const RosyField& field,
                            const std::vector<DualLoop>& generators) {
  FieldAnalysis a;
  a.N = field.N;
  a.matching = principal_matching(mesh, transport, field);
  a.k = vertex_index_k(mesh, a.matching, defects);
  a.singularities = singularities(a.k);
  for (int x : a.k) a.sum_k += x;
  a.poincare_hopf = a.sum_k == static_cast<long long>(field.N) * mesh.euler_characteristic();
  a.holonomy = generator_holonomies(mesh, a.matching, generators);
  a.max_rotation_over_bound = max_rotation_over_bound(a.matching);
  a.representable = is_representable(a.matching);
  for (double r : a.matching.rotation) a.energy += r * r;
  return a;
}

}  // namespace bcs
