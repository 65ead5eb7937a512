#pragma once
// A surface with a field on the GPU, for line integral convolution (web/render/lic_pass.h): a
// GpuMesh whose corners carry, after position (location 0) and smooth normal (1), the face's
// field frame: u (2), the unit vector of direction 0, and w = n x u (3), so that direction j
// of an N-RoSy is cos(2 pi j / N) u + sin(2 pi j / N) w. N = 1 is an ordinary vector field. The
// same class serves the base (its N-RoSy) and each cover layer (per face the direction it
// carries, N = 1).
#include <vector>

#include "core/mesh/surface_mesh.h"
#include "web/render/gpu_mesh.h"

namespace bcs::web {

// The G-buffer stores N in 8 bits (shaders/lic_gbuffer.frag.glsl).
constexpr int kMaxLicN = 255;

class LicMesh {
 public:
  // `face_vectors`: one tangent vector per face (e.g. rosy_vectors); it is projected onto the
  // face plane and normalised. Throws bcs::Error when the counts differ, when N < 1 or
  // N > kMaxLicN, or when a vector has no tangent part. Needs a current WebGL2 context.
  LicMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& face_vectors, int N);

  void draw() const { gpu_.draw(); }  // binds its vertex array; the caller has set program and uniforms
  int N() const { return n_; }
  int num_faces() const { return gpu_.num_faces(); }
  const BoundingSphere& bounds() const { return gpu_.bounds(); }

 private:
  GpuMesh gpu_;
  int n_ = 1;
};

}  // namespace bcs::web
