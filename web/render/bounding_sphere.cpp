#include "web/render/bounding_sphere.h"

#include <algorithm>

namespace bcs::web {

BoundingSphere bounding_sphere(const std::vector<Vec3>& points) {
  BoundingSphere b;
  if (points.empty()) return b;
  Vec3 lo = points[0], hi = lo;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 c = 0.5 * (lo + hi);
  double r = 0;
  for (const auto& p : points) r = std::max(r, (p - c).norm());
  b.centre = glm::vec3(c.x(), c.y(), c.z());
  b.radius = r > 0 ? static_cast<float>(r) : 1.0f;
  return b;
}

BoundingSphere bounding_sphere(const SurfaceMesh& mesh) { return bounding_sphere(mesh.positions()); }

}  // namespace bcs::web
