#version 300 es
// Surface colour for the opaque and plain-blending passes: smooth shading, optional
// wireframe and silhouettes. Output is sRGB with the layer's opacity as alpha (1 when opaque).
precision highp float;
precision highp int;
#include "lighting.glsl"
#include "wireframe.glsl"
#include "outline.glsl"
#include "highlight.glsl"

uniform vec3 u_colour;  // linear RGB
uniform float u_opacity;

in vec3 v_pos_view;
in vec3 v_normal_view;
in vec3 v_bary;
flat in int v_face;

out vec4 o_colour;

void main() {
  vec3 n = normalize(v_normal_view);
  vec3 c = shade_surface(u_colour, n, v_pos_view, gl_FrontFacing);
  c = apply_silhouette(apply_wireframe(apply_highlight(c, v_face), v_bary), u_colour, n, v_pos_view);
  o_colour = vec4(srgb_from_linear(c), u_opacity);
}
