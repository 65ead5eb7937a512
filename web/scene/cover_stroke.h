#pragma once
// A stroke drawn on the screen over the cover (no GL): with the "reroute tube" tool the new
// path of one tube (drawn from a press on it; on release it becomes 3D points on the plane
// through the pressed point facing the camera, then the tube's via points, paper section 6),
// with the "select handles" tool a lasso (the faces whose centroids project inside it are
// selected). Points are CSS pixels from the canvas's top-left corner.
#include <vector>

#include <glm/glm.hpp>

namespace bcs::web {

enum class StrokeKind { none, tube, lasso };

struct CoverStroke {
  StrokeKind kind = StrokeKind::none;
  int component = -1, layer = -1;  // tube: which one
  glm::vec3 through{0.0f};         // tube: the pressed point (world), where the stroke's plane passes
  std::vector<glm::vec2> points;
  std::vector<glm::vec3> world;  // the points in the world, where the overlay draws them

  bool active() const { return kind != StrokeKind::none; }
  void begin(StrokeKind k, glm::vec2 at, glm::vec3 at_world) { kind = k, points = {at}, world = {at_world}; }
  // Adds a point unless it is within `min_step` pixels of the last one; returns whether it did.
  bool add(glm::vec2 at, glm::vec3 at_world, float min_step = 2.0f);
  float length() const;  // in pixels, along the points
  void clear() { *this = {}; }
};

// Whether `p` lies inside the closed polygon `polygon` (even-odd rule).
bool inside_polygon(const std::vector<glm::vec2>& polygon, glm::vec2 p);

}  // namespace bcs::web
