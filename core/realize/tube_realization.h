#pragma once
// The tube realization (paper 4.2.2; the default for topology lessons): the cover rebuilt on
// a refined base (tube_base.h) and placed in three kinds of parts. Layer l = the lift to
// layer l of the base minus the openings, placed by its layer transform; the tubes of a
// component = the N lifts of its annulus, swept along Bezier paths (tube_sweep.h); its
// docking station = the lift of its disk (docking_station.h), placed by a similarity. The
// cover's topology is never touched: the realized mesh is the verified cover's mesh with
// these positions, so its chi, components and genus are the cover's (tests check it).
//
// Edits re-place only what they touch: a station and its N tubes, a layer and its tubes, one
// tube. Each takes the layout's plain data (tube_layout.h) and throws CoverError (one line)
// for an index out of range or a value that is not finite, leaving the realization as it was.
#include <string>
#include <vector>

#include "core/realize/crossing_index.h"
#include "core/realize/docking_station.h"
#include "core/realize/realization.h"
#include "core/realize/tube_base.h"
#include "core/realize/tube_clearance.h"
#include "core/realize/tube_layout.h"
#include "core/realize/tube_sweep.h"

namespace bcs {

struct TubeRealization {
  TubeBase base;                        // refined base, its verified cover (base.verified), regions
  std::vector<StationShape> stations;   // per component, in the station frame
  std::vector<TubeGeometry> tubes;      // per component (its N tubes)
  TubeLayout layout;
  Realization realization;              // mode tubes; positions per cover vertex
  std::vector<RealizedPart> face_part;  // per cover face
  std::vector<int> face_component;      // per cover face, -1 on layer faces
  std::vector<int> face_layer;          // per cover face: its layer (for a station face, its sheet's)
  std::vector<std::vector<int>> layer_vertices;  // per layer: the cover vertices its transform places
  Vec3 centre{0, 0, 0};                 // the base's bounding-box centre (layer transforms turn about it)
  TubeClearance clearance;              // the parts as the router sees them (tube_router.h)
  long long self_intersections = -1;    // of the layout as built (after routing); -1 when not counted
  // The placed triangles' tree and crossing pairs (for the exact check of station moves): built
  // by the last routing round and kept fitting `realization.positions` by the edits below;
  // empty after an edit that moved most triangles (a layer), until the next station move.
  CrossingIndex crossings;
  int routing_rounds = 0;

  int N() const { return base.verified.cover.N; }
  int components() const { return static_cast<int>(stations.size()); }
  const SurfaceMesh& cover_mesh() const { return base.verified.cover.mesh; }
};

// The whole construction with the default layout, its tubes routed until nothing intersects
// (or the routing budget is spent: self_intersections says what is left). `k` are the index
// numerators of `field` on `field_mesh`. Throws what build_tube_base throws.
TubeRealization realize_tubes(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                              const TubeOptions& options = {});

// realize_tubes in steps (a scene job): the parts charted and placed with the default layout
// (not routed yet), then one routing round at a time: it counts the crossings
// (self_intersections) and, unless nothing crosses, `max_rounds` rounds were made or no tube
// crosses anything, moves the via points of the tubes that cross (true once routing is done).
TubeRealization start_tube_realization(TubeBase base);
bool route_tubes_round(TubeRealization& r, int max_rounds);

// Edits (see the header comment). A layer's tubes keep their via points where they were
// relative to the layer (they move with it); a station's tubes keep theirs where they are
// unless the router must move them (station_placed below).
void set_station_placement(TubeRealization& r, int component, const LayerTransform& placement);
void move_station(TubeRealization& r, int component, const Vec3& position);
void set_layer_placement(TubeRealization& r, int layer, const LayerTransform& placement);
void set_tube_path(TubeRealization& r, int component, int layer, const TubePath& path);
// A stroke (3D points, e.g. unproject_stroke of a screen stroke) filtered into the tube's via points.
void reroute_tube(TubeRealization& r, int component, int layer, const std::vector<Vec3>& stroke);
// A whole layout (a loaded scene): sizes must match the realization's.
void set_tube_layout(TubeRealization& r, const TubeLayout& layout);

// The same edits as layout data, for a caller that keeps `r` as built and its own layout and
// positions beside it (a scene, whose edits must be undoable): each returns `layout` with the
// edit made (checked as the edits above), and place_tube_layout re-places in `positions`
// (placed for `before`) only the layers, stations and tubes whose placement differs in
// `after`: moving a station re-sweeps its N tubes and the tubes the router moved.
// check_tube_layout throws as set_tube_layout does for a layout that does not fit.
//
// station_placed routes (tube_router.h): the station is kept out of the other stations'
// balls and the layers, and its tubes and any tube they block are routed round what they
// could hit. Where no route clears, the station stops short, at the farthest place on the
// way that routes (found by halving); where none does, CoverError (one line) refuses the
// move. A route counts only where the placed triangles cross no more than before (the exact
// count). `note` (if given) gets one line when the station was not put where asked, "" else.
TubeLayout station_placed(const TubeRealization& r, TubeLayout layout, int component, const LayerTransform& placement,
                          std::string* note = nullptr);
TubeLayout layer_placed(const TubeRealization& r, TubeLayout layout, int layer, const LayerTransform& placement);
TubeLayout tube_routed(const TubeRealization& r, TubeLayout layout, int component, int layer, const TubePath& path);
void check_tube_layout(const TubeRealization& r, const TubeLayout& layout);
void place_tube_layout(const TubeRealization& r, const TubeLayout& before, const TubeLayout& after,
                       std::vector<Vec3>& positions);

// The cover mesh with the realized positions (what a file or a viewer shows).
SurfaceMesh realized_mesh(const TubeRealization& r);

}  // namespace bcs
