#pragma once
// Core vectors (Eigen, double) as the GLM floats the GPU and the camera use.
#include <glm/glm.hpp>

#include "core/mesh/vec3.h"

namespace bcs::web {

inline glm::vec3 to_glm(const Vec3& p) { return {float(p.x()), float(p.y()), float(p.z())}; }

}  // namespace bcs::web
