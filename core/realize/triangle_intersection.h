#pragma once
// Do two closed triangles (boundary included) share a point? Decided exactly with the
// predicates of exact_predicates.h, so touching (a corner on the other's edge or face, an
// edge along the other's face) counts and nothing depends on a tolerance. A degenerate
// triangle (collinear or coincident corners) is the segment or point it spans.
//
// Method: two closed convex sets meet iff an extreme point of their intersection exists,
// and for triangles such a point lies on an edge of one of them; so the triangles meet iff
// an edge of one meets the other (closed segment against closed triangle). Each test first
// rejects by the sides of the planes, then decides crossing lines by the signs of the three
// volumes the line spans with the triangle's edges, and coplanar cases in the coordinate
// plane onto which the triangle projects without degenerating.
#include <array>

#include "core/mesh/vec3.h"

namespace bcs {

using TriangleCorners = std::array<const Vec3*, 3>;

// A coordinate axis (0, 1, 2) whose dropping keeps the triangle non-degenerate (its normal's
// component along the axis is non-zero, exactly), the largest such component first; -1 for a
// degenerate triangle.
int projection_axis(const TriangleCorners& t);

// `s_axis`, `t_axis`: projection_axis of each (callers testing many pairs compute it once).
bool triangles_intersect(const TriangleCorners& s, int s_axis, const TriangleCorners& t, int t_axis);
bool triangles_intersect(const TriangleCorners& s, const TriangleCorners& t);

}  // namespace bcs
