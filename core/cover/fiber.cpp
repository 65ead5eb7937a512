#include "core/cover/fiber.h"

#include <set>
#include <string>

#include "core/common/error.h"

namespace bcs {

int Fiber::count() const {
  if (from == FiberOrigin::cover) return 1;
  if (from == FiberOrigin::realized) return static_cast<int>(points.size()) - 1;  // less the base point
  return static_cast<int>(points.size());
}

std::vector<FiberPoint> vertex_lifts(const BranchedCover& c, const SurfaceMesh& base, int v) {
  std::vector<FiberPoint> out;
  std::set<int> seen;
  for (int h : base.outgoing_halfedges(v)) {
    const int f = SurfaceMesh::face_of(h), corner = SurfaceMesh::corner_of(h);
    for (int l = 0; l < c.N; ++l) {
      const int cf = c.cover_face(l, f);
      const int cv = c.mesh.triangle(cf)[corner];
      if (seen.insert(cv).second) out.push_back({l, f, cf, cv, c.direction(cf)});
    }
  }
  return out;
}

std::vector<FiberPoint> face_lifts(const BranchedCover& c, int f) {
  std::vector<FiberPoint> out;
  for (int l = 0; l < c.N; ++l) out.push_back({l, f, c.cover_face(l, f), -1, c.direction(c.cover_face(l, f))});
  return out;
}

Fiber fiber_at(const VerifiedCover& vc, int layer, int face, const std::array<double, 3>& bary) {
  const BranchedCover& c = vc.cover;
  const SurfaceMesh& base = vc.safe.mesh;
  if (face < 0 || face >= base.num_faces())
    throw Error("face " + std::to_string(face) + " does not exist on the cover base (it has " +
                std::to_string(base.num_faces()) + ")");
  if (layer < -1 || layer >= c.N)
    throw Error("layer " + std::to_string(layer) + " does not exist (the cover has " + std::to_string(c.N) + ")");
  Fiber fb;
  fb.from = layer < 0 ? FiberOrigin::base : FiberOrigin::cover;
  fb.base_face = face;
  fb.bary = bary;
  int corner = 0;
  for (int i = 1; i < 3; ++i)
    if (bary[i] > bary[corner]) corner = i;
  const bool at_vertex = bary[corner] > kVertexSnapWeight;
  const auto& tri = base.triangle(face);
  if (at_vertex) {
    fb.base_vertex = tri[corner];
    fb.k = vc.safe.k[tri[corner]];
  }
  if (layer < 0) {
    fb.points = at_vertex ? vertex_lifts(c, base, tri[corner]) : face_lifts(c, face);
    return fb;
  }
  const int cf = c.cover_face(layer, face);
  const FiberPoint own{layer, face, cf, at_vertex ? c.mesh.triangle(cf)[corner] : -1, c.direction(cf)};
  fb.points = {FiberPoint{-1, face}, own};
  return fb;
}

Fiber realized_fiber_at(const VerifiedCover& vc, int layer, int face, const std::array<double, 3>& bary) {
  Fiber fb = fiber_at(vc, layer, face, bary);  // checks the ids
  Fiber over = fiber_at(vc, -1, face, bary);
  fb.from = FiberOrigin::realized;
  fb.points = {FiberPoint{-1, face}};
  fb.points.insert(fb.points.end(), over.points.begin(), over.points.end());
  return fb;
}

Fiber vertex_fiber(const VerifiedCover& vc, int v) {
  const SurfaceMesh& base = vc.safe.mesh;
  if (v < 0 || v >= base.num_vertices())
    throw Error("vertex " + std::to_string(v) + " does not exist on the cover base (it has " +
                std::to_string(base.num_vertices()) + ")");
  const int h = base.outgoing_halfedges(v).front();
  std::array<double, 3> bary{0, 0, 0};
  bary[SurfaceMesh::corner_of(h)] = 1;
  return fiber_at(vc, -1, SurfaceMesh::face_of(h), bary);
}

}  // namespace bcs
