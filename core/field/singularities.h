#pragma once
// Exact singularity indices of an N-RoSy field. The index of an interior vertex v is
// I(v) = (sum of principal rotations crossing the edges around v counter-clockwise + K(v)) / 2pi,
// K the angle defect; k_v = N I(v) is an integer, computed exactly as N*m - sum(turns)
// where m = (K + sum of raw rotations) / 2pi must be an integer up to rounding (checked).
// Boundary vertices get k = 0.
#include <vector>

#include "core/field/matching.h"

namespace bcs {

struct Singularity {
  int vertex;
  int k;  // index = k / N
  friend bool operator==(const Singularity&, const Singularity&) = default;
};

// k_v for every vertex. Throws InternalError if a vertex's loop does not close (a bug) or
// if Poincare-Hopf (sum k_v = N chi) fails on a closed mesh.
std::vector<int> vertex_index_k(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                const std::vector<double>& angle_defects);
// The vertices with k != 0, in vertex order.
std::vector<Singularity> singularities(const std::vector<int>& k);
// "k/N" reduced: "1/4", "-1/2", and "2" for k = 2N.
std::string index_string(int k, int N);

}  // namespace bcs
