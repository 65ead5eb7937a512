#pragma once
// Exact orientation predicates on double coordinates: the sign of a determinant, never
// wrong, whatever the rounding. A floating-point evaluation decides when its error bound
// (Shewchuk 1997, "Adaptive precision floating-point arithmetic and fast robust geometric
// predicates", bounds A of orient2d and orient3d) says its sign is certain; otherwise the
// determinant is evaluated exactly with floating-point expansions (sums of doubles whose
// components do not overlap, grown with Knuth's two-sum and products split exactly with
// fma). Inputs must be finite and small enough that products do not overflow (|x| < 1e150).
#include "core/mesh/vec3.h"

namespace bcs {

// Sign of (b - a) x (c - a) in 2D: +1 when a, b, c turn counter-clockwise, 0 when collinear.
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);
// Sign of (b - a) . ((c - a) x (d - a)): +1 when d lies on the side the normal
// (b - a) x (c - a) points to, 0 when the four points are coplanar.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// The same, always through the exact path (for tests of the filter).
int orient2d_exact(double ax, double ay, double bx, double by, double cx, double cy);
int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace bcs
