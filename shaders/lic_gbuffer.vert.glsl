#version 300 es
// LIC, pass 1 (G-buffer) vertex stage: the surface with its per-face field frame (u, w = n x u,
// web/render/lic_mesh.h) in view space, and the object-space position the noise is attached to.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec3 a_u;
layout(location = 3) in vec3 a_w;

uniform mat4 u_model_view;
uniform mat4 u_proj;

out vec3 v_pos_view;
out vec3 v_u_view;
out vec3 v_w_view;
out vec3 v_pos_object;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_pos_view = p.xyz;
  // Tangent vectors move with the surface (model-view), unlike normals.
  v_u_view = mat3(u_model_view) * a_u;
  v_w_view = mat3(u_model_view) * a_w;
  v_pos_object = a_position;
  gl_Position = u_proj * p;
}
