#pragma once
// A surface with a field on the GPU, for line integral convolution (web/render/lic_pass.h): one
// vertex per face corner with position (location 0) and smooth normal (1), as GpuMesh and
// shaders/surface.vert.glsl expect, plus the face's field frame: u (2), the unit vector of
// direction 0, and w = n x u (3), so that direction j of an N-RoSy is
// cos(2 pi j / N) u + sin(2 pi j / N) w. N = 1 is an ordinary vector field (a cover's lift).
// The same class serves the base (its N-RoSy) and the cover (per cover face the direction it
// carries, N = 1).
#include <vector>

#include "core/mesh/surface_mesh.h"
#include "web/render/gl_objects.h"
#include "web/render/gpu_mesh.h"

namespace bcs::web {

// The G-buffer stores N in 8 bits (shaders/lic_gbuffer.frag.glsl).
constexpr int kMaxLicN = 255;

class LicMesh {
 public:
  // `face_vectors`: one tangent vector per face (e.g. rosy_vectors); it is projected onto the
  // face plane and normalised. Throws bcs::Error when the counts differ, N < 1, or a vector
  // has no tangent part, or
  // N > kMaxLicN. Needs a current WebGL2 context.
  LicMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N);

  void draw() const;  // binds its vertex array; the caller has set program and uniforms
  int N() const { return n_; }
  int num_faces() const { return num_faces_; }
  const BoundingSphere& bounds() const { return bounds_; }

 private:
  GlVertexArray vao_;
  GlBuffer vbo_;
  int num_faces_ = 0;
  int n_ = 1;
  BoundingSphere bounds_;
};

}  // namespace bcs::web
