#pragma once
// Helpers shared by the SceneView sources (scene_view.cpp: state, layout, GPU buffers;
// scene_picking.cpp: fibers, clicks, hover; scene_overlay.cpp: the overlay glyphs).
#include <algorithm>
#include <cstdlib>

#include <glm/glm.hpp>

#include "core/mesh/surface_mesh.h"

namespace bcs::web::scene_detail {

inline glm::vec3 gl(const Vec3& p) { return {float(p.x()), float(p.y()), float(p.z())}; }

// The construction steps shown: the seed, region growing in this many chunks, cut graph,
// essential cut graph, cut open, replicate, then stitching in this many chunks.
constexpr int kGrowthChunks = 12;
constexpr int kStitchChunks = 6;
// Index sign colours (Okabe-Ito): positive vermillion, negative blue.
constexpr glm::vec4 kPositive{0.835f, 0.369f, 0.0f, 1.0f}, kNegative{0.0f, 0.447f, 0.698f, 1.0f};
inline glm::vec4 sign_colour(int k) { return k > 0 ? kPositive : kNegative; }
inline float order_size(int k) { return 9.0f + 4.0f * float(std::min(std::abs(k), 4)); }

}  // namespace bcs::web::scene_detail
