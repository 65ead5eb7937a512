#include "core/cover/edit_cut_graph.h"

#include <string>

#include "core/common/error.h"
#include "core/cover/branched_cover.h"

namespace bcs {

namespace {

using std::to_string;

int side_halfedge(const SurfaceMesh& mesh, int edge, int face) {
  for (int i = 0; i < 3; ++i)
    if (mesh.edge(SurfaceMesh::halfedge(face, i)) == edge) return SurfaceMesh::halfedge(face, i);
  return -1;
}

void check_face(const SurfaceMesh& mesh, int face) {
  if (face < 0 || face >= mesh.num_faces())
    throw CoverError("face " + to_string(face) + " does not exist (the mesh has " + to_string(mesh.num_faces()) + ")");
}

// Every singular vertex of the face must keep an essential edge.
void check_singularities_kept(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int face) {
  for (int i = 0; i < 3; ++i) {
    const int v = mesh.triangle(face)[i];
    if (k[v] == 0) continue;
    bool touched = false;
    for (int h : mesh.outgoing_halfedges(v)) touched = touched || cut.layer_gap[mesh.edge(h)] != 0;
    if (!touched)
      throw CoverError("this edit would leave singular vertex " + to_string(v) +
                       " without an essential cut-graph edge: no singularity may be removed from the graph");
  }
}

CutGraph apply(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int face, int delta) {
  CutGraph out = cut;
  shift_face_offset(mesh, out, face, delta);
  check_singularities_kept(mesh, out, k, face);
  return out;
}

}  // namespace

void shift_face_offset(const SurfaceMesh& mesh, CutGraph& cut, int face, int delta) {
  const int N = cut.N;
  delta = ((delta % N) + N) % N;
  cut.offset[face] = (cut.offset[face] + delta) % N;
  for (int i = 0; i < 3; ++i) {
    const int h = SurfaceMesh::halfedge(face, i), e = mesh.edge(h);
    // Crossing out of `face` the layer gap grows by delta; in canonical direction by +-delta.
    const int d = mesh.edge_halfedge(e) == h ? delta : N - delta;
    cut.layer_gap[e] = (cut.layer_gap[e] + d) % N;
    if (cut.layer_gap[e] != 0) cut.in_tree[e] = 0;
  }
}

CutGraph replace_edge_by_two(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int edge,
                             int face) {
  check_face(mesh, face);
  if (edge < 0 || edge >= mesh.num_edges()) throw CoverError("edge " + to_string(edge) + " does not exist");
  const int h = side_halfedge(mesh, edge, face);
  if (h < 0) throw CoverError("edge " + to_string(edge) + " is not an edge of face " + to_string(face));
  if (cut.layer_gap[edge] == 0)
    throw CoverError("edge " + to_string(edge) + " is not in the essential cut graph (its gap is 0): nothing to replace");
  return apply(mesh, cut, k, face, -cut.crossing_layer_gap(mesh, h));
}

CutGraph replace_two_by_third(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k, int face,
                              int third_edge) {
  check_face(mesh, face);
  const int t = side_halfedge(mesh, third_edge, face);
  if (t < 0) throw CoverError("edge " + to_string(third_edge) + " is not an edge of face " + to_string(face));
  const int a = SurfaceMesh::next(t), b = SurfaceMesh::prev(t);
  const int ga = cut.crossing_layer_gap(mesh, a), gb = cut.crossing_layer_gap(mesh, b);
  if (ga == 0 || gb == 0)
    throw CoverError("the other two edges of face " + to_string(face) + " are not both in the essential cut graph");
  if (ga != gb)
    throw CoverError("the other two edges of face " + to_string(face) + " carry different gaps (" + to_string(ga) +
                     " and " + to_string(gb) + " out of the face), so moving the face cannot remove both");
  return apply(mesh, cut, k, face, -ga);
}

CutGraph apply_cut_graph_edit(const SurfaceMesh& mesh, const CutGraph& cut, const std::vector<int>& k,
                              const CutGraphEdit& edit) {
  return edit.kind == CutGraphEditKind::replace_edge_by_two ? replace_edge_by_two(mesh, cut, k, edit.edge, edit.face)
                                                            : replace_two_by_third(mesh, cut, k, edit.face, edit.edge);
}

CutGraphEdit cut_graph_edit_at(const SurfaceMesh& mesh, const CutGraph& cut, int face, int edge) {
  check_face(mesh, face);
  const int h = side_halfedge(mesh, edge, face);
  if (h < 0) throw CoverError("edge " + to_string(edge) + " is not an edge of face " + to_string(face));
  if (cut.layer_gap[edge] != 0) return {CutGraphEditKind::replace_edge_by_two, edge, face};
  const bool others = cut.layer_gap[mesh.edge(SurfaceMesh::next(h))] != 0 && cut.layer_gap[mesh.edge(SurfaceMesh::prev(h))] != 0;
  if (others) return {CutGraphEditKind::replace_two_by_third, edge, face};
  throw CoverError("nothing to edit here: click next to an essential cut-graph edge to move it across the face, "
                   "or next to the free edge of a face whose other two edges are essential");
}

CoverTopology topology_of(const CoverReport& report) { return {report.chi_cover, report.components_genus}; }

CutGraph checked_edit(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                      const CutGraph& cut, CutGraphEditKind kind, int edge, int face, const CoverTopology& before) {
  CutGraph out = apply_cut_graph_edit(mesh, cut, k, {kind, edge, face});
  const CoverTopology after = topology_of(verify_cover(mesh, field, build_cover(mesh, out, k)));
  if (!(after == before))
    throw InternalError("a cut-graph edit changed the cover's topology (chi " + to_string(before.chi) + " -> " +
                        to_string(after.chi) + ", " + to_string(before.components_genus.size()) + " -> " +
                        to_string(after.components_genus.size()) + " components): this is a bug");
  return out;
}

}  // namespace bcs
