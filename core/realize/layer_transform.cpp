#include "core/realize/layer_transform.h"

#include <cmath>
#include <numbers>

namespace bcs {

bool LayerTransform::is_identity() const {
  return translate == std::array<double, 3>{0, 0, 0} && rotate_deg == std::array<double, 3>{0, 0, 0} && scale == 1;
}

Eigen::Matrix3d layer_rotation(const LayerTransform& t) {
  const double k = std::numbers::pi / 180;
  const Eigen::AngleAxisd rx(k * t.rotate_deg[0], Vec3::UnitX()), ry(k * t.rotate_deg[1], Vec3::UnitY()),
      rz(k * t.rotate_deg[2], Vec3::UnitZ());
  return (rz * ry * rx).toRotationMatrix();
}

Vec3 apply_layer_transform(const LayerTransform& t, const Vec3& centre, const Vec3& p) {
  return apply_layer_transform(t, layer_rotation(t), centre, p);
}

Vec3 apply_layer_transform(const LayerTransform& t, const Eigen::Matrix3d& rotation, const Vec3& centre, const Vec3& p) {
  return centre + Vec3(t.translate[0], t.translate[1], t.translate[2]) + rotation * (t.scale * (p - centre));
}

LayerTransform layer_transform_of(const Eigen::Matrix3d& R, const Vec3& translate, double scale) {
  const double k = 180 / std::numbers::pi;
  LayerTransform t;
  t.translate = {translate.x(), translate.y(), translate.z()};
  t.scale = scale;
  const double cy = std::hypot(R(0, 0), R(1, 0));  // |cos| of the turn about y
  if (cy < 1e-9) {  // at a pole of the y turn only the difference of the other two counts
    t.rotate_deg = {0, k * std::atan2(-R(2, 0), cy), k * std::atan2(-R(0, 1), R(1, 1))};
  } else {
    t.rotate_deg = {k * std::atan2(R(2, 1), R(2, 2)), k * std::atan2(-R(2, 0), cy), k * std::atan2(R(1, 0), R(0, 0))};
  }
  return t;
}

}  // namespace bcs
