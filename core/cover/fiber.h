#pragma once
// The fiber of a point of the cover base: the cover points that lie over it. Over a point
// inside a base face there are N (one per layer); over a base vertex with index k/N there are
// gcd(k, N), its lifts (branched_cover.h). A point picked on cover layer l is reported as
// itself and the base point under it. Ids are those of the cover base (VerifiedCover::safe)
// and of its cover; positions are left to the caller (the layer layout or a realization
// places each cover point: interpolate its cover face's corners with `bary`, or take its
// cover vertex).
#include <array>
#include <vector>

#include "core/common/enum_names.h"
#include "core/cover/verified_cover.h"

namespace bcs {

// Where the point was picked: on the base, on a cover layer, or on a layer of a realization
// that places the cover's vertices itself (its layers no longer lie over the base, so the
// whole fiber is shown where the realization puts it).
enum class FiberOrigin { base, cover, realized };
inline constexpr EnumName<FiberOrigin> kFiberOriginNames[] = {
    {FiberOrigin::base, "base"}, {FiberOrigin::cover, "cover"}, {FiberOrigin::realized, "realized"}};

struct FiberPoint {
  int layer = -1;         // cover layer, or -1 for the point on the base
  int base_face = -1;     // the base face it lies in
  int cover_face = -1;    // layer * F + base_face (-1 on the base)
  int cover_vertex = -1;  // when the fiber is over a vertex: the lift (-1 on the base)
  int direction = -1;     // the field direction cover_face carries (-1 on the base)
};

struct Fiber {
  FiberOrigin from = FiberOrigin::base;
  int base_face = -1;
  int base_vertex = -1;  // set when the point snapped to a corner of base_face
  int k = 0;             // index numerator at base_vertex
  std::array<double, 3> bary{1.0 / 3, 1.0 / 3, 1.0 / 3};  // the picked point in base_face
  std::vector<FiberPoint> points;
  // How many cover points lie over the point: all of them when picked on the base or on a
  // realization, the one picked when picked on a layer.
  int count() const;
};

// A point whose largest barycentric weight exceeds this snaps to that corner's vertex (the
// inner quarter of the face towards it): a vertex's fiber can be picked without pixel aim.
inline constexpr double kVertexSnapWeight = 0.75;

// The lifts of base vertex `v`, gcd(k_v, N) points: each on the first layer met walking v's
// fan from its vertex_halfedge, with that layer's face there. `v` must be a vertex of
// `base` (the cover's base).
std::vector<FiberPoint> vertex_lifts(const BranchedCover& cover, const SurfaceMesh& base, int v);
// The N points over a point inside base face `f`, layer order.
std::vector<FiberPoint> face_lifts(const BranchedCover& cover, int f);

// The fiber through the point with barycentric coordinates `bary` (clamped weights, summing
// to 1) in base face `face`, picked on the base (`layer` -1) or on cover layer `layer`.
// Throws Error (one line) for a face or layer that does not exist.
Fiber fiber_at(const VerifiedCover& vc, int layer, int face, const std::array<double, 3>& bary);
// The same point picked on layer `layer` of a realization: FiberOrigin::realized, the base
// point first (layer -1), then every cover point over it as picked on the base (N over a
// point inside the face, the gcd(k, N) lifts over a snapped vertex). Throws as fiber_at.
Fiber realized_fiber_at(const VerifiedCover& vc, int layer, int face, const std::array<double, 3>& bary);
// The fiber over base vertex `v` as a click on the base there gives it. Throws Error for a
// vertex that does not exist.
Fiber vertex_fiber(const VerifiedCover& vc, int v);

}  // namespace bcs
