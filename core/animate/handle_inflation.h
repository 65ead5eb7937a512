#pragma once
// Handle inflation (paper section 7): a band round one of the cover's homology loops
// (handle_loops.h) morphs into half a torus, which exposes the handle the loop goes round
// even where the layers hide it; a ring round the band follows, or with transition 0 the
// band moves on its own (the faces joining it to the fixed rest stretch; face_parts() marks
// them, so a page can hide them).
//
// - The band: the faces whose three vertices lie within width / 2 of the loop (edge-path
//   distance on the cover, base lengths) or next to it; its two boundaries are about
//   `width` apart. It must be a topological cylinder (an annulus: Euler characteristic 0,
//   two boundary loops; CoverError otherwise). Automatic width: a sixth of the loop's
//   length, at most kMaxAutomaticRegionSize but at least kMinAutomaticRings mean edges of the
//   loop on each side, shrunk until the band is a cylinder. Ears (faces with two edges on the
//   band's boundary) are trimmed, and no face may have its three corners on one boundary
//   (boundary_face_problem).
// - The ring: the vertices within width / 2 + transition not in the band (automatic
//   transition = width; 0: no ring).
// - The chart: the band unfolded onto the flat cylinder, the paper's rectangle with its top
//   and bottom glued (cylinder_parametrisation.h): x across the band, y along the loop; then
//   onto the half torus (target_surfaces.h), x from the inner equator over the top to the
//   outer one, y once round the axis.
// - The half torus: automatic centre circle radius (outer + inner) / 2 = the loop's length
//   over 2 pi, tube radius (outer - inner) / 2 = width / pi (at most 0.6 of the other), so
//   lengths along and across the band are kept; automatic axis the normal of the loop's
//   plane (its vector area in the rest pose), turned to the side the band faces, and the
//   band's sides chosen so that the loop runs counter-clockwise about it; automatic centre
//   the mean rest position of the loop's vertices; spin 0 puts the cut's first vertex on
//   the side where it lies in the rest pose.
#include <optional>
#include <vector>

#include "core/animate/cylinder_parametrisation.h"
#include "core/animate/inflation.h"
#include "core/animate/region_patch.h"
#include "core/animate/target_surfaces.h"

namespace bcs {

inline constexpr double kDefaultBandWidthShare = 1.0 / 6;  // of the loop's length
inline constexpr double kMaxTubeShare = 0.6;               // automatic tube radius, of the centre circle's

class HandleInflation : public Inflation {
 public:
  // `loops`: cover_handle_loops(cover, base); params.loop indexes it. Throws CoverError (one
  // line) for a loop index out of range (or a cover without handles), a band that is not a
  // cylinder, or bad values (radii not > 0, inner >= outer, a zero axis...).
  HandleInflation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                  const std::vector<std::vector<int>>& loops, const HandleInflationParams& params,
                  Factorise when = Factorise::now);

  InflationParams resolved() const override;
  bool retarget(const InflationParams& params) override;

  const std::vector<int>& loop() const { return loop_; }  // cover vertices, in order
  const RegionPatch& band() const { return band_; }      // in the cover's metric
  const CylinderParametrisation& chart() const { return *chart_; }
  // The half torus as placed now (mesh units) and whether the chart's sides were swapped
  // (x -> 1 - x, y -> -y, which keeps its orientation) to face the band's side.
  const SurfaceFrame& frame() const { return frame_; }
  double major_radius() const { return major_; }
  double minor_radius() const { return minor_; }
  bool swapped() const { return swap_; }

 private:
  void resolve_target() override;
  std::vector<Vec3> place() const override;
  void choose_band(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<double>& distance);
  bool loop_has_loop_a_on_its_left(const BranchedCover& cover, const std::vector<int>& loop_halfedges) const;

  int index_ = 0;
  std::vector<int> loop_;
  double loop_length_ = 0, auto_width_ = 0;  // mesh units; radii
  bool a_on_left_ = true, swap_ = false;
  RegionPatch band_;
  std::optional<CylinderParametrisation> chart_;
  HandleInflationParams user_, params_;  // as given; resolved
  SurfaceFrame frame_;
  double major_ = 0, minor_ = 0;
};

}  // namespace bcs
