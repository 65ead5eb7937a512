#include "core/realize/tube_regions.h"

#include <algorithm>

#include "core/mesh/geometry.h"
#include "core/realize/tube_chart.h"

namespace bcs {

std::vector<int> component_core(const SurfaceMesh& mesh, const TubeComponent& c) {
  std::vector<int> out = c.singular;
  for (int e : c.edges) {
    const int h = mesh.edge_halfedge(e);
    out.push_back(mesh.tail(h));
    out.push_back(mesh.head(h));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void regions_by_distance(const SurfaceMesh& mesh, const std::vector<std::vector<double>>& distance,
                         const std::vector<double>& station_radius, const std::vector<double>& opening_radius,
                         TubeRegions& regions) {
  regions.face_part.assign(mesh.num_faces(), RealizedPart::layer);
  regions.face_component.assign(mesh.num_faces(), -1);
  for (size_t i = 0; i < regions.components.size(); ++i) {
    TubeComponent& c = regions.components[i];
    c.station_faces.clear();
    c.tube_faces.clear();
    for (int f = 0; f < mesh.num_faces(); ++f) {
      double far = 0;
      for (int v : mesh.triangle(f)) far = std::max(far, distance[i][v]);
      if (far >= opening_radius[i] || regions.face_component[f] >= 0) continue;
      const bool station = far < station_radius[i];
      (station ? c.station_faces : c.tube_faces).push_back(f);
      regions.face_part[f] = station ? RealizedPart::station : RealizedPart::tube;
      regions.face_component[f] = static_cast<int>(i);
    }
  }
}

namespace {

std::string component_problem(const SurfaceMesh& mesh, const TubeComponent& c) {
  if (c.station_faces.empty()) return "its docking station's disk is empty";
  const FacePatch station = extract_faces(mesh, c.station_faces);
  if (std::string why = patch_shape_problem(station.mesh, 1, 1); !why.empty())
    return "its docking station's region is not a disk (" + why + ")";
  for (int v : component_core(mesh, c)) {
    const int local = station.local_vertex[v];
    if (local < 0 || station.mesh.is_boundary_vertex(local))
      return "its essential cut graph reaches the rim of its docking station's disk";
  }
  if (c.tube_faces.empty()) return "its tubes' annulus is empty";
  const FacePatch annulus = extract_faces(mesh, c.tube_faces);
  if (std::string why = patch_shape_problem(annulus.mesh, 0, 2); !why.empty())
    return "its tubes' region is not an annulus (" + why + ")";
  std::vector<int> both = c.station_faces;
  both.insert(both.end(), c.tube_faces.begin(), c.tube_faces.end());
  if (std::string why = patch_shape_problem(extract_faces(mesh, both).mesh, 1, 1); !why.empty())
    return "its opening is not a disk (" + why + ")";
  return "";
}

}  // namespace

RegionProblem region_problem(const SurfaceMesh& mesh, const TubeRegions& regions) {
  std::vector<int> owner(mesh.num_vertices(), -1);
  for (size_t i = 0; i < regions.components.size(); ++i) {
    const TubeComponent& c = regions.components[i];
    if (std::string why = component_problem(mesh, c); !why.empty()) return {static_cast<int>(i), why};
    for (const std::vector<int>* faces : {&c.station_faces, &c.tube_faces})
      for (int f : *faces)
        for (int v : mesh.triangle(f)) {
          if (owner[v] >= 0 && owner[v] != static_cast<int>(i))
            return {static_cast<int>(i), "its opening touches the opening of component " + std::to_string(owner[v] + 1)};
          owner[v] = static_cast<int>(i);
        }
  }
  return {};
}

}  // namespace bcs
