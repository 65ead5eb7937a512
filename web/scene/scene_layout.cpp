#include "web/scene/scene_layout.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace bcs::web {

glm::mat4 SceneLayout::model(int id, const BoundingSphere& b, int N) const {
  constexpr float kDefaultYaw = 0.6f;  // camera.h's default azimuth
  const float d = 2.0f * b.radius;
  const glm::vec3 across = arrangement == Arrangement::side_by_side
                               ? 0.65f * d * glm::vec3(-std::sin(kDefaultYaw), std::cos(kDefaultYaw), 0.0f)
                               : glm::vec3(0.0f);
  if (id == 0) return glm::translate(glm::mat4(1.0f), -across);
  if (layers.realized) return glm::translate(glm::mat4(1.0f), across);
  const int l = id - 1;
  const float spread = static_cast<float>((layers.realization == RealizationMode::stacked ? 1.0 : 0.0) + layers.explode);
  const glm::vec3 offset = across + glm::vec3(0, 0, (l - 0.5f * (N - 1)) * 0.75f * d * spread);
  glm::mat4 m = glm::translate(glm::mat4(1.0f), offset + b.centre);
  if (l < static_cast<int>(layers.transforms.size())) {
    const LayerTransform& t = layers.transforms[l];
    m = glm::translate(m, glm::vec3(t.translate[0], t.translate[1], t.translate[2]));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[2])), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[1])), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(float(t.rotate_deg[0])), glm::vec3(1, 0, 0));
    m = glm::scale(m, glm::vec3(float(t.scale)));
  }
  return glm::translate(m, -b.centre);
}

BoundingSphere SceneLayout::bounds(const BoundingSphere& b, int N) const {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (int id = 0; id <= N; ++id) {
    const glm::mat4 m = model(id, b, N);
    const glm::vec3 c = glm::vec3(m * glm::vec4(b.centre, 1.0f));
    const float s = glm::length(glm::vec3(m[0]));
    lo = glm::min(lo, c - glm::vec3(b.radius * s));
    hi = glm::max(hi, c + glm::vec3(b.radius * s));
  }
  return {0.5f * (lo + hi), 0.5f * glm::length(hi - lo)};
}

}  // namespace bcs::web
