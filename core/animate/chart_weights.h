#pragma once
// Weights for the harmonic charts of the inflations: the cotangent Laplacian of a patch
// (cotan_laplacian.h, on the patch's own positions: the cover's metric, region_patch.h) with
// every edge's weight kept positive. Cotangent weights are negative across edges whose two
// opposite angles add up to more than pi; with positive symmetric weights and a convex
// boundary, Tutte's embedding is one-to-one (Tutte 1963, Floater 2003), so a chart made with
// these never folds. On well-shaped meshes nothing is clamped and the weights are the
// cotangent ones (the most conformal choice).
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

// The sum of an edge's cotangents (its one cotangent on the boundary) is raised to at least
// this (an edge between two equilateral triangles has 1.15).
inline constexpr double kMinChartEdgeWeight = 0.05;

// Per halfedge: the cotangent opposite it, raised so that each edge's sum is >= the minimum
// (its two halves raised alike). For cotan_laplacian(patch, cot). Throws MeshError for a
// degenerate face.
std::vector<double> positive_cotangents(const SurfaceMesh& patch);

}  // namespace bcs
