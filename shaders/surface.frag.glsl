#version 300 es
// Opaque surface: smooth shading, optional wireframe. Output is sRGB.
precision highp float;
precision highp int;
#include "lighting.glsl"
#include "wireframe.glsl"

uniform vec3 u_colour;  // linear RGB

in vec3 v_pos_view;
in vec3 v_normal_view;
in vec3 v_bary;
flat in int v_face;

out vec4 o_colour;

void main() {
  vec3 c = shade_surface(u_colour, normalize(v_normal_view), v_pos_view, gl_FrontFacing);
  o_colour = vec4(srgb_from_linear(apply_wireframe(c, v_bary)), 1.0);
}
