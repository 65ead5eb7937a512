#pragma once
// The base and cover of the tube realization: the field mesh refined until each component of
// the rearranged essential cut graph has a disk and an annulus with enough rings
// (tube_regions.h), the field carried exactly, the cover rebuilt on it and verified.
//
// Refinement only cuts faces into sub-faces: original vertex ids stay, so singularities keep
// their names; sub-faces take their parent's field vector (coplanar, so no rotation or index
// changes; re-measured and checked), their parent's region, and a split essential edge
// passes its role to its halves. First every edge near a component whose disks are too
// coarse is split (then the disks are chosen again by distance); then faces are sliced along
// level lines (tube_levels.h): of the distance, so the openings' rims are smooth, and of each
// annulus chart, so each tube gets `tube_rings` rings from end to end without refining the
// layers; last, a pair station's faces that its exact embedding would fold are split.
//
// Refused with a one-line CoverError: singularities of higher order (|k| > 1), a field whose
// generator holonomy joins the layers across a handle, a grouping rearrange_cut_graph refuses,
// and regions that cannot be made disks within the refinement budget.
#include <vector>

#include "core/mesh/homology.h"
#include "core/realize/tube_regions.h"
#include "core/cover/verified_cover.h"

namespace bcs {

struct TubeOptions {
  // Singular vertices per component (field mesh ids; refinement keeps them); empty: the
  // grouping rearrange_cut_graph chooses (N of chi's sign, then +- pairs, nearest first).
  std::vector<std::vector<int>> groups;
  int station_rings = 2;   // at least this many rings from a component to its station's rim
  int opening_rings = 3;   // and across its annulus, before the annulus is refined along
  int tube_rings = 12;     // rings of each tube from its layer to its station
  int max_faces = 400000;  // of the refined base
  int routing_rounds = 8;  // of the default layout's tubes around what they cross (tube_realization.h)
};

struct TubeBase {
  VerifiedCover verified;  // verified.safe: the refined base (parent_face maps into the field mesh), its cut and cover
  TubeRegions regions;  // on verified.safe.mesh
  std::vector<double> tube_s, tube_theta;  // per base vertex: its annulus chart (NaN outside the annuli)
  int refine_rounds = 0;
};

// `k`: index numerators of `field` on `field_mesh` (closed, connected).
TubeBase build_tube_base(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                         const TubeOptions& options = {});

// build_tube_base in steps, for a caller that shows progress between them (a scene job): the
// refinement with the cover built on it (throws what build_tube_base throws), then the cover
// pipeline's two verification steps on `cover` (cover_verify_structure_step and
// cover_verify_lifted_step, verified_cover.h), then finish_tube_base (InternalError if the
// verification was left half done).
struct TubeBaseBuild {
  CoverBuild cover;  // cover.result: the refined base, its cut graph and its cover
  TubeRegions regions;
  std::vector<double> tube_s, tube_theta;
  int refine_rounds = 0;
};
TubeBaseBuild refine_tube_base(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                               const TubeOptions& options = {});
TubeBase finish_tube_base(TubeBaseBuild&& b);

// Generator holonomies (0..N-1, one per loop of `generators`) under which the tube
// realization applies to `field`'s singularities grouped as `groups` (empty: automatic): a
// loop that avoids the groups' paths then brings every layer back to itself. Holonomy 0 on
// the generators is not always that: a generator that passes between the two members of a
// pair picks up the shift of one of them: each generator's holonomy is the sum, over its
// crossings of the groups' paths, of the shift of the part of the group beyond the crossing.
std::vector<int> tube_holonomy(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                               const std::vector<DualLoop>& generators, const std::vector<std::vector<int>>& groups = {});

// The refusals that need no construction: a singularity of higher order (CoverError naming
// the realizations that show it).
void check_tube_singularities(int N, const std::vector<int>& k);

}  // namespace bcs
