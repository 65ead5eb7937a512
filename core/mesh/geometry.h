#pragma once
// Intrinsic and extrinsic geometry of a SurfaceMesh: free functions, radians, unit normals.
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

Vec3 face_normal(const SurfaceMesh& m, int f);        // unit; zero vector for a degenerate face
double face_area(const SurfaceMesh& m, int f);
Vec3 face_centroid(const SurfaceMesh& m, int f);
Vec3 halfedge_vector(const SurfaceMesh& m, int h);    // head - tail
// Interior angle of face(h) at tail(h), in [0, pi].
double corner_angle(const SurfaceMesh& m, int h);
// 2*pi (interior) or pi (boundary) minus the sum of corner angles at v: the discrete
// Gaussian curvature. Sums to 2*pi*chi over a closed mesh (Gauss-Bonnet).
double angle_defect(const SurfaceMesh& m, int v);
std::vector<double> angle_defects(const SurfaceMesh& m);
// Per-vertex normals, area-and-angle weighted, unit length (for shading).
std::vector<Vec3> vertex_normals(const SurfaceMesh& m);
// Axis-aligned bounding box diagonal length (0 for an empty mesh).
double bounding_box_diagonal(const std::vector<Vec3>& positions);
double mean_edge_length(const SurfaceMesh& m);

}  // namespace bcs
