#version 300 es
// LIC, pass 3: the surface shaded as usual (surface.vert.glsl, lighting, wireframe,
// silhouettes) with its colour modulated by the LIC intensity of its pixel (pass 2's target,
// the same size as the canvas): dark and bright streaks in the layer's own colour.
precision highp float;
precision highp int;
#include "lighting.glsl"
#include "wireframe.glsl"
#include "outline.glsl"

uniform vec3 u_colour;  // linear RGB
uniform sampler2D u_lic;
uniform float u_lic_strength;  // 0: plain shading, 1: full streaks

in vec3 v_pos_view;
in vec3 v_normal_view;
in vec3 v_bary;
flat in int v_face;

out vec4 o_colour;

void main() {
  float lic = texelFetch(u_lic, ivec2(gl_FragCoord.xy), 0).r;
  vec3 base = u_colour * mix(1.0, 0.15 + 1.6 * lic, u_lic_strength);
  vec3 n = normalize(v_normal_view);
  vec3 c = shade_surface(base, n, v_pos_view, gl_FrontFacing);
  c = apply_silhouette(apply_wireframe(c, v_bary), u_colour, n, v_pos_view);
  o_colour = vec4(srgb_from_linear(c), 1.0);
}
