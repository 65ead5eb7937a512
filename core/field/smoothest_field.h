#pragma once
// The globally smoothest N-RoSy field (Knoeppel, Crane, Pinkall, Schroeder 2013): with the
// power representation z_f = exp(i N angle_f), minimise sum over interior edges of
// |z_g - exp(i N transport) z_f|^2 subject to sum area_f |z_f|^2 = 1, i.e. the smallest
// eigenvector of the face connection Laplacian, by inverse iteration on one sparse complex
// LDLT factorisation. Singularities fall wherever the optimum puts them.
#include "core/field/rosy_field.h"

namespace bcs {

struct SmoothestFieldStats {
  int iterations = 0;
  double eigenvalue = 0;  // Rayleigh quotient of the result
};

RosyField smoothest_field(const SurfaceMesh& mesh, const FaceFrames& frames, const std::vector<double>& transport,
                          int N, SmoothestFieldStats* stats = nullptr);

}  // namespace bcs
