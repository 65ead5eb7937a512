#include "web/render/gpu_mesh.h"

#include <vector>

#include "core/mesh/geometry.h"

namespace bcs::web {

GpuMesh::GpuMesh(const SurfaceMesh& mesh) : GpuMesh(mesh, vertex_normals(mesh), 0, mesh.num_faces()) {}

GpuMesh::GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& normals, int first_face, int num_faces)
    : vao_(make_vertex_array()), vbo_(make_buffer()), num_faces_(num_faces), bounds_(bounding_sphere(mesh)) {
  std::vector<float> data;
  data.reserve(static_cast<size_t>(num_faces_) * 18);
  for (int f = first_face; f < first_face + num_faces_; ++f)
    for (int v : mesh.triangle(f)) {
      const Vec3& p = mesh.position(v);
      const Vec3& n = normals[v];
      data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
    }
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3 * num_faces_);
  glBindVertexArray(0);
}

}  // namespace bcs::web
