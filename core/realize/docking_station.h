#pragma once
// The docking station of a component (paper 4.2.2, figure 6): the preimage of its disk D_i in
// the cover, one connected surface with N rims, one per layer. Its shape is computed once in
// the station's own frame, the unit sphere, with the hole of layer l centred on the equator
// at longitude 2 pi l / N (outward normal (cos, sin, 0)); a similarity places it (layout).
//
// Two-member groups (a +- pair, or two +1/2 for N = 2): genus 0, embedded exactly. With z a
// Tutte chart of D_i (onto an ellipse, tube_chart.h) and a, b the two singularities in it,
// zeta = (z - a) / (z - b) has monodromy +-1 around them, like the cover, so
// w = zeta^(1/N) is single valued on the station: its continuation along each cover edge is
// exact (the change of arg zeta along a straight chart segment is the sum of two principal
// angles). The station goes to the sphere by latitude gd((log|zeta| - c) / sigma) and
// longitude arg w plus a 2 pi / N-periodic stretch (lon' > 0): a homeomorphism of the
// cylinder log|zeta|, arg w onto the sphere minus its poles (the vertices over a and b), so
// rims and faces never cross; sigma and the stretch only size the holes. Vertex by vertex
// it is a discretised homeomorphism, so a face could still come out inside out where log
// zeta bends much across it: build_tube_base splits such faces first, and tests check every
// face of every preset.
//
// Larger groups (N singularities of index 1/N: genus (N-1)(N-2)/2): not embedded by
// construction. The rims are circles around their holes and the interior is harmonic (mean
// value weights of the base metric): compact, inside the sphere, tubes dock from outside.
// Its self-intersections are counted and reported by the caller.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/realize/tube_regions.h"

namespace bcs {

struct StationHole {
  int layer = -1;
  std::vector<int> rim;  // cover vertices around the hole, the station on their left
  Vec3 centre{0, 0, 0};  // mean of the rim, station frame
  Vec3 normal{1, 0, 0};  // outward unit normal of the hole (where its tube leaves)
};

struct StationShape {
  bool exact = false;           // embedded by construction (two-member group)
  int genus = 0;                // measured on the station's cover faces
  std::vector<int> faces;       // cover faces
  std::vector<int> vertices;    // cover vertices (rims included)
  std::vector<Vec3> local;      // per entry of `vertices`: station-frame position
  std::vector<StationHole> holes;  // by layer
};

// Half the angular size of a station's holes on its unit sphere: 40 degrees, less for large N
// so N holes fit around the equator.
double station_hole_half_angle(int N);

// `base` is the cover's base; `c` one of its tube components. Throws CoverError when the
// station is not one connected surface with N rims (its region was not a disk: a bug in the
// caller) and InternalError when the continuation of w does not close (a bug).
StationShape docking_station(const BranchedCover& cover, const SurfaceMesh& base, const TubeComponent& c);

}  // namespace bcs
