#pragma once
// Principal matching of an N-RoSy field across every interior edge (docs/math.md section 2).
// For edge e with canonical halfedge h (f = face(h) -> g = face(twin(h))):
//   raw rotation d = angle_g - (angle_f + transport[e]), reduced to (-pi, pi];
//   turns = round(d * N / (2 pi))  (half away from zero, so the reverse crossing is exact);
//   rotation = d - 2 pi turns / N, the principal rotation in [-pi/N, pi/N];
//   gap = -turns mod N: direction i of f is matched to direction (i + gap) mod N of g.
// Crossing g -> f negates turns and rotation (gap becomes (N - gap) mod N).
#include <numbers>
#include <vector>

#include "core/field/rosy_field.h"

namespace bcs {

// An angle reduced to (-pi, pi]: std::remainder(a, 2 pi), then -pi taken to pi. Up to 9 rad
// away (the angle differences of fields and transports, |a| < 3 pi) one addition of -+2 pi
// gives the same double (it is exact there, by Sterbenz's lemma, and remainder's quotient is
// -+1), without remainder's cost; wrap_pi_far does the rest.
double wrap_pi_far(double a);
inline double wrap_pi(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > -kPi && a <= kPi) return a;
  if (a > kPi && a <= 9.0) return a - 2 * kPi;
  if (a <= -kPi && a >= -9.0) return a + 2 * kPi;
  return wrap_pi_far(a);
}

struct EdgeMatching {
  int N = 1;
  std::vector<int> turns;        // per edge, canonical direction; 0 on boundary edges
  std::vector<double> rotation;  // per edge, principal rotation (radians), canonical direction
  std::vector<int> gap;          // per edge, in 0..N-1, canonical direction

  // The same quantities for crossing halfedge h from face(h) into face(twin(h)).
  int crossing_turns(const SurfaceMesh& m, int h) const;
  double crossing_rotation(const SurfaceMesh& m, int h) const;
  int crossing_gap(const SurfaceMesh& m, int h) const;
};

EdgeMatching principal_matching(const SurfaceMesh& mesh, const std::vector<double>& transport,
                                const RosyField& field);

// Largest |principal rotation| divided by pi/N: a field reads back with principal matching
// (is representable) when this is below 1 - kRepresentabilityMargin * N / pi.
double max_rotation_over_bound(const EdgeMatching& matching);
constexpr double kRepresentabilityMargin = 1e-6;  // radians (docs/math.md section 2)
bool is_representable(const EdgeMatching& matching);

}  // namespace bcs
