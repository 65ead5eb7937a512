#version 300 es
// Lines and point glyphs drawn over the surfaces (web/render/overlay_pass.h): singularities,
// ramification points, cut graphs, generator loops, fibers. Pulled a little towards the eye
// so glyphs on a surface are not hidden by the surface they sit on.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;  // linear RGB + alpha
layout(location = 2) in float a_size;   // point diameter, framebuffer pixels

uniform mat4 u_model_view;
uniform mat4 u_proj;
uniform float u_lift;  // view-space distance towards the eye

out vec4 v_colour;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  p.xyz += normalize(-p.xyz) * u_lift;
  v_colour = a_colour;
  gl_PointSize = a_size;
  gl_Position = u_proj * p;
}
