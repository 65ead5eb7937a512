#pragma once
// What every surface render pass draws: a list of SurfaceLayers (the scene's drawn surfaces:
// the cover base and each cover layer, each with its own GpuMesh, model matrix and colour; or
// the bare shell's copies of one surface) seen through one FrameView.
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "web/render/gl_objects.h"
#include "web/render/gpu_mesh.h"

namespace bcs::web {

struct FrameView {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec3 up_view{0, 1, 0};  // the scene's up axis in view space
  int width = 1, height = 1;   // framebuffer pixels
  float pixel_ratio = 1.0f;    // framebuffer pixels per CSS pixel
};

struct SurfaceLayer {
  const GpuMesh* mesh = nullptr;
  glm::mat4 model{1.0f};
  glm::vec3 colour{0.8f};  // sRGB in [0,1]
  float opacity = 1.0f;    // used by translucent passes only
  int id = 0;              // reported by picking
  int highlight_face = -1; // drawn in the highlight colour (the picked face)
};

struct SurfaceStyle {
  bool wireframe = false;
  bool silhouette = true;
  float silhouette_width = 1.5f;               // CSS pixels
  glm::vec3 wire_colour{0.08f, 0.09f, 0.11f};  // sRGB
  float wire_width = 1.0f;                     // CSS pixels
};

glm::vec3 linear_from_srgb(const glm::vec3& c);

// Sets the uniforms of shaders/surface.vert.glsl, lighting.glsl and wireframe.glsl (and
// u_colour) on `program`, which must be in use.
void set_surface_uniforms(const GlProgram& program, const FrameView& view, const SurfaceLayer& layer,
                          const SurfaceStyle& style);
// Draws each layer that has a mesh with `program` (in use): its surface uniforms, then
// `per_layer` for a pass's own (the pick pass's layer id).
void draw_surface_layers(const GlProgram& program, const std::vector<SurfaceLayer>& layers, const FrameView& view,
                         const SurfaceStyle& style, const std::function<void(const SurfaceLayer&)>& per_layer = {});
// The GL state opaque surfaces are drawn in: depth test LESS with writes, two-sided, no blending.
void set_opaque_depth_state();

}  // namespace bcs::web
