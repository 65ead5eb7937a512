#include "web/scene/cover_stroke.h"

namespace bcs::web {

bool CoverStroke::add(glm::vec2 at, glm::vec3 at_world, float min_step) {
  if (!points.empty() && glm::length(at - points.back()) < min_step) return false;
  points.push_back(at);
  world.push_back(at_world);
  return true;
}

float CoverStroke::length() const {
  float out = 0;
  for (size_t i = 1; i < points.size(); ++i) out += glm::length(points[i] - points[i - 1]);
  return out;
}

bool inside_polygon(const std::vector<glm::vec2>& poly, glm::vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const glm::vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

}  // namespace bcs::web
