#include "core/animate/target_surfaces.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bcs {

SurfaceFrame surface_frame(const Vec3& centre, const Vec3& axis, const Vec3& towards, double spin_deg) {
  SurfaceFrame f;
  f.centre = centre;
  f.axis = axis.normalized();
  Vec3 u = towards - towards.dot(f.axis) * f.axis;
  if (!(u.norm() > 1e-9 * (towards.norm() + 1e-300))) {
    // Any perpendicular: the coordinate axis least along the axis, made perpendicular.
    Eigen::Index i = 0;
    f.axis.cwiseAbs().minCoeff(&i);
    u = Vec3::Unit(i) - f.axis[i] * f.axis;
  }
  u.normalize();
  const Eigen::AngleAxisd spin(spin_deg * std::numbers::pi / 180, f.axis);
  f.u = spin * u;
  f.v = f.axis.cross(f.u);
  return f;
}

Vec3 hemisphere_point(const SurfaceFrame& f, double radius, const Eigen::Vector2d& q) {
  const double rho = std::min(q.norm(), 1.0), colatitude = 0.5 * std::numbers::pi * rho;
  const Vec3 along = rho > 0 ? Vec3((q.x() * f.u + q.y() * f.v) / q.norm()) : f.u;
  return f.centre + radius * (std::sin(colatitude) * along + std::cos(colatitude) * f.axis);
}

Vec3 half_torus_point(const SurfaceFrame& f, double major, double minor, double x, double y) {
  const double around = 2 * std::numbers::pi * y, over = std::numbers::pi * (1 - x);
  const Vec3 out = std::cos(around) * f.u + std::sin(around) * f.v;
  return f.centre + (major + minor * std::cos(over)) * out + minor * std::sin(over) * f.axis;
}

double hemisphere_distance(const SurfaceFrame& f, double radius, const Vec3& p) {
  const Vec3 d = p - f.centre;
  const double height = d.dot(f.axis);
  if (height >= 0) return std::abs(d.norm() - radius);
  const Vec3 flat = d - height * f.axis;  // below: to the nearest point of the rim circle
  const double r = flat.norm();
  return std::hypot(r - radius, height);
}

double half_torus_distance(const SurfaceFrame& f, double major, double minor, const Vec3& p) {
  const Vec3 d = p - f.centre;
  const double height = d.dot(f.axis), r = (d - height * f.axis).norm();
  if (height >= 0) return std::abs(std::hypot(r - major, height) - minor);
  // Below the plane: to the nearer rim (inner or outer equator).
  return std::min(std::hypot(r - (major - minor), height), std::hypot(r - (major + minor), height));
}

}  // namespace bcs
