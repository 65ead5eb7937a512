#version 300 es
// Dual depth peeling, one peel: the fragments at the nearest and farthest depth left at each
// pixel are shaded; the nearest is composited front-to-back into o_front, the farthest goes
// to o_back (blended back-to-front afterwards); fragments strictly between store their depth
// for the next peel. All outputs use MAX blending (web/render/peel_pass.cpp). Colours are linear.
precision highp float;
precision highp int;
#include "lighting.glsl"
#include "wireframe.glsl"
#include "outline.glsl"
#include "highlight.glsl"

uniform vec3 u_colour;
uniform float u_opacity;
uniform sampler2D u_depth;  // previous peel's (-near, far)
uniform sampler2D u_front;  // front colour so far (premultiplied, alpha = coverage)

in vec3 v_pos_view;
in vec3 v_normal_view;
in vec3 v_bary;
flat in int v_face;

layout(location = 0) out vec2 o_depth;
layout(location = 1) out vec4 o_front;
layout(location = 2) out vec4 o_back;

const float EMPTY = -2.0;  // below every -depth and depth in [0, 1]: neutral for MAX

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float z = gl_FragCoord.z;
  vec2 last = texelFetch(u_depth, px, 0).rg;
  vec4 front = texelFetch(u_front, px, 0);
  float nearest = -last.x;
  float farthest = last.y;
  o_depth = vec2(EMPTY);
  o_front = front;
  o_back = vec4(0.0);
  if (z < nearest || z > farthest) return;  // peeled already
  if (z > nearest && z < farthest) {        // for a later peel
    o_depth = vec2(-z, z);
    return;
  }
  vec3 n = normalize(v_normal_view);
  vec3 c = shade_surface(u_colour, n, v_pos_view, gl_FrontFacing);
  c = apply_silhouette(apply_wireframe(apply_highlight(c, v_face), v_bary), u_colour, n, v_pos_view);
  if (z == nearest) {
    float keep = 1.0 - front.a;
    o_front = vec4(front.rgb + keep * u_opacity * c, 1.0 - keep * (1.0 - u_opacity));
  } else {
    o_back = vec4(c, u_opacity);
  }
}
