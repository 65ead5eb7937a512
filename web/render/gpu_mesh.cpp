#include "web/render/gpu_mesh.h"

#include <vector>

#include "core/mesh/geometry.h"

namespace bcs::web {

namespace {
std::vector<float> position_normal_corners(const SurfaceMesh& mesh, const std::vector<Vec3>& positions,
                                           const std::vector<Vec3>& normals, const std::vector<int>& faces) {
  std::vector<float> data;
  data.reserve(faces.size() * 18);
  for (int f : faces)
    for (int v : mesh.triangle(f)) {
      append_vec3(data, positions[v]);
      append_vec3(data, normals[v]);
    }
  return data;
}

std::vector<int> face_range(int first_face, int num_faces) {
  std::vector<int> out(num_faces);
  for (int i = 0; i < num_faces; ++i) out[i] = first_face + i;
  return out;
}
}  // namespace

GpuMesh::GpuMesh(const SurfaceMesh& mesh)
    : GpuMesh(mesh, mesh.positions(), vertex_normals(mesh), 0, mesh.num_faces()) {}

GpuMesh::GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
                 int first_face, int num_faces)
    : GpuMesh(mesh, positions, normals, face_range(first_face, num_faces)) {}

GpuMesh::GpuMesh(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
                 const std::vector<int>& faces)
    : GpuMesh(position_normal_corners(mesh, positions, normals, faces), 2, bounding_sphere(positions)) {}

GpuMesh::GpuMesh(const std::vector<float>& corners, int attributes, const BoundingSphere& bounds)
    : vao_(make_vertex_array()),
      vbo_(make_buffer()),
      num_faces_(static_cast<int>(corners.size() / (9 * attributes))),
      bounds_(bounds) {
  const GLsizei stride = 3 * attributes * sizeof(float);
  glBindVertexArray(vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners.size() * sizeof(float)), corners.data(), GL_STATIC_DRAW);
  for (int a = 0; a < attributes; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * a * sizeof(float)));
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3 * num_faces_);
  glBindVertexArray(0);
}

}  // namespace bcs::web
