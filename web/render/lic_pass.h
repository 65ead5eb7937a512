#pragma once
// Line integral convolution of a field on surfaces, in screen space with object-space noise:
//  1. G-buffer: the layers' field frames projected to the screen and their surface noise
//     (shaders/lic_gbuffer.*.glsl) into two RGBA8 targets with depth;
//  2. convolution: noise integrated along the streamlines of every pixel with a moving
//     sawtooth kernel (shaders/lic_convolve.frag.glsl: all N directions, flow animated);
//  3. composite: the layers shaded as usual with the LIC streaks in their colour, into
//     framebuffer 0 (shaders/lic_surface.frag.glsl), depth-tested (the caller cleared it).
// Opaque only. RGBA8 targets, so it runs wherever WebGL2 does (no float extensions).
#include <vector>

#include "web/render/lic_mesh.h"
#include "web/render/render_layer.h"

namespace bcs::web {

// A layer with its field (`mesh`), or without one (`plain`: drawn shaded, hiding what is behind).
struct LicLayer {
  const LicMesh* mesh = nullptr;
  const GpuMesh* plain = nullptr;  // used when mesh is null
  glm::mat4 model{1.0f};
  glm::vec3 colour{0.8f};  // sRGB
};

struct LicParams {
  float half_length = 16;  // streamline half-length, CSS pixels
  float period = 8;        // sawtooth period along the streamline, CSS pixels
  float phase = 0;         // [0, 1): time * speed / period, wrapped
  float contrast = 3;      // stretch of the convolved noise around its mean
  float strength = 1;      // 0: plain shading ... 1: full streaks
  int max_families = 4;    // line families shown at most (see lic_convolve.frag.glsl)
};

class LicPass {
 public:
  LicPass();  // compiles the programs (needs a current WebGL2 context)

  void draw(const std::vector<LicLayer>& layers, const FrameView& view, const SurfaceStyle& style,
            const LicParams& params);

 private:
  void resize(int width, int height);

  GlProgram gbuffer_, convolve_, composite_;
  int width_ = 0, height_ = 0;
  GlTexture basis_, noise_, depth_, lic_;
  GlFramebuffer gbuffer_fb_, lic_fb_;
};

}  // namespace bcs::web
