#include "core/animate/handle_loops.h"

#include "core/animate/region_patch.h"
#include "core/mesh/homology.h"
#include "core/mesh/topology.h"

namespace bcs {

namespace {

// Per patch face: the ramification point whose clearance disk holds it, -1 elsewhere. The
// disks grow together one ring at a time up to kLoopClearanceRings (a disk of r rings: the
// faces whose three corners are within r rings of the point); a point's disk stops growing
// when the next ring would meet another's or not be a disk, so each stays a disk (what
// homology_generators needs to keep loops out) and starts as the point's fan (the safe base
// joins no two singular vertices by an edge, so the fans are apart).
std::vector<int> clearance_regions(const BranchedCover& cover, const SurfaceMesh& base, const RegionPatch& patch,
                                   const std::vector<char>& ramified) {
  const SurfaceMesh& m = patch.mesh;
  std::vector<int> label(m.num_faces(), -1);
  struct Disk {
    int point;
    std::vector<int> frontier, faces;
    std::vector<char> within;  // per patch vertex: within the rings grown so far
    bool growing = true;
  };
  std::vector<Disk> disks;
  for (int p = 0; p < m.num_vertices(); ++p)
    if (ramified[patch.vertex[p]]) {
      Disk d{p, {p}, {}, std::vector<char>(m.num_vertices(), 0)};
      d.within[p] = 1;
      disks.push_back(std::move(d));
    }
  for (int r = 1; r <= kLoopClearanceRings; ++r)
    for (Disk& d : disks) {
      if (!d.growing) continue;
      std::vector<int> next;
      std::vector<char> within = d.within;
      for (int v : d.frontier)
        for (int h : m.outgoing_halfedges(v))
          if (!within[m.head(h)]) within[m.head(h)] = 1, next.push_back(m.head(h));
      std::vector<int> faces;
      bool free = true;
      for (int f = 0; f < m.num_faces() && free; ++f) {
        const auto& t = m.triangle(f);
        if (!within[t[0]] || !within[t[1]] || !within[t[2]]) continue;
        free = label[f] < 0 || label[f] == d.point;
        faces.push_back(f);
      }
      std::vector<int> on_cover;
      for (int f : faces) on_cover.push_back(patch.face[f]);
      if (!free || region_shape_problem(region_patch(cover, base, on_cover).mesh, 1, 1) != "") {
        d.growing = false;
        continue;
      }
      for (int f : faces) label[f] = d.point;
      d.faces = std::move(faces);
      d.within = std::move(within);
      d.frontier = std::move(next);
    }
  return label;
}

}  // namespace

std::vector<std::vector<int>> cover_handle_loops(const BranchedCover& cover, const SurfaceMesh& base) {
  int count = 0;
  const std::vector<int> component = face_components(cover.mesh, &count);
  std::vector<std::vector<int>> faces(count);
  for (int f = 0; f < cover.mesh.num_faces(); ++f) faces[component[f]].push_back(f);
  // Loops keep clear of the ramification points: a band round a loop through or near one
  // would squeeze its cone angle 2 pi e into the flat chart's 2 pi (a sliver may turn over).
  std::vector<char> ramified(cover.mesh.num_vertices(), 0);
  for (const Ramification& r : cover.ramification)
    if (r.e > 1)
      for (int v : r.cover_vertices) ramified[v] = 1;
  std::vector<std::vector<int>> loops;
  for (const std::vector<int>& part : faces) {
    const RegionPatch patch = region_patch(cover, base, part);
    for (const std::vector<int>& loop : homology_generators(patch.mesh, -1, 0, clearance_regions(cover, base, patch, ramified)).primal_loops) {
      std::vector<int> on_cover;
      for (int h : loop) on_cover.push_back(3 * patch.face[SurfaceMesh::face_of(h)] + SurfaceMesh::corner_of(h));
      loops.push_back(std::move(on_cover));
    }
  }
  return loops;
}

std::vector<int> loop_vertices(const SurfaceMesh& mesh, const std::vector<int>& loop) {
  std::vector<int> out;
  out.reserve(loop.size());
  for (int h : loop) out.push_back(mesh.tail(h));
  return out;
}

}  // namespace bcs
