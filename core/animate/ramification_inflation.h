#pragma once
// Ramification-point inflation (paper section 7): the neighbourhood R of a ramification
// point p (a lift with ramification index e > 1: going once round p goes e times round its
// base vertex) morphs into a hemisphere H, and a ring H' around R follows so that H stays
// attached to the rest of the cover, which is fixed. R is a disk, so the hemisphere shows
// that p is a manifold point; with the LIC of the lifted field (drawn on any positions) it
// shows the lifted index N I - (N - 1) at the pole (docs/math.md, section 7).
//
// - R: the faces whose three vertices lie within `size` of p (edge-path distance on the
//   cover, base lengths), ears trimmed (region_patch.h). It must be a disk round p holding no
//   other lift of a singular base vertex, with no face whose three corners lie on its
//   boundary (that face would be a fin across the rim); CoverError otherwise, naming a size
//   that works. Automatic size: half the distance to the nearest other singular lift, at
//   most kMaxAutomaticRegionSize but at least kMinAutomaticRings mean edges of p's star,
//   shrunk until R fits, never smaller than p's star.
// - H': the vertices within size + transition that are not in R (automatic transition =
//   size; 0: no ring, R moves on its own and the faces joining it to the rest stretch).
// - The chart: R onto the unit disk (disk_parametrisation.h), p at 0; then onto H by the
//   azimuthal equidistant map (target_surfaces.h), p at the pole.
// - H: automatic radius sqrt(area(R) / 2 pi), so that H has R's area in the cover's metric
//   (about size * sqrt(e / 2): R is about e copies of a disk); automatic axis the normal side
//   of R in the rest pose (its vector area; the base vertex's if that vanishes); automatic
//   centre the rest position of p raised along the axis by kHemisphereLift radii of H; spin
//   0 puts the first vertex of R's boundary on the side where it lies in the rest pose.
#include <optional>
#include <vector>

#include "core/animate/disk_parametrisation.h"
#include "core/animate/inflation.h"
#include "core/animate/region_patch.h"
#include "core/animate/target_surfaces.h"

namespace bcs {

inline constexpr double kDefaultInflationSizeShare = 0.5;  // of the distance to the nearest other singular lift
inline constexpr double kHemisphereLift = 0.5;             // centre above p, in radii of H

// The cover vertices a ramification inflation accepts: lifts of singular base vertices with
// ramification index > 1, in increasing id.
std::vector<int> ramification_points(const BranchedCover& cover);

class RamificationInflation : public Inflation {
 public:
  // `rest`: positions per cover vertex (a realization); `base`: the cover base. Throws
  // CoverError (one line) for a vertex that is not a ramification point (naming those that
  // are), a region that is not a disk round p, or bad values (sizes not > 0, a zero axis...).
  RamificationInflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                        const RamificationInflationParams& params, Factorise when = Factorise::now);

  InflationParams resolved() const override;
  bool retarget(const InflationParams& params) override;

  int vertex() const { return vertex_; }
  int ramification_index() const { return e_; }
  const RegionPatch& region() const { return region_; }  // R, in the cover's metric
  const DiskParametrisation& chart() const { return *chart_; }
  // The hemisphere as placed now: its frame and radius (mesh units).
  const SurfaceFrame& frame() const { return frame_; }
  double hemisphere_radius() const { return hemisphere_radius_; }

 private:
  void resolve_target() override;
  std::vector<Vec3> place() const override;
  void choose_region(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<double>& distance);

  int vertex_ = -1, e_ = 1;
  double auto_size_ = 0;    // radii
  double region_area_ = 0;  // of R, in the cover's metric
  Vec3 base_normal_{0, 0, 1};
  RegionPatch region_;
  std::optional<DiskParametrisation> chart_;
  RamificationInflationParams user_, params_;  // as given; resolved
  SurfaceFrame frame_;
  double hemisphere_radius_ = 0;
};

}  // namespace bcs
