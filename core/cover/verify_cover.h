#pragma once
// Verification of a branched cover against its base and field (always on, cheap). Every
// figure on the cover side is measured from the cover's own halfedges and per-face
// directions, never taken from the formula it is compared with. The checks, in the order
// they run (one function each in verify_cover.cpp; a failed one stops those that need it):
//  - sizes: the field, the cover and the map agree in their counts, every id is in range;
//  - closed (every halfedge glued) and orientable (twins run opposite);
//  - covering map face for face: corner i of a cover face lies over corner i of its base face,
//    each glued cover edge lies over the base edge, the directions across it differ by that
//    base edge's matching, and the N faces over a base face carry each direction once;
//  - manifold: each cover vertex's corners form exactly one fan;
//  - topology: chi, components (faces joined through glued edges) and the genus of each;
//  - preimages: each base vertex has gcd(k_v, N) lifts, each with e * valence corners;
//  - Riemann-Hurwitz chi(B) = N chi(S) - sum_v (N - gcd(k_v, N)) (both sides reported); for
//    a connected cover of a connected base with first-order singularities also the paper's
//    g(B) = N g(S) + (S/2 - 1)(N - 1);
//  - lifted indices (the second half): the lifted N = 1 field (each cover face carries its
//    direction, pushed forward onto the cover's own geometry: lifted_field.h) has, at every
//    cover vertex over v, the index (k_v - N)/gcd(k_v, N) + 1 (0 over regular vertices),
//    measured with principal matching on the cover (Poincare-Hopf on the cover is checked
//    with it). On a colocated cover (every cover vertex at its base vertex, as built) each
//    cover face is its base face, and the checked covering map makes the lifted field's
//    rotation across each cover edge the base's: the sum is then taken at each cover vertex
//    over its own corners with per-base-halfedge angles and rotations (verify_cover.cpp says
//    why that is the same measurement). The formulas: docs/math.md, sections 5 to 7.
// At most 20 failures are listed, then one line with how many more.
//
// The base's geometry (frames, transport, corner angles, defects: base_geometry.h) may be
// given, measured once for the base and shared with the build (it is the base's, not the
// cover's); without it the check measures its own.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/field/base_geometry.h"
#include "core/field/rosy_field.h"

namespace bcs {

struct RamificationCheck {
  int base_vertex = -1;
  int k = 0;
  int preimages = 0;           // measured: cover vertices over the base vertex
  int expected_preimages = 0;  // gcd(k, N)
  int e = 1;                   // N / gcd(k, N)
  std::vector<int> cover_vertices;
  std::vector<int> lifted_index;  // measured, one per cover vertex above (empty if not measured)
  int expected_lifted_index = 0;  // (k - N) / gcd(k, N) + 1
};

struct CoverReport {
  int N = 1;
  int chi_base = 0, chi_cover = 0;
  int faces = 0, vertices = 0, edges = 0;
  int components = 0;
  std::vector<int> components_genus;
  std::optional<int> genus;            // when connected
  int handles = 0;                     // sum of the components' genera
  std::optional<int> handles_formula;  // the paper's formula, when it applies
  std::vector<RamificationCheck> ramification;  // one per base vertex with k != 0
  int riemann_hurwitz_lhs = 0, riemann_hurwitz_rhs = 0;
  bool riemann_hurwitz_holds = false;
  bool closed = false, orientable = false, manifold = false, covering_map = false, lifted_indices = false;
  std::vector<std::string> failures;  // one line each, with the numbers
  bool ok() const { return failures.empty(); }
};

// A cover given as data (from build_cover or from files): the cover mesh, per cover face its
// base face and the direction it carries, per cover vertex its base vertex. `field` lives on
// `base` (same N as the cover). Never throws for a bad cover: every problem is a failure.
CoverReport check_cover(const SurfaceMesh& base, const RosyField& field, const SurfaceMesh& cover,
                        const std::vector<int>& base_face, const std::vector<int>& direction,
                        const std::vector<int>& base_vertex);

// check_cover in its two halves, for callers that show progress between them: the structure
// (sizes, closed, orientable, covering map, manifold, topology, preimages, Riemann-Hurwitz),
// then the lifted indices (skipped when the structure failed). The arrays given must outlive
// the check; made from a BranchedCover it keeps its own. `base_geometry`, when given, is that
// of `base` and must outlive the check too.
class CoverCheck {
 public:
  CoverCheck(const SurfaceMesh& base, const RosyField& field, const SurfaceMesh& cover,
             const std::vector<int>& base_face, const std::vector<int>& direction, const std::vector<int>& base_vertex,
             const BaseGeometry* base_geometry = nullptr);
  CoverCheck(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover,
             const BaseGeometry* base_geometry = nullptr);
  ~CoverCheck();
  void check_structure();
  void check_lifted();
  CoverReport take_report();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws CoverError (the first failure, how many in all) unless the report is ok.
void throw_unless_verified(const CoverReport& r);

// check_cover on a built cover; throws CoverError (first failure, how many in all) unless ok.
CoverReport verify_cover(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover,
                         const BaseGeometry* base_geometry = nullptr);

}  // namespace bcs
