#pragma once
// The morph both inflations share. A region of a realization moves from its rest positions
// to target positions, p(t) = (1 - t) rest + t target; the vertices of a transition ring
// around it follow harmonically; every other vertex stays at rest. The ring's displacement d
// solves K d = 0 (the cotangent Laplacian with the base's weights, cotan_laplacian.h) with
// d = target - rest on the region and d = 0 on the fixed vertices: the one Dirichlet solver
// (dirichlet_solver.h), factorised once per choice of region and ring. Solving for the
// displacement rather than the positions keeps the ring's rest shape, so t = 0 is the rest
// pose. The boundary values are linear in t and so is the solution: the ring at t is t times
// the ring at 1, so set_poses solves once and a frame is rest + t D, one pass over the
// vertices; it is the rest pose bit for bit at t = 0, and on the fixed vertices at every t.
// A new target or rest pose is one back-substitution (set_poses), never a new factorisation.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Sparse>

#include "core/common/enum_names.h"
#include "core/mesh/vec3.h"
#include "core/realize/dirichlet_solver.h"

namespace bcs {

enum class MorphPart : std::uint8_t {
  fixed,       // stays at rest
  transition,  // follows harmonically (the ring H')
  region,      // moves to its target
};
inline constexpr EnumName<MorphPart> kMorphPartNames[] = {
    {MorphPart::fixed, "fixed"}, {MorphPart::transition, "transition"}, {MorphPart::region, "region"}};

class RegionMorph {
 public:
  // `K`: n x n (cover_cotan_laplacian); `part`: per vertex. Throws InternalError for sizes
  // that differ, CoverError (from the solver) for a ring part that touches no held vertex.
  RegionMorph(const Eigen::SparseMatrix<double>& K, std::vector<MorphPart> part, Factorise when = Factorise::now);

  bool prepare(double budget_ms) { return solver_->prepare(budget_ms); }
  double prepare_progress() const { return solver_->prepare_progress(); }
  bool factorised() const { return solver_->ready(); }
  bool posed() const { return !rest_.empty(); }

  // Rest and target positions per vertex (target read on region vertices only). InternalError
  // before the factorisation is done or for sizes that differ.
  void set_poses(std::vector<Vec3> rest, const std::vector<Vec3>& target);

  // p(t), t in [0, 1] (CoverError otherwise; InternalError before set_poses). `out` is resized.
  void positions(double t, std::vector<Vec3>& out) const;

  const std::vector<MorphPart>& parts() const { return part_; }
  const std::vector<Vec3>& rest() const { return rest_; }
  const std::vector<Vec3>& displacement() const { return displacement_; }  // D = p(1) - rest
  int num_transition() const { return solver_->num_free(); }

 private:
  std::vector<MorphPart> part_;
  std::optional<DirichletSolver> solver_;
  std::vector<Vec3> rest_, displacement_;
};

// Per face: region when its three vertices are, fixed when they all are, else transition
// (with no ring, the faces that join the region to the fixed part: a page may hide them to
// show the region on its own).
std::vector<MorphPart> face_parts(const std::vector<std::array<int, 3>>& triangles, const std::vector<MorphPart>& vertex_part);

// One-line CoverError unless t is a number in [0, 1].
void check_morph_time(double t);

}  // namespace bcs
