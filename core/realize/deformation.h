#pragma once
// Deformation of a realization by handles (paper section 6, after Sumner and Popovic's
// deformation transfer, 2004): the user moves a few sets of cover triangles rigidly, and
// every other triangle keeps its affine shape relative to the rest pose as far as it can.
//
// Energy, over positions x of the cover's vertices, with the handles' vertices held at their
// rigid targets:
//   E(x) = sum_f A_f |grad x_f - R_f grad X_f|^2 + (follow / rho^2) sum_i m_i |x_i - y_i|^2
//  - grad on face f is taken in its base face (areas A_f, masses m_i = a third of the
//    adjacent areas, and the Laplacian all from the base, cotan_laplacian.h): the cover's
//    own metric, so the energy is defined whatever the rest pose X looks like; on a layer
//    placed by a similarity it is deformation transfer's energy up to that layer's scale^2;
//  - R_f: the handles' rotations blended per face with weights w_h (Shepard weights
//    1/d_h^4 on the edge-path distance d_h to each handle, normalised: 1 on a handle, 0 on
//    the others), so a region turns with the handle nearest to it;
//  - y_i: the handles' rigid motions blended with the same weights (linear blend skinning),
//    and rho the base's bounding radius. The second term is what carries translations:
//    with gradients alone a moved handle of one triangle would only pull a spike out of the
//    surface (a point constraint has no capacity for the Dirichlet energy in 2D), and
//    harmonic weights from small handles are nearly constant away from them for the same
//    reason, which is why the weights are distance-based. `follow` sets how firmly regions
//    follow their handle (0: gradients only).
// The system (K + follow / rho^2 M) on the free vertices is factorised once per handle set
// (DirichletSolver, stepped if asked); deform() per motion is a back-substitution.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/cover/branched_cover.h"
#include "core/realize/dirichlet_solver.h"

namespace bcs {

// A handle's rigid motion: turn about the handle's centroid (the mean of its vertices' rest
// positions) by rotate_deg (about x, then y, then z, as LayerTransform), then translate.
struct HandleMotion {
  std::array<double, 3> translate{0, 0, 0};
  std::array<double, 3> rotate_deg{0, 0, 0};
  bool operator==(const HandleMotion&) const = default;
};

inline constexpr double kDefaultHandleFollow = 4.0;

class Deformation {
 public:
  // `rest`: positions per cover vertex (a realization); `handles`: cover face ids per handle.
  // Throws CoverError for no handle, an empty handle, a face id out of range, two handles
  // sharing a vertex, a cover component without a handle, or `follow` < 0.
  Deformation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
              std::vector<std::vector<int>> handles, Factorise when = Factorise::now,
              double follow = kDefaultHandleFollow);

  bool prepare(double budget_ms) { return solver_->prepare(budget_ms); }
  double prepare_progress() const { return solver_->prepare_progress(); }
  bool ready() const { return solver_->ready(); }

  int num_handles() const { return static_cast<int>(handles_.size()); }
  const std::vector<std::vector<int>>& handles() const { return handles_; }
  const Vec3& centroid(int handle) const { return centroid_[handle]; }
  const std::vector<Vec3>& rest() const { return rest_; }

  // One motion per handle (CoverError otherwise); all identity gives the rest pose back.
  // InternalError before prepare() finished.
  std::vector<Vec3> deform(const std::vector<HandleMotion>& motions) const;
  // The same from another rest pose of the same cover (a layer moved since): the handles,
  // weights and factorisation do not depend on the rest pose, so nothing is refactorised;
  // centroids are those of `rest`.
  std::vector<Vec3> deform(const std::vector<HandleMotion>& motions, const std::vector<Vec3>& rest) const;

 private:
  void find_weights(const BranchedCover& cover, const SurfaceMesh& base);
  void face_terms(const BranchedCover& cover, const SurfaceMesh& base);
  std::vector<Vec3> centroids(const std::vector<Vec3>& rest) const;

  std::vector<Vec3> rest_;
  std::vector<std::vector<int>> handles_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> handle_of_;    // per vertex: its handle, -1 if free
  std::vector<Vec3> centroid_;    // per handle
  Eigen::MatrixXd weight_;        // vertices x handles (rows sum to 1)
  std::vector<double> mass_;      // per vertex, times follow / rho^2
  std::vector<std::array<double, 9>> stiffness_;  // per face, 3 i + j: A_f (grad phi_j . grad phi_i) in its base face
  std::optional<DirichletSolver> solver_;
};

// Section 6's seed triangles: per layer (and per component of the base) one handle, the
// cover face over the base face farthest in dual steps from the singular vertices
// (dual_distance_to_singularities; ties to the smaller id, the first face without any).
std::vector<std::vector<int>> default_deformation_handles(const BranchedCover& cover, const SurfaceMesh& base);

}  // namespace bcs
