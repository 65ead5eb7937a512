#pragma once
// Fields with prescribed singularities and generator holonomies, otherwise as smooth as
// possible: a minimal-norm adjustment of the Levi-Civita connection (a trivial connection,
// Crane-Desbrun-Schroeder 2010), integrated over a dual spanning tree.
//
// Unknowns: the principal rotation delta_e of every edge (canonical direction). Constraints:
//   around each vertex v (counter-clockwise):   sum delta + K(v)          = 2 pi k_v / N
//   along each generator loop gamma (crossings): sum delta + sum transport = 2 pi s_gamma / N
// with s_gamma = holonomy (mod N). Minimising sum delta_e^2 gives delta = A^T y with
// A A^T y = b; the vertex block of A A^T is the graph Laplacian (one row dropped), the
// generator rows are eliminated by a small dense Schur complement. The factorisation depends
// only on the mesh and the loops, so it is computed once and every solve is a back-substitution.
#include <memory>
#include <optional>
#include <vector>

#include "core/field/base_geometry.h"
#include "core/field/matching.h"
#include "core/field/rosy_field.h"
#include "core/field/singularities.h"
#include "core/linalg/stepped_ldlt.h"
#include "core/mesh/homology.h"

namespace bcs {

struct PrescribedField {
  RosyField field;
  std::vector<double> rotation;  // the designed delta per edge (canonical direction)
  std::vector<int> holonomy;     // per generator, in 0..N-1 (what was imposed)
  double energy = 0;             // sum of delta_e^2
  double max_rotation_over_bound = 0;  // max |delta| / (pi / N); representable when < 1
};

class PrescribedFieldSolver {
 public:
  // `generators`: closed dual loops (homology.h), 2g of them for a closed genus-g mesh. The mesh must be closed, connected, and outlive
  // the solver. Throws MeshError for an open or disconnected mesh. With Factorise::in_steps
  // the factorisation is left to prepare(), which must have returned true before solve().
  // `edge_weight` (one per edge, positive; empty: all 1) makes the objective sum w_e delta_e^2.
  // `geometry`: measure_base_geometry(mesh) when the caller has it (a scene measures it in a
  // step of its own); null: measured here.
  PrescribedFieldSolver(const SurfaceMesh& mesh, std::vector<DualLoop> generators, Factorise when = Factorise::now,
                        const std::vector<double>& edge_weight = {},
                        std::shared_ptr<const BaseGeometry> geometry = nullptr);
  // Builds the Laplacian (a unit of its own), factorises for about budget_ms more, then the
  // generators' Schur complement (its solve in pieces too); true when ready.
  bool prepare(double budget_ms);
  bool assembled() const;  // the Laplacian built (prepare's first unit)
  double prepare_progress() const;
  // Other edge weights on the same mesh and loops: factorised again at once, reusing the
  // ordering (cheaper than a new solver).
  void reweight(const std::vector<double>& edge_weight);
  ~PrescribedFieldSolver();
  PrescribedFieldSolver(const PrescribedFieldSolver&) = delete;
  PrescribedFieldSolver& operator=(const PrescribedFieldSolver&) = delete;

  // Throws FieldError (one line, what to fix) for an unknown vertex, a repeated vertex, an
  // index sum other than N chi, a generator id out of range, or N out of range.
  // `holonomy[i]` empty = the smoothest choice for generator i. Holonomies are taken mod N.
  // `target` (one per edge; empty: all 0) makes the objective sum w_e (delta_e - target_e)^2.
  PrescribedField solve(int N, const std::vector<Singularity>& singularities,
                        const std::vector<std::optional<int>>& holonomy = {},
                        const std::vector<double>& target = {}) const;

  // The field (angle 0 on face 0) whose rotation across each edge is `rotation` (canonical
  // direction), integrated over the dual spanning tree; what solve() returns for its rotations.
  RosyField integrate(int N, const std::vector<double>& rotation) const;

  int num_generators() const;
  const std::vector<DualLoop>& generators() const;
  const FaceFrames& frames() const;
  const std::vector<double>& transport() const;
  const std::vector<double>& angle_defects() const;
  // All of the mesh's geometry above (and its corner angles), for sharing with the cover steps.
  const std::shared_ptr<const BaseGeometry>& geometry() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Checks a singularity request against a closed mesh of Euler characteristic chi; throws
// FieldError with a message such as "indices sum to 3/4 but a torus needs 0: add a
// singularity of index -3/4 or remove one of +3/4".
void check_singularity_request(int N, int num_vertices, int chi, const std::vector<Singularity>& singularities);

}  // namespace bcs
