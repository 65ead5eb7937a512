#pragma once
// Where a user puts one cover layer: a similarity about the surface's centre. Applied as
// p -> centre + translate + R (scale (p - centre)), R = Rz Ry Rx (turns about x, then y, then z,
// in degrees). The scene stores one per layer (missing = identity); realizations and the
// web view place layers with it, so the same numbers mean the same picture everywhere.
#include <array>

#include "core/mesh/vec3.h"

namespace bcs {

struct LayerTransform {
  std::array<double, 3> translate{0, 0, 0};
  std::array<double, 3> rotate_deg{0, 0, 0};  // about x, y, z, applied in that order
  double scale = 1;
  bool is_identity() const;
  bool operator==(const LayerTransform&) const = default;
};

// The rotation part R (orthonormal).
Eigen::Matrix3d layer_rotation(const LayerTransform& t);
Vec3 apply_layer_transform(const LayerTransform& t, const Vec3& centre, const Vec3& p);
// The same with `rotation` = layer_rotation(t) given, for a caller placing many points.
Vec3 apply_layer_transform(const LayerTransform& t, const Eigen::Matrix3d& rotation, const Vec3& centre, const Vec3& p);
// The transform with rotation part `rotation` (orthonormal, det 1; its angles recovered for
// R = Rz Ry Rx, about x taken as 0 at the poles of the y turn), `translate` and `scale`.
LayerTransform layer_transform_of(const Eigen::Matrix3d& rotation, const Vec3& translate, double scale = 1);

}  // namespace bcs
