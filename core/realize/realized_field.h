#pragma once
// The lifted field (the N = 1 field a cover carries: on each cover face its direction of the
// base's N-RoSy field) on a realization, pushed forward onto each realized face as the cover
// check does for moved positions (core/cover/lifted_field.h): it turns with a turned layer
// and shears with a smoothed face, the field the realized surface really carries.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/field/face_frames.h"
#include "core/field/rosy_field.h"

namespace bcs {

// Angles in face_frames(realized); `realized` has the cover's connectivity. Throws MeshError
// for a degenerate realized or base face (no tangent plane).
RosyField realized_lifted_field(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                const SurfaceMesh& realized);
// Per cover vertex: the index of that field measured on the realized geometry (principal
// matching with the realized transport and angle defects); it must be
// (k - N) / gcd(k, N) + 1 over a base vertex of index k / N, as on the colocated cover.
std::vector<int> realized_lifted_indices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                         const SurfaceMesh& realized);

// The same in parts (the frames, the lifted field, the transport, the angle defects, the
// matching and indices; each about a fifth of the whole), for a caller that spreads it over
// frames: step(budget_ms) runs parts for about budget_ms, at least one. The arguments are
// kept by reference and must outlive it. step() throws as realized_lifted_indices; true
// once indices() is ready.
class SteppedLiftedIndices {
 public:
  SteppedLiftedIndices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                       const SurfaceMesh& realized);
  bool step(double budget_ms);
  bool done() const { return part_ == Part::done; }
  const std::vector<int>& indices() const { return indices_; }
  const char* next_part() const;  // "the transport"

 private:
  enum class Part { frames, field, transport, defects, index, done };
  const BranchedCover& cover_;
  const SurfaceMesh& base_;
  const RosyField& field_;
  const SurfaceMesh& realized_;
  void run(Part part);
  Part part_ = Part::frames;
  FaceFrames base_frames_, frames_;
  RosyField lifted_;
  std::vector<double> transport_, defects_;
  std::vector<int> indices_;
};

}  // namespace bcs
