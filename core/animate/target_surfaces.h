#pragma once
// The shapes the inflations morph into, and where a chart point goes on them.
//  - Hemisphere: the unit disk onto the half of a sphere on the axis side of its centre, by
//    the azimuthal equidistant map: a point at distance rho from 0 goes to the colatitude
//    rho * 90 degrees, so 0 goes to the pole and the unit circle to the equator. Seen from
//    outside, the disk's counter-clockwise turn is the sphere's, so a chart with the surface's
//    orientation gives outward normals.
//  - Half torus: the half of a torus above the plane of its centre circle (radius `major`,
//    tube radius `minor`, inner equator major - minor, outer major + minor). The chart
//    rectangle [0, 1] x [0, 1) goes there with x from the inner equator (x = 0) over the top
//    to the outer one (x = 1) and y once round the axis, counter-clockwise about it; a chart
//    whose (x, y) has the surface's orientation again gives outward normals.
// A frame is a centre, a unit axis and two unit directions u, v with u x v = axis.
#include <Eigen/Dense>

#include "core/mesh/vec3.h"

namespace bcs {

struct SurfaceFrame {
  Vec3 centre{0, 0, 0};
  Vec3 axis{0, 0, 1}, u{1, 0, 0}, v{0, 1, 0};
};

// A frame about `axis` (non-zero) whose u is `towards` made perpendicular to the axis (any
// perpendicular if it is parallel), turned by spin_deg about the axis.
SurfaceFrame surface_frame(const Vec3& centre, const Vec3& axis, const Vec3& towards, double spin_deg);

Vec3 hemisphere_point(const SurfaceFrame& frame, double radius, const Eigen::Vector2d& disk_point);
Vec3 half_torus_point(const SurfaceFrame& frame, double major, double minor, double x, double y);

// Distance from p to the surfaces (the closed half: a point below the plane is measured to
// the rim), for checks.
double hemisphere_distance(const SurfaceFrame& frame, double radius, const Vec3& p);
double half_torus_distance(const SurfaceFrame& frame, double major, double minor, const Vec3& p);

}  // namespace bcs
