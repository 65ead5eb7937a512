#pragma once
// The 3D vector type of the core (double precision; positions, normals, tangent vectors).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace bcs {
using Vec3 = Eigen::Vector3d;
}
