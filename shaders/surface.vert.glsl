#version 300 es
// Surface vertex stage shared by every surface pass (shade, peel, pick).
// Vertices are expanded per face corner (web/render/gpu_mesh.h): gl_VertexID / 3 is the face id and
// gl_VertexID % 3 the corner, so the barycentric wireframe and face picking need no extra data.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model_view;
uniform mat4 u_proj;
uniform mat3 u_normal_matrix;  // inverse transpose of mat3(u_model_view): layers may scale

out vec3 v_pos_view;
out vec3 v_normal_view;
out vec3 v_bary;
flat out int v_face;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_pos_view = p.xyz;
  v_normal_view = u_normal_matrix * a_normal;
  int corner = gl_VertexID % 3;
  v_bary = vec3(corner == 0, corner == 1, corner == 2);
  v_face = gl_VertexID / 3;
  gl_Position = u_proj * p;
}
