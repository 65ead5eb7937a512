#include "core/animate/region_patch.h"

#include <string>

#include "core/common/error.h"
#include "core/common/plural.h"
#include "core/mesh/topology.h"

namespace bcs {

RegionPatch region_patch(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<int>& faces) {
  const SurfaceMesh& m = cover.mesh;
  RegionPatch p;
  p.face = faces;
  p.local.assign(m.num_vertices(), -1);
  std::vector<int> patch_face(m.num_faces(), -1);
  std::vector<std::array<int, 3>> triangles(faces.size());
  for (size_t j = 0; j < faces.size(); ++j) {
    const int f = faces[j];
    if (f < 0 || f >= m.num_faces() || patch_face[f] >= 0)
      throw InternalError("region_patch: face " + std::to_string(f) + " out of range or repeated");
    patch_face[f] = static_cast<int>(j);
    for (int c = 0; c < 3; ++c) {
      const int v = m.triangle(f)[c];
      if (p.local[v] < 0) {
        p.local[v] = static_cast<int>(p.vertex.size());
        p.vertex.push_back(v);
      }
      triangles[j][c] = p.local[v];
    }
  }
  std::vector<int> twin(3 * faces.size(), -1);
  for (size_t j = 0; j < faces.size(); ++j)
    for (int c = 0; c < 3; ++c) {
      const int t = m.twin(3 * faces[j] + c);
      if (t >= 0 && patch_face[SurfaceMesh::face_of(t)] >= 0)
        twin[3 * j + c] = 3 * patch_face[SurfaceMesh::face_of(t)] + SurfaceMesh::corner_of(t);
    }
  std::vector<Vec3> positions(p.vertex.size());
  for (size_t i = 0; i < p.vertex.size(); ++i) positions[i] = base.position(cover.base_vertex[p.vertex[i]]);
  // The cover's gluing is verified, and a subset of it is a valid gluing.
  p.mesh = SurfaceMesh::from_gluing(std::move(positions), std::move(triangles), std::move(twin), false);
  return p;
}

std::string region_shape_problem(const SurfaceMesh& patch, int chi, int loops) {
  if (patch.num_faces() == 0) return "it has no face";
  const std::vector<ComponentTopology> parts = component_topology(patch);
  if (parts.size() != 1) return "it falls into " + std::to_string(parts.size()) + " pieces";
  // A vertex with two boundary halfedges leaving it is where two fans touch.
  std::vector<int> leaving(patch.num_vertices(), 0);
  for (int h = 0; h < patch.num_halfedges(); ++h)
    if (patch.is_boundary_halfedge(h) && ++leaving[patch.tail(h)] > 1)
      return "it is pinched at a vertex (two of its corners touch there)";
  if (parts[0].boundary_loops != loops)
    return "it has " + count_noun(parts[0].boundary_loops, "boundary loop", "boundary loops") + ", not " +
           std::to_string(loops);
  if (parts[0].chi != chi)
    return "its Euler characteristic is " + std::to_string(parts[0].chi) + ", not " + std::to_string(chi);
  return "";
}

std::string boundary_face_problem(const SurfaceMesh& patch) {
  std::vector<int> loop_of(patch.num_vertices(), -1);
  const std::vector<std::vector<int>> loops = boundary_loops(patch);
  for (size_t i = 0; i < loops.size(); ++i)
    for (int h : loops[i]) loop_of[patch.tail(h)] = static_cast<int>(i);
  for (int f = 0; f < patch.num_faces(); ++f) {
    const auto& t = patch.triangle(f);
    if (loop_of[t[0]] >= 0 && loop_of[t[0]] == loop_of[t[1]] && loop_of[t[1]] == loop_of[t[2]])
      return "a face has its three corners on one of its boundaries";
  }
  return "";
}

std::vector<int> faces_within(const SurfaceMesh& mesh, const std::vector<char>& inside) {
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangle(f);
    if (inside[t[0]] && inside[t[1]] && inside[t[2]]) faces.push_back(f);
  }
  return faces;
}

std::vector<int> without_ears(const SurfaceMesh& mesh, std::vector<int> faces) {
  std::vector<char> in(mesh.num_faces(), 0);
  for (int f : faces) in[f] = 1;
  const auto open_edges = [&](int f) {
    int n = 0;
    for (int c = 0; c < 3; ++c) {
      const int t = mesh.twin(3 * f + c);
      n += t < 0 || !in[SurfaceMesh::face_of(t)];
    }
    return n;
  };
  for (bool removed = true; removed;) {
    removed = false;
    std::vector<int> kept;
    for (int f : faces)
      if (open_edges(f) >= 2) {
        in[f] = 0;
        removed = true;
      } else {
        kept.push_back(f);
      }
    faces.swap(kept);
  }
  return faces;
}

}  // namespace bcs
