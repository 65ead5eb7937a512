#pragma once
// A SurfaceMesh uploaded for drawing: one vertex per face corner (position + smooth normal,
// float32), drawn with glDrawArrays(GL_TRIANGLES). Corner expansion is what lets the shaders
// derive barycentrics and face ids from gl_VertexID (shaders/surface.vert.glsl).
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
  // are layer-major), with the given per-vertex normals; drawn face ids start at 0.
  GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& normals, int first_face, int num_faces);

  void draw() const;  // binds its vertex array; the caller has set program and uniforms
  int num_faces() const { return num_faces_; }
  const BoundingSphere& bounds() const { return bounds_; }

 private:
  GlVertexArray vao_;
  GlBuffer vbo_;
  int num_faces_ = 0;
  BoundingSphere bounds_;
};

}  // namespace bcs::web
