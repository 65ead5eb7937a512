#version 300 es
// Dual depth peeling: composite this peel's back layer over the back accumulation (which
// starts as the background), with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) blending.
precision highp float;
uniform sampler2D u_back;
out vec4 o_colour;
void main() {
  o_colour = texelFetch(u_back, ivec2(gl_FragCoord.xy), 0);
  if (o_colour.a == 0.0) discard;
}
