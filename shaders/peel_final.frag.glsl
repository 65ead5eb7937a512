#version 300 es
// Dual depth peeling, last step: front layers over the composited back layers; to sRGB.
precision highp float;
#include "lighting.glsl"
uniform sampler2D u_front;
uniform sampler2D u_back_sum;
out vec4 o_colour;
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 front = texelFetch(u_front, px, 0);
  vec3 back = texelFetch(u_back_sum, px, 0).rgb;
  o_colour = vec4(srgb_from_linear(front.rgb + (1.0 - front.a) * back), 1.0);
}
