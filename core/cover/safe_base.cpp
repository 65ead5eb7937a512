#include "core/cover/safe_base.h"

#include <string>

#include "core/common/error.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/split_edges.h"

namespace bcs {

std::vector<int> singular_edges(const SurfaceMesh& mesh, const std::vector<int>& k) {
  std::vector<int> out;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e);
    if (k[mesh.tail(h)] != 0 && k[mesh.head(h)] != 0) out.push_back(e);
  }
  return out;
}

SafeBase carry_field_to_split(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                              const EdgeSplitResult& split, const std::string& refinement) {
  SafeBase out;
  const FaceFrames coarse_frames = face_frames(mesh);
  out.mesh = SurfaceMesh::from_soup(split.soup);
  const FaceFrames fine_frames = face_frames(out.mesh);
  std::vector<Vec3> vectors(out.mesh.num_faces());
  for (int f = 0; f < out.mesh.num_faces(); ++f)
    vectors[f] = tangent_vector(coarse_frames, split.parent_face[f], field.angle[split.parent_face[f]]);
  out.field = rosy_from_vectors(fine_frames, field.N, vectors);
  out.parent_face = split.parent_face;
  out.faces_added = split.faces_added;
  out.vertices_added = split.vertices_added;
  const EdgeMatching m = principal_matching(out.mesh, edge_transport(out.mesh, fine_frames), out.field);
  out.k = vertex_index_k(out.mesh, m, angle_defects(out.mesh));
  for (int v = 0; v < out.mesh.num_vertices(); ++v) {
    const int want = v < mesh.num_vertices() ? k[v] : 0;
    if (out.k[v] != want)
      throw CoverError(refinement + " changed the index of vertex " + std::to_string(v) + " from " +
                       index_string(want, field.N) + " to " + index_string(out.k[v], field.N) +
                       ": an edge rotation sits on the pi/N tie; re-solve the field so it turns less per edge");
  }
  return out;
}

SafeBase split_singular_edges(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k) {
  SafeBase out;
  const std::vector<int> edges = singular_edges(mesh, k);
  if (edges.empty()) {
    out.mesh = mesh;
    out.field = field;
    out.k = k;
    out.parent_face.resize(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) out.parent_face[f] = f;
    return out;
  }
  out = carry_field_to_split(mesh, field, k, split_edges(mesh, edges), "splitting the edges between singularities");
  out.edges_split = static_cast<int>(edges.size());
  return out;
}

}  // namespace bcs
