#pragma once
// A surface uploaded for drawing: one vertex per face corner, float32 vec3 attributes
// interleaved (location 0 position, 1 smooth normal, then whatever the caller adds: LicMesh
// its field frame), drawn with glDrawArrays(GL_TRIANGLES). Corner expansion is what lets the
// shaders derive barycentrics and face ids from gl_VertexID (shaders/surface.vert.glsl).
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/surface_mesh.h"
#include "web/render/bounding_sphere.h"
#include "web/render/gl_objects.h"

namespace bcs::web {

class GpuMesh {
 public:
  GpuMesh() = default;
  // Uploads `mesh` with vertex normals from core (vertex_normals). Needs a current context.
  explicit GpuMesh(const SurfaceMesh& mesh);
  // Faces first_face .. first_face + num_faces - 1 only (one layer of a cover, whose face ids
  // are layer-major), each vertex v at positions[v] with normals[v] (one per vertex of
  // `mesh`: its own positions, or a realization's); drawn face ids start at 0; bounds() is
  // the sphere around every position given.
  GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals, int first_face,
          int num_faces);
  // The faces listed only, in that order (drawn face i is faces[i]), as above otherwise.
  GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
          const std::vector<int>& faces);
  // The one upload path: `corners` holds 3 x num_faces vertices of `attributes` vec3 each.
  GpuMesh(const std::vector<float>& corners, int attributes, const BoundingSphere& bounds);

  void draw() const;  // binds its vertex array; the caller has set program and uniforms
  int num_faces() const { return num_faces_; }
  const BoundingSphere& bounds() const { return bounds_; }

 private:
  GlVertexArray vao_;
  GlBuffer vbo_;
  int num_faces_ = 0;
  BoundingSphere bounds_;
};

// Appends one vec3 attribute to the corners being built (a GpuMesh vertex is a run of them).
inline void append_vec3(std::vector<float>& out, const Vec3& v) {
  out.insert(out.end(), {float(v.x()), float(v.y()), float(v.z())});
}

}  // namespace bcs::web
