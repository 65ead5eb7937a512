#include "core/realize/layer_transform.h"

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
  return centre + Vec3(t.translate[0], t.translate[1], t.translate[2]) + layer_rotation(t) * (t.scale * (p - centre));
}

}  // namespace bcs
