#pragma once
// The loop round a ramification point p on the cover and its shadow on the base (lesson 3,
// "going once round p on the cover goes e times round its base vertex"). The loop is the
// circle |z| = radius of the inflation's disk chart of R (disk_parametrisation.h) pulled back
// to the cover: a simple closed curve round p, and on the hemisphere at t = 1 a circle of
// latitude, since the azimuthal equidistant map keeps |z|. Its shadow (the covering map of
// it) winds e times round p's base vertex, once per sheet it passes through; that winding is
// measured here, not assumed, so a lesson's claim about it is a check.
//
// The winding is measured in the tangent plane at the base vertex (its area-weighted normal):
// the shadow of R is a small neighbourhood of the vertex, a graph over that plane, so the
// projected shadow keeps away from the vertex; InternalError if a projected point comes within
// 1e-9 of the region's size of it (the winding would then be meaningless).
#include <vector>

#include "core/animate/ramification_inflation.h"

namespace bcs {

inline constexpr double kLoopChartRadius = 0.6;  // |z| of the loop in R's unit-disk chart
inline constexpr int kLoopSamples = 360;         // points on the loop, evenly spaced in the chart's angle

struct RamificationLoop {
  int vertex = -1, base_vertex = -1, e = 1;  // p, its base vertex, its ramification index
  // Per sample, counter-clockwise seen from the normals (the chart's orientation), the first
  // sample at chart angle 0; the loop closes from the last sample back to the first.
  std::vector<int> face;            // the cover face holding it
  std::vector<Vec3> bary;           // its barycentric coordinates (corners 0, 1, 2 of that face)
  std::vector<double> turns_until;  // how many times the shadow has gone round the base vertex from sample 0 to here
  double turns = 0;                 // the whole loop: measured, must be e
};

// The loop of a ready inflation (Inflation::ready(); InternalError otherwise) of `cover` with
// base `base`. Throws CoverError for a radius outside (0, 1) or fewer than 8 samples.
RamificationLoop ramification_loop(const BranchedCover& cover, const SurfaceMesh& base,
                                   const RamificationInflation& inflation, double radius = kLoopChartRadius,
                                   int samples = kLoopSamples);

// The loop's samples at `positions` (per cover vertex: any realization, an inflation frame).
std::vector<Vec3> loop_points(const RamificationLoop& loop, const SurfaceMesh& cover_mesh, const std::vector<Vec3>& positions);
// Its shadow: the same barycentric points on the base faces below.
std::vector<Vec3> loop_shadow(const RamificationLoop& loop, const BranchedCover& cover, const SurfaceMesh& base);
// How far round the shadow has gone at `at` in [0, 1] of the loop (0: sample 0, 1: closed),
// interpolated between samples: from 0 to loop.turns.
double loop_turns_at(const RamificationLoop& loop, double at);

}  // namespace bcs
