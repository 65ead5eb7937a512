#pragma once
// The whole "design a field" step: solve for prescribed singularities and holonomies and,
// when the result would not read back with principal matching (some edge turns by pi/N or
// more: large N, crowded singularities, sharp low-valence vertices; docs/math.md), take the
// smoothest field whose rotations stay below 0.9 pi/N instead (capped_rotation.h); if there is
// none, add edges across the cuts that lack them (edge splits where the capped field is over
// its cap) and solve again on the refined mesh with the same singularities and holonomies,
// until a field fits or a size cap (faces, 40 rounds) is reached.
//
// The refined mesh keeps the original vertex ids (new vertices appended) and, for unsplit
// faces, the original face ids; generator loops are carried over to the refined mesh so the
// holonomies keep their meaning. Everything reported is re-measured from the final field.
#include <optional>
#include <vector>

#include "core/field/field_analysis.h"
#include "core/field/prescribed_field.h"
#include "core/mesh/homology.h"

namespace bcs {

struct FieldDesignOptions {
  bool allow_refine = true;
  int max_faces = 0;  // 0: max(8 F, F + 200000)
};

struct DesignedField {
  SurfaceMesh mesh;                     // the mesh the field lives on (input, or refined)
  std::vector<DualLoop> generators;     // on `mesh`
  std::vector<int> parent_face;         // per face of `mesh`: the input face it lies in
  RosyField field;
  FieldAnalysis analysis;               // re-measured from `field` (k, holonomies, energy...)
  std::shared_ptr<const BaseGeometry> geometry;  // of `mesh` (the solver's, or the refined mesh's)
  int faces_added = 0, vertices_added = 0, refine_rounds = 0;
};

// Throws FieldError for an impossible request, and when the field is not representable and
// refinement is off or hits the cap (the message gives the figure and the fix).
// `solver` must have been built on `mesh` with `generators` (it is reused, no refactoring).
DesignedField design_field(const SurfaceMesh& mesh, const std::vector<DualLoop>& generators,
                           const PrescribedFieldSolver& solver, int N,
                           const std::vector<Singularity>& singularities,
                           const std::vector<std::optional<int>>& holonomy,
                           const FieldDesignOptions& options = {});

// A dual loop of `coarse` carried to a refinement of it (faces of `fine` nest in the coarse
// faces given by parent_face): it crosses the same coarse edges in the same order.
DualLoop carry_dual_loop(const SurfaceMesh& coarse, const SurfaceMesh& fine,
                         const std::vector<int>& parent_face, const DualLoop& loop);

}  // namespace bcs
