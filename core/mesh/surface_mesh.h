#pragma once
// A triangle mesh with implicit halfedge connectivity (geometry-central style ids).
//
// Face f has corners 0,1,2 at vertices triangle(f)[0..2]. Halfedge h = 3f + i runs from
// corner i to corner i+1 of face f, so next/prev/face are arithmetic and only `twin` is
// stored. Face normals follow the right-hand rule with the face's vertex order.
// Edges are numbered in order of their smallest halfedge id. A boundary halfedge has
// twin -1. Multi-edges (two distinct edges on the same two vertices) are represented
// without confusion when the mesh is built by explicit gluing (the cover construction).
// Pinch vertices are representable; `vertex_halfedge` then reaches only one of the fans.
#include <array>
#include <vector>

#include "core/mesh/triangle_soup.h"
#include "core/mesh/vec3.h"

namespace bcs {

class SurfaceMesh {
 public:
  SurfaceMesh() = default;

  // Edges are identified by their vertex pairs. Throws MeshError (one line, naming the
  // first offending face/edge) on out-of-range or repeated indices, on an edge with more
  // than two faces, and on two faces traversing an edge in the same direction.
  static SurfaceMesh from_triangles(std::vector<Vec3> positions,
                                    std::vector<std::array<int, 3>> triangles);
  static SurfaceMesh from_soup(const TriangleSoup& soup);

  // Explicit gluing: twin[3f+i] is the halfedge glued to 3f+i (-1 for boundary). Twins must
  // be mutual and run between the same two vertices in opposite directions (else MeshError).
  // `check_gluing = false` skips that check (only the index ranges are checked): for a
  // constructor whose result is verified anyway (the cover: verify_cover checks every twin),
  // so the check is not paid twice on millions of halfedges.
  static SurfaceMesh from_gluing(std::vector<Vec3> positions,
                                 std::vector<std::array<int, 3>> triangles,
                                 std::vector<int> twin, bool check_gluing = true);

  int num_vertices() const { return static_cast<int>(positions_.size()); }
  int num_faces() const { return static_cast<int>(triangles_.size()); }
  int num_halfedges() const { return 3 * num_faces(); }
  int num_edges() const { return static_cast<int>(edge_halfedge_.size()); }
  int euler_characteristic() const { return num_vertices() - num_edges() + num_faces(); }

  static int face_of(int h) { return h / 3; }
  static int corner_of(int h) { return h % 3; }
  static int next(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static int prev(int h) { return h - h % 3 + (h % 3 + 2) % 3; }
  static int halfedge(int f, int corner) { return 3 * f + corner; }

  int twin(int h) const { return twin_[h]; }
  int tail(int h) const { return triangles_[h / 3][h % 3]; }
  int head(int h) const { return triangles_[h / 3][(h % 3 + 1) % 3]; }
  int edge(int h) const { return edge_of_[h]; }
  bool is_boundary_halfedge(int h) const { return twin_[h] < 0; }
  bool is_boundary_edge(int e) const { return twin_[edge_halfedge_[e]] < 0; }
  // The smaller halfedge id of edge e (its "canonical" side).
  int edge_halfedge(int e) const { return edge_halfedge_[e]; }
  // An outgoing halfedge of v (-1 if v is unused). For a boundary vertex it is the one
  // that starts its fan, so rotating with `rotate_ccw` visits the whole fan.
  int vertex_halfedge(int v) const { return vertex_halfedge_[v]; }
  bool is_boundary_vertex(int v) const;

  // Around the tail vertex, counter-clockwise about the normals: the next outgoing halfedge
  // (-1 when the fan ends at the boundary).
  int rotate_ccw(int h) const { int t = twin_[prev(h)]; return t; }
  // Outgoing halfedges of v in counter-clockwise order (one fan; see header comment).
  std::vector<int> outgoing_halfedges(int v) const;

  const std::array<int, 3>& triangle(int f) const { return triangles_[f]; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const Vec3& position(int v) const { return positions_[v]; }
  const std::vector<Vec3>& positions() const { return positions_; }
  std::vector<Vec3>& positions() { return positions_; }  // geometry only; ids never change
  const std::vector<int>& twins() const { return twin_; }

  TriangleSoup to_soup() const;

 private:
  void finish_connectivity();  // edges and vertex halfedges from triangles_ + twin_

  std::vector<Vec3> positions_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> twin_;
  std::vector<int> edge_of_;
  std::vector<int> edge_halfedge_;
  std::vector<int> vertex_halfedge_;
};

}  // namespace bcs
