#pragma once
// The path of a tube: a Bezier curve of any degree (its control points: the opening's centre,
// a point along the opening's normal, the user's via points, a point along the hole's normal,
// the hole's centre), sampled by arc length with rotation-minimising frames (double
// reflection, Wang, Juttler, Zheng and Liu 2008), and a user's stroke filtered into via
// points (paper section 6: strokes drawn on screen become the control points of Bezier
// curves).
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "core/mesh/vec3.h"

namespace bcs {

// de Casteljau; t in [0, 1]. Throws InternalError for no control points.
Vec3 bezier_point(const std::vector<Vec3>& control, double t);

// `samples` + 1 points equally spaced in arc length, each with a unit tangent and an
// orthonormal frame (normal, binormal) with normal x binormal = tangent, rotation-minimising
// from `first_normal` (projected off the first tangent). `length` = cumulative arc length.
struct FramedCurve {
  std::vector<Vec3> point, tangent, normal, binormal;
  std::vector<double> length;
  double total_length() const { return length.empty() ? 0 : length.back(); }
};
FramedCurve framed_bezier(const std::vector<Vec3>& control, int samples, const Vec3& first_normal);

// A stroke (3D points, in drawing order) filtered into at most `max_points` via points:
// repeated points dropped, smoothed (a few passes of neighbour averaging, ends fixed), then
// resampled evenly by arc length. An empty or one-point stroke gives no via points.
std::vector<Vec3> filter_stroke(const std::vector<Vec3>& stroke, int max_points = 6);

// Screen points (pixels, origin top left) unprojected onto the plane through `through` that
// faces the camera: `inverse_view_projection` maps clip space to the world (column vectors).
std::vector<Vec3> unproject_stroke(const std::vector<std::array<double, 2>>& screen, double width, double height,
                                   const Eigen::Matrix4d& inverse_view_projection, const Vec3& through);

}  // namespace bcs
